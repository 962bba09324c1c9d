// The results store (store/results_store.h) on both backends, SQLite and a real PostgreSQL server
// started for the suite (tests/support/postgres_server.h; skipped, saying why, where it cannot
// start): a run is read back as written, writing a run id again replaces it whole, many processes
// writing at once lose nothing and duplicate nothing, and every bad store is an InputError that
// names it and never shows its password.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "reports/result_json.h"
#include "store/results_store.h"
#include "store/schema.h"
#include "tests/support/errors.h"
#include "tests/support/postgres_server.h"

namespace pbrcheck::store {
namespace {

namespace fs = std::filesystem;
using test::errorOf;
using ::testing::HasSubstr;
using ::testing::Not;

check::Row row(const std::string& name, float gpu) {
  check::TermAccumulator acc(name, {"r"});
  acc.add(0, 0, gpu, ref::GlslFloat::withBound(1.0, 1e-7));
  acc.add(1, 0, 0.5f, ref::GlslFloat::withBound(0.5, 1e-7));
  return {"", acc.finish(), "sample 0, r", ""};
}

// A validate document of one stage: two rows (D_GGX passes; F_Schlick by `f_error`) and a
// measurement without a threshold (NaN in the store).
check::ResultDocument document(float f_error = 0.0f,
                               const std::string& tool = "pbrcheck validate") {
  check::ResultDocument d;
  d.tool = tool;
  d.provenance = {{"0.1.0", "0123456789ab"},
                  {"pbrcheck validate", "2026-12-18T07:00:00Z", "node1"},
                  {"surfaceless", "llvmpipe (LLVM 15)", "Mesa", "4.5", "4.50", "swrast"}};
  check::StageResult s;
  s.id = "brdf";
  s.title = "BRDF terms";
  s.rows = {row("D_GGX", 1.0f), row("F_Schlick", 1.0f + f_error)};
  s.measurements = {{"", "white furnace", 0.01, std::nullopt, ""}};
  d.stages = {s};
  return d;
}

BenchRecord record(const std::string& run, const std::string& benchmark, double ms) {
  return {run,       benchmark, "c0ffee", "2026-12-18T07:00:00Z",  "llvmpipe", "Mesa", "cpu", ms,
          ms * 0.95, ms * 1.05, 25,       R"({"ratio":[1.0,1.1]})"};
}

// Each test gets a new, empty store: a file, or a database of the suite's server.
class ResultsStoreTest : public ::testing::TestWithParam<Backend> {
 protected:
  static void SetUpTestSuite() { server_ = test::PostgresServer::start(why_not_); }
  static void TearDownTestSuite() { server_.reset(); }  // stopped by pid, folder removed

  void SetUp() override {
    static int n = 0;
    const std::string name = "store" + std::to_string(++n);
    if (GetParam() == Backend::sqlite) {
      dir_ = fs::temp_directory_path() / ("pbrcheck_store_" + std::to_string(::getpid()));
      fs::create_directories(dir_);
      fs::remove(dir_ / (name + ".db"));
      url_ = "sqlite:" + (dir_ / (name + ".db")).string();
      return;
    }
    if (!server_) GTEST_SKIP() << "PostgreSQL: " << why_not_;
    if (server_->createDatabase(name, why_not_).empty()) GTEST_SKIP() << why_not_;
    url_ = server_->url(name);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  static std::unique_ptr<test::PostgresServer> server_;
  static std::string why_not_;
  fs::path dir_;
  std::string url_;
};
std::unique_ptr<test::PostgresServer> ResultsStoreTest::server_;
std::string ResultsStoreTest::why_not_;

TEST_P(ResultsStoreTest, ARunIsReadBackAsWritten) {
  const check::ResultDocument written = document(1e-3f);
  ResultsStore::open(url_).writeRun("job7.3", "3/8", written);
  const ResultsStore store = ResultsStore::open(url_, ResultsStore::Open::existing);
  const auto runs = store.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].run_id, "job7.3");
  EXPECT_EQ(runs[0].tool, "pbrcheck validate");
  EXPECT_EQ(runs[0].gpu, "llvmpipe (LLVM 15)");
  EXPECT_EQ(runs[0].machine, "node1");
  EXPECT_EQ(runs[0].shard, "3/8");
  EXPECT_FALSE(runs[0].pass);
  EXPECT_EQ(reports::toJson(store.document("job7.3")), reports::toJson(written));

  const auto checks = store.checks("job7.3");
  const auto expected = written.stages[0].checks();
  ASSERT_EQ(checks.size(), expected.size());
  for (size_t i = 0; i < checks.size(); ++i) {
    EXPECT_EQ(checks[i].name, expected[i].name);
    EXPECT_EQ(checks[i].pass, expected[i].pass);
    EXPECT_EQ(checks[i].closeness, expected[i].closeness);  // doubles exact on both backends
    EXPECT_EQ(checks[i].value, expected[i].value);
    EXPECT_EQ(std::isnan(checks[i].threshold), !expected[i].threshold.has_value());
  }
}

TEST_P(ResultsStoreTest, WritingARunIdAgainReplacesThatRunWhole) {
  auto store = ResultsStore::open(url_);
  store.writeRun("r1", "", document(1e-3f));  // failing
  store.writeRun("r1", "", document());       // retried: passes
  ASSERT_EQ(store.runs().size(), 1u);
  EXPECT_TRUE(store.runs()[0].pass);
  EXPECT_EQ(store.checks("r1").size(), document().stages[0].checks().size());

  store.writeBench("b1", "pbrcheck bench", "", true,
                   {record("b1", "Frame/a", 10.0), record("b1", "Frame/b", 11.0)});
  store.writeBench("b1", "pbrcheck bench", "", true, {record("b1", "Frame/a", 12.0)});
  EXPECT_EQ(store.benchmarks(), std::vector<std::string>{"Frame/a"});
  ASSERT_EQ(store.series("Frame/a").size(), 1u);
  EXPECT_EQ(store.series("Frame/a")[0].estimate_ms, 12.0);
  EXPECT_EQ(store.series("Frame/a")[0].statistics_json, R"({"ratio":[1.0,1.1]})");
  EXPECT_EQ(store.runs().size(), 2u);
}

TEST_P(ResultsStoreTest, ARunIdOfAnotherToolIsRefused) {
  auto store = ResultsStore::open(url_);
  store.writeRun("r1", "", document());
  const std::string msg = errorOf([&] { store.writeRun("r1", "", document(0, "pbrcheck bake")); });
  EXPECT_THAT(msg, HasSubstr("run id r1 is a run of `pbrcheck validate`"));
  EXPECT_THAT(errorOf([&] { store.writeBench("r1", "pbrcheck bench", "", true, {}); }),
              HasSubstr("--run-id"));
  EXPECT_EQ(store.runs().size(), 1u);
}

// Four processes, each with its own connection, write 20 runs each into one store at once; two
// of them also write the same 10 run ids (a retried task): 90 runs, each once, none lost.
TEST_P(ResultsStoreTest, ManyWritersAtOnceLoseNothingAndDuplicateNothing) {
  ResultsStore::open(url_);  // created (and migrated) once; the writers race on the rows
  std::vector<pid_t> children;
  for (int p = 0; p < 4; ++p) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int rc = 0;
      try {
        auto store = ResultsStore::open(url_);
        for (int i = 0; i < 20; ++i) {
          char run[32];
          std::snprintf(run, sizeof run, p >= 2 && i < 10 ? "shared_%d" : "p%d_%d",
                        p >= 2 && i < 10 ? i : p, i);
          if (i % 2)
            store.writeRun(run, "", document());
          else
            store.writeBench(run, "pbrcheck bench", "", true, {record(run, "Frame/a", i)});
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "writer %d: %s\n", p, e.what());
        rc = 1;
      }
      ::_exit(rc);
    }
    children.push_back(pid);
  }
  for (const pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
  }
  const auto store = ResultsStore::open(url_, ResultsStore::Open::existing);
  EXPECT_EQ(store.runs().size(), 70u);  // 4 x 20, less the 10 written twice
  EXPECT_EQ(store.series("Frame/a").size(), 35u);
  EXPECT_EQ(store.runs("pbrcheck validate").size(), 35u);
  const size_t checks = document().stages[0].checks().size();
  for (const auto& r : store.runs("pbrcheck validate"))
    EXPECT_EQ(store.checks(r.run_id).size(), checks) << r.run_id;
}

TEST_P(ResultsStoreTest, AStoreOfANewerSchemaIsRefusedAndAnEmptyOneIsNotRead) {
  EXPECT_THAT(errorOf([&] { ResultsStore::open(url_, ResultsStore::Open::existing); }),
              HasSubstr(GetParam() == Backend::sqlite ? "no such file" : "empty database"));
  ResultsStore::open(url_);
  auto db = GetParam() == Backend::sqlite ? openSqlite(parseStoreUrl(url_), true)
                                          : openPostgres(parseStoreUrl(url_));
  db->execute("UPDATE pbrcheck_store SET value = '3' WHERE key = 'schema_version'");
  const std::string msg = errorOf([&] { ResultsStore::open(url_); });
  EXPECT_THAT(msg, HasSubstr("schema version 3 is newer than this pbrcheck's 2"));
  EXPECT_THAT(msg, HasSubstr(parseStoreUrl(url_).shown));
}

TEST_P(ResultsStoreTest, ADatabaseWithOtherTablesIsNotAStore) {
  auto db = GetParam() == Backend::sqlite ? openSqlite(parseStoreUrl(url_), false)
                                          : openPostgres(parseStoreUrl(url_));
  db->execute("CREATE TABLE invoices (id INTEGER)");
  EXPECT_THAT(errorOf([&] { ResultsStore::open(url_); }), HasSubstr("not a pbrcheck store"));
}

INSTANTIATE_TEST_SUITE_P(Backends, ResultsStoreTest,
                         ::testing::Values(Backend::sqlite, Backend::postgresql),
                         [](const auto& backend) {
                           return backend.param == Backend::sqlite ? "sqlite" : "postgresql";
                         });

// A history store of issue 12 (schema 1: the benchmark rows in `results`, the version in PRAGMA
// user_version) is migrated to 2 with its rows kept.
TEST(ResultsStoreMigration, AHistoryStoreOfVersion1IsMigratedWithItsRows) {
  const fs::path file =
      fs::temp_directory_path() / ("pbrcheck_store_v1_" + std::to_string(::getpid()) + ".db");
  fs::remove(file);
  {
    auto db = openSqlite(parseStoreUrl("sqlite:" + file.string()), false);
    db->execute(
        "CREATE TABLE pbrcheck_store (key TEXT PRIMARY KEY, value TEXT NOT NULL);"
        "INSERT INTO pbrcheck_store VALUES ('format', 'pbrcheck history');"
        "CREATE TABLE results (run_id TEXT NOT NULL, benchmark TEXT NOT NULL, commit_id TEXT NOT "
        "NULL, date TEXT NOT NULL, gpu TEXT NOT NULL, driver TEXT NOT NULL, clock TEXT NOT NULL, "
        "estimate_ms REAL NOT NULL, low_ms REAL NOT NULL, high_ms REAL NOT NULL, samples INTEGER "
        "NOT NULL, statistics_json TEXT NOT NULL, PRIMARY KEY (run_id, benchmark));"
        "CREATE INDEX results_by_benchmark ON results (benchmark, date, run_id);"
        "INSERT INTO results VALUES ('old', 'Frame/all', 'c1', '2026-01-01T00:00:00Z', "
        "'llvmpipe', 'Mesa', 'cpu', 10.5, 10.0, 11.0, 25, '{}');"
        "PRAGMA user_version = 1;");
  }
  auto store = ResultsStore::open("sqlite:" + file.string());
  const auto old = store.series("Frame/all");
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].run_id, "old");
  EXPECT_EQ(old[0].estimate_ms, 10.5);
  store.writeRun("new", "", document());
  EXPECT_EQ(store.runs().size(), 1u);
  auto db = openSqlite(parseStoreUrl("sqlite:" + file.string()), true);
  EXPECT_EQ(schemaVersion(*db), kStoreSchemaVersion);
  fs::remove(file);
}

TEST(ResultsStoreErrors, EveryBadSqliteStoreIsAnInputErrorNamingIt) {
  const fs::path dir =
      fs::temp_directory_path() / ("pbrcheck_store_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path text = dir / "notes.txt";
  std::ofstream(text) << "this is not an SQLite database, but long enough to have a header\n";
  EXPECT_THAT(errorOf([&] { ResultsStore::open("sqlite:" + text.string()); }),
              HasSubstr("store " + text.string()));
  EXPECT_THAT(errorOf([&] { ResultsStore::open("sqlite:" + dir.string()); }),
              HasSubstr("not a regular file"));
  const fs::path missing = dir / "no_such_folder" / "h.db";
  EXPECT_THAT(errorOf([&] { ResultsStore::open("sqlite:" + missing.string()); }),
              HasSubstr(missing.string()));
  EXPECT_THAT(errorOf([] { ResultsStore::open("mysql://db/bench"); }),
              HasSubstr("--store mysql://db/bench: unknown kind of store"));
  EXPECT_THAT(errorOf([] { ResultsStore::open("sqlite:"); }), HasSubstr("no path"));
  fs::remove_all(dir);
}

// A server that is not there and credentials it refuses: InputErrors naming the store, with the
// password hidden.
TEST(ResultsStoreErrors, AnUnreachableOrRefusingServerIsAnInputErrorNamingIt) {
  std::string why_not;
  const auto server = test::PostgresServer::start(why_not);
  if (!server) GTEST_SKIP() << "PostgreSQL: " << why_not;
  const std::string wrong = server->url("postgres", "not-the-password");
  std::string msg = errorOf([&] { ResultsStore::open(wrong); });
  EXPECT_THAT(msg, HasSubstr("store postgresql://pbrcheck:***@127.0.0.1:"));
  EXPECT_THAT(msg, HasSubstr("password authentication failed"));
  EXPECT_THAT(msg, Not(HasSubstr("not-the-password")));

  const std::string nowhere = "postgresql://pbrcheck:secret@127.0.0.1:1/pbrcheck";
  msg = errorOf([&] { ResultsStore::open(nowhere); });
  EXPECT_THAT(msg,
              HasSubstr("store postgresql://pbrcheck:***@127.0.0.1:1/pbrcheck: cannot connect"));
  EXPECT_THAT(msg, Not(HasSubstr("secret")));
}

}  // namespace
}  // namespace pbrcheck::store
