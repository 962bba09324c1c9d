// --store and --run-id on the commands that produce results (docs/STORE.md): validate, bake and
// render write into one store what their files hold; a run id written again is one run; a store
// that cannot be reached is exit 2 naming it, with the run's files written; PostgreSQL as SQLite.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "reports/result_json.h"
#include "store/results_store.h"
#include "support/postgres_server.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kValidate = "validate --count 2000 --no-ibl --no-frame --quiet";

class StoreCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pbrcheck_store_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(StoreCli, EveryCommandWritesWhatItsFilesHoldIntoOneStore) {
  const std::string url = "sqlite:" + path("results.db");
  auto r = runPbrcheck(kValidate + " --json " + path("v.json") + " --store " + url +
                       " --run-id nightly.1");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Stored as run nightly.1 in " + path("results.db")));
  r = runPbrcheck(
      "bake builtin:sky -o " + path("bake") +
      " --size 16 --levels 2 --samples 16 --irradiance-size 8 --irradiance-source-size 16 "
      "--dfg-size 8 --quiet "
      "--store " +
      url + " --run-id bake.1");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = runPbrcheck("render --width 32 --height 18 --bake-size 16 --check --quiet -o " +
                  path("frame") + " --store " + url + " --run-id frame.1");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  const auto store = store::ResultsStore::open(url, store::ResultsStore::Open::existing);
  std::vector<std::string> tools;
  for (const auto& run : store.runs()) tools.push_back(run.run_id + " " + run.tool);
  EXPECT_THAT(tools, ::testing::UnorderedElementsAre(
                         "nightly.1 pbrcheck validate", "bake.1 pbrcheck bake",
                         "frame.1 pbrcheck render", "frame.1:check pbrcheck render --check"));
  const std::pair<const char*, fs::path> files[] = {
      {"nightly.1", path("v.json")},
      {"bake.1", dir_ / "bake" / "bake.json"},
      {"frame.1", dir_ / "frame" / "render.json"},
      {"frame.1:check", dir_ / "frame" / "check.json"}};
  for (const auto& [id, file] : files)
    EXPECT_EQ(reports::toJson(store.document(id)), reports::toJson(test::readResult(file))) << id;
  EXPECT_FALSE(store.checks("nightly.1").empty());
}

TEST_F(StoreCli, ARunIdWrittenTwiceIsOneRun) {
  const std::string store_option = " --store sqlite:" + path("results.db") + " --run-id job.3";
  ASSERT_EQ(runPbrcheck(kValidate + store_option).exit_code, 0);
  ASSERT_EQ(runPbrcheck(kValidate + store_option).exit_code, 0);
  ASSERT_EQ(runPbrcheck(kValidate + " --store sqlite:" + path("results.db")).exit_code, 0);
  const auto store = store::ResultsStore::open("sqlite:" + path("results.db"));
  ASSERT_EQ(store.runs().size(), 2u);  // job.3 once, and one with a new id
}

TEST_F(StoreCli, AStoreThatCannotBeReachedIsExit2AndTheFilesAreWritten) {
  const auto r = runPbrcheck(kValidate + " --json " + path("v.json") +
                             " --store postgresql://pbrcheck:secret@127.0.0.1:1/results");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("store postgresql://pbrcheck:***@127.0.0.1:1/results: cannot "
                               "connect"));
  EXPECT_THAT(r.out + r.err, Not(HasSubstr("secret")));
  EXPECT_TRUE(test::readResult(path("v.json")).pass());  // written, whole, before the store
}

TEST_F(StoreCli, ABadStoreOrRunIdIsRefusedBeforeAnyWork) {
  for (const std::string& args :
       {std::string("--store mysql://db/x"), std::string("--store sqlite:"),
        std::string("--store sqlite:x.db --run-id 'a b'"), std::string("--run-id x")}) {
    const auto r = runPbrcheck(kValidate + " --json " + path("v.json") + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_THAT(r.err, ::testing::AnyOf(HasSubstr("--store"), HasSubstr("--run-id"))) << args;
    EXPECT_FALSE(fs::exists(path("v.json"))) << args;
  }
}

TEST_F(StoreCli, PostgresqlKeepsWhatSqliteKeeps) {
  std::string why_not;
  const auto server = test::PostgresServer::start(why_not);
  if (!server) GTEST_SKIP() << "PostgreSQL: " << why_not;
  ASSERT_FALSE(server->createDatabase("results", why_not).empty()) << why_not;
  const std::string url = server->url("results");
  for (const std::string& to : {url, "sqlite:" + path("results.db")}) {
    const auto r = runPbrcheck(kValidate + " --store " + to + " --run-id same");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_THAT(r.out, Not(HasSubstr(test::PostgresServer::kPassword)));
  }
  const auto pg = store::ResultsStore::open(url);
  const auto lite = store::ResultsStore::open("sqlite:" + path("results.db"));
  ASSERT_EQ(pg.runs().size(), 1u);
  EXPECT_EQ(pg.checks("same").size(), lite.checks("same").size());
  for (size_t i = 0; i < pg.checks("same").size(); ++i)
    EXPECT_EQ(pg.checks("same")[i].closeness, lite.checks("same")[i].closeness);
}

}  // namespace
}  // namespace pbrcheck
