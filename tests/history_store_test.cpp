// The history store (bench/history_store.h): what is written is read back in date order, a run
// written twice is stored once, two processes writing at once lose nothing, a version-0 file is
// migrated, and every bad store is an InputError that names it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bench/history_store.h"
#include "io/error.h"

namespace pbrcheck::bench {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path freshFolder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("pbrcheck_history_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

BenchRecord record(const std::string& run, const std::string& benchmark, const std::string& date,
                   double ms) {
  return {run,   benchmark, "c0ffee" + run, date,      "llvmpipe", "Mesa 22.3.6",
          "cpu", ms,        ms * 0.95,      ms * 1.05, 25,         R"({"ratio":[1.0,1.1]})"};
}

// The message of the InputError that `f` throws ("" where it throws none).
template <typename F>
std::string inputError(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void setUserVersion(const fs::path& file, int version) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  const std::string sql = "PRAGMA user_version = " + std::to_string(version);
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
}

TEST(HistoryStore, WhatIsWrittenIsReadBackInDateOrder) {
  const fs::path file = freshFolder("roundtrip") / "h.db";
  {
    auto store = HistoryStore::open("sqlite:" + file.string());
    store.write({record("r2", "Frame/all", "2026-01-02T00:00:00Z", 12.5),
                 record("r2", "ab:Frame/all", "2026-01-02T00:00:00Z", 1.02)});
    store.write({record("r1", "Frame/all", "2026-01-01T00:00:00Z", 12.0)});
  }
  const auto store = HistoryStore::open("sqlite:" + file.string());  // opened again
  EXPECT_THAT(store.benchmarks(), ::testing::ElementsAre("Frame/all", "ab:Frame/all"));
  EXPECT_THAT(store.benchmarks("^ab:"), ::testing::ElementsAre("ab:Frame/all"));
  const auto s = store.series("Frame/all");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].run_id, "r1");
  const BenchRecord& r = s[1];
  const BenchRecord w = record("r2", "Frame/all", "2026-01-02T00:00:00Z", 12.5);
  EXPECT_EQ(r.run_id, w.run_id);
  EXPECT_EQ(r.benchmark, w.benchmark);
  EXPECT_EQ(r.commit, w.commit);
  EXPECT_EQ(r.date, w.date);
  EXPECT_EQ(r.gpu, w.gpu);
  EXPECT_EQ(r.driver, w.driver);
  EXPECT_EQ(r.clock, w.clock);
  EXPECT_EQ(r.estimate_ms, w.estimate_ms);
  EXPECT_EQ(r.low_ms, w.low_ms);
  EXPECT_EQ(r.high_ms, w.high_ms);
  EXPECT_EQ(r.samples, w.samples);
  EXPECT_EQ(r.statistics_json, w.statistics_json);
  EXPECT_THAT(inputError([&] { store.benchmarks("(unclosed"); }), HasSubstr("(unclosed"));
}

TEST(HistoryStore, WritingARunTwiceStoresItOnce) {
  const fs::path file = freshFolder("idempotent") / "h.db";
  auto store = HistoryStore::open("sqlite:" + file.string());
  const std::vector<BenchRecord> run = {record("r1", "Frame/all", "2026-01-01T00:00:00Z", 12.0)};
  store.write(run);
  store.write(run);
  EXPECT_EQ(store.series("Frame/all").size(), 1u);
}

// Two processes write 50 runs of two benchmarks each, at the same time, into one store (each
// with its own connection, opened after the fork): all 200 rows are there.
TEST(HistoryStore, TwoProcessesWritingAtOnceLoseNothing) {
  const std::string url = "sqlite:" + (freshFolder("concurrent") / "h.db").string();
  std::vector<pid_t> children;
  for (int p = 0; p < 2; ++p) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int rc = 0;
      try {
        auto store = HistoryStore::open(url);
        for (int i = 0; i < 50; ++i) {
          char run[32];  // (not "p" + std::to_string(p): GCC 12's -Wrestrict false positive)
          std::snprintf(run, sizeof run, "p%d_%d", p, i);
          store.write({record(run, "Frame/a", "2026-01-01T00:00:00Z", i),
                       record(run, "Frame/b", "2026-01-01T00:00:00Z", i)});
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "child %d: %s\n", p, e.what());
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
  const auto store = HistoryStore::open(url);
  EXPECT_EQ(store.series("Frame/a").size(), 100u);
  EXPECT_EQ(store.series("Frame/b").size(), 100u);
}

TEST(HistoryStore, AnEmptyFileIsMigratedFromVersionZero) {
  const fs::path file = freshFolder("migrate") / "h.db";
  std::ofstream(file).close();  // 0 bytes: an SQLite database of user_version 0, no tables
  auto store = HistoryStore::open("sqlite:" + file.string());
  store.write({record("r1", "Frame/all", "2026-01-01T00:00:00Z", 12.0)});
  EXPECT_EQ(store.series("Frame/all").size(), 1u);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &s, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(s, 0), kHistorySchemaVersion);
  sqlite3_finalize(s);
  sqlite3_close(db);
}

TEST(HistoryStore, EveryBadStoreIsAnInputErrorNamingIt) {
  const fs::path dir = freshFolder("bad");
  const fs::path text = dir / "notes.txt";
  std::ofstream(text) << "this is not an SQLite database, but long enough to have a header\n";
  EXPECT_THAT(inputError([&] { HistoryStore::open("sqlite:" + text.string()); }),
              HasSubstr(text.string()));

  const fs::path newer = dir / "newer.db";
  HistoryStore::open("sqlite:" + newer.string());
  setUserVersion(newer, kHistorySchemaVersion + 1);
  const std::string msg = inputError([&] { HistoryStore::open("sqlite:" + newer.string()); });
  EXPECT_THAT(msg, HasSubstr(newer.string()));
  EXPECT_THAT(msg, HasSubstr("version " + std::to_string(kHistorySchemaVersion + 1)));
  EXPECT_THAT(msg, HasSubstr(std::to_string(kHistorySchemaVersion)));

  const fs::path other = dir / "other.db";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(other.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE t (x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THAT(inputError([&] { HistoryStore::open("sqlite:" + other.string()); }),
              HasSubstr("not a pbrcheck store"));

  EXPECT_THAT(inputError([] { HistoryStore::open("postgresql://db/bench"); }),
              HasSubstr("issue 14"));
  EXPECT_THAT(inputError([] { HistoryStore::open("mysql://db/bench"); }),
              HasSubstr("mysql://db/bench"));
  const fs::path missing = dir / "no_such_folder" / "h.db";
  EXPECT_THAT(inputError([&] { HistoryStore::open("sqlite:" + missing.string()); }),
              HasSubstr(missing.string()));
}

}  // namespace
}  // namespace pbrcheck::bench
