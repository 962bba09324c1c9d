// The bad-input corpus (tests/corpus/, described by tests/corpus/corpus.json): every broken
// image, glTF model, scene, sweep, shader and result file run through every subcommand that
// reads its kind. Each run must end with exit code 2 and a message that names the file and the
// problem, create nothing (no output file or folder, no temporary file beside one, nothing in
// $TMPDIR or the working directory), and leave every file that was there before as it was: a
// folder holding a previous run's results, and the corpus itself.
//
// Most of a run is the process's start and, for render and bench, shader compilation, each on
// one core; so the runs a test program is asked for (--gtest_filter) all run at once on first use,
// a few at a time, each in a folder of its own, and each test then judges its run's outcome.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCorpus = fs::path(PBRCHECK_SOURCE_DIR) / "tests" / "corpus";
// The corpus's own machinery, not bad input.
const std::set<std::string> kNotInput = {"corpus.json", "make_corpus.py"};
// The files a previous run left in {out}: each must survive a failed run byte for byte.
const std::vector<std::string> kPreviousResults =
    {"frame.png",       "frame.exr",     "render.json",
     "bake.json",       "dfg.exr",       "bench.json",
     "index.html",      "validate.json", "images/dfg_gpu.png",
     ".pbrcheck-output"};        // the marker of a folder pbrcheck wrote (io/output_set.h)
constexpr int kTimeLimit = 120;  // seconds a run may take: a hang fails its test, not the suite

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const json& manifest() {
  static const json m = json::parse(readBytes(kCorpus / "corpus.json"));
  return m;
}

// One command of one case: the test's name is the case's and the command's.
struct CorpusRun {
  std::string name;
  json entry;                     // the case
  std::string command;            // its name in the manifest's "commands"
  std::vector<std::string> args;  // with the manifest's placeholders
  std::string error;              // set where the manifest could not be read
};

void PrintTo(const CorpusRun& r, std::ostream* os) { *os << r.name; }

std::vector<CorpusRun> corpusRuns() {
  std::vector<CorpusRun> runs;
  try {
    const json& m = manifest();
    for (const json& c : m.at("cases")) {
      const std::string name = c.at("name");
      for (const json& t : c.at("runs")) {
        const std::string command = t;
        runs.push_back({name + "_" + command, c, command, m.at("commands").at(command), ""});
      }
    }
  } catch (const std::exception& e) {
    runs = {{"manifest", json(), "", {}, std::string("tests/corpus/corpus.json: ") + e.what()}};
  }
  return runs;
}

// Every file and folder under `root` by its relative path, with a file's bytes.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string rel = e.path().lexically_relative(root).string();
    if (e.is_directory())
      s[rel] = "<folder>";
    else if (e.is_regular_file())
      s[rel] = readBytes(e.path());
    else
      s[rel] = "<not a plain file>";
  }
  return s;
}

// What differs between two snapshots, one line per path.
std::string differences(const std::map<std::string, std::string>& before,
                        const std::map<std::string, std::string>& after) {
  std::string d;
  for (const auto& [path, content] : after) {
    const auto it = before.find(path);
    if (it == before.end())
      d += "  created: " + path + "\n";
    else if (it->second != content)
      d += "  changed: " + path + "\n";
  }
  for (const auto& [path, content] : before)
    if (!after.count(path)) d += "  removed: " + path + "\n";
  return d;
}

std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

struct Outcome {
  std::string command_line;  // as run, for the messages
  int exit_code = -1;
  std::string out, err;
  std::string changes;  // what changed in the run's working directory
  bool fresh_created = false;
  double seconds = 0;
};

// Runs `run` in `work`: {out} holds a previous run's results, {fresh} does not exist, $TMPDIR is
// empty, and the working directory is `work` itself. Its stdout and stderr go beside `work`.
Outcome runInWorkspace(const CorpusRun& run, const fs::path& work) {
  const fs::path out = work / "out", fresh = work / "fresh", tmp = work / "tmp";
  fs::create_directories(out / "images");
  fs::create_directories(tmp);
  for (const auto& f : kPreviousResults)
    std::ofstream(out / f, std::ios::binary) << "previous run's " << f << ": keep me\n";
  // An input that cannot be committed: "fifo:NAME", a named pipe made in the workspace, or a
  // device given by its absolute path (/dev/zero).
  const std::string given = run.entry.at("input").get<std::string>();
  fs::path input = kCorpus / given;
  if (given.rfind("fifo:", 0) == 0) {
    input = work / given.substr(5);
    ::mkfifo(input.c_str(), 0600);
  } else if (fs::path(given).is_absolute()) {
    input = given;
  }
  std::string args;
  for (const std::string& a : run.args) {
    std::string arg = replaced(a, "{input}", input.string());
    arg = replaced(arg, "{corpus}", kCorpus.string());
    arg = replaced(arg, "{out}", out.string());
    arg = replaced(arg, "{fresh}", fresh.string());
    args += " " + shellQuoted(arg);
  }
  const json env_vars = run.entry.value("env", json::object());
  std::string env = "TMPDIR=" + shellQuoted(tmp.string());
  for (const auto& [name, value] : env_vars.items())
    env += " " + name + "=" + shellQuoted(value.get<std::string>());
  const std::string stdout_file = work.string() + ".stdout",
                    stderr_file = work.string() + ".stderr";
  const std::string cmd = "cd " + shellQuoted(work.string()) + " && exec env " + env +
                          " timeout -k 5 " + std::to_string(kTimeLimit) + " " +
                          shellQuoted(PBRCHECK_BINARY) + args + " >" + shellQuoted(stdout_file) +
                          " 2>" + shellQuoted(stderr_file);

  Outcome o;
  o.command_line = "pbrcheck" + args + (env_vars.empty() ? "" : " (with " + env_vars.dump() + ")");
  const auto before = snapshot(work);
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = readBytes(stdout_file);
  o.err = readBytes(stderr_file);
  o.changes = differences(before, snapshot(work));
  o.fresh_created = fs::exists(fresh);
  return o;
}

// The names of the runs this program was asked for.
std::set<std::string> selectedRuns() {
  std::set<std::string> names;
  const auto* unit = ::testing::UnitTest::GetInstance();
  for (int i = 0; i < unit->total_test_suite_count(); ++i) {
    const auto* suite = unit->GetTestSuite(i);
    for (int j = 0; j < suite->total_test_count(); ++j) {
      const auto* info = suite->GetTestInfo(j);
      if (info->should_run() && info->value_param()) names.insert(info->value_param());
    }
  }
  return names;
}

struct Batch {
  std::map<std::string, Outcome> outcomes;
  std::string corpus_changes;  // by any run
  double seconds = 0;
  unsigned jobs = 0;
};

const Batch& batch() {
  static const Batch b = [] {
    Batch result;
    std::vector<CorpusRun> todo;
    const std::set<std::string> selected = selectedRuns();
    for (const CorpusRun& r : corpusRuns())
      if (r.error.empty() && selected.count(r.name)) todo.push_back(r);
    const fs::path root =
        fs::temp_directory_path() / ("pbrcheck_corpus_" + std::to_string(::getpid()));
    fs::remove_all(root);
    result.jobs = std::clamp(std::thread::hardware_concurrency(), 2u, 8u);  // one a core
    const auto corpus_before = snapshot(kCorpus);
    const auto t0 = std::chrono::steady_clock::now();
    std::atomic<size_t> next{0};
    std::mutex done;
    std::vector<std::thread> workers;
    for (unsigned k = 0; k < result.jobs; ++k)
      workers.emplace_back([&] {
        for (size_t i = next++; i < todo.size(); i = next++) {
          Outcome o = runInWorkspace(todo[i], root / todo[i].name);
          const std::lock_guard lock(done);
          result.outcomes[todo[i].name] = std::move(o);
        }
      });
    for (auto& w : workers) w.join();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.corpus_changes = differences(corpus_before, snapshot(kCorpus));
    fs::remove_all(root);
    double sum = 0;
    for (const auto& [name, o] : result.outcomes) sum += o.seconds;
    std::printf("bad-input corpus: %zu runs in %.1f s, %u at a time (%.1f s of runs)\n",
                result.outcomes.size(), result.seconds, result.jobs, sum);
    return result;
  }();
  return b;
}

class BadInputCorpus : public ::testing::TestWithParam<CorpusRun> {};

TEST_P(BadInputCorpus, ExitsTwoNamingTheFileAndTheProblemAndChangesNothing) {
  const CorpusRun& run = GetParam();
  ASSERT_TRUE(run.error.empty()) << run.error;
  const Batch& b = batch();
  ASSERT_TRUE(b.outcomes.count(run.name));
  const Outcome& o = b.outcomes.at(run.name);
  RecordProperty("seconds", std::to_string(o.seconds));
  const std::string said = "command: " + o.command_line + "\nexit code " +
                           std::to_string(o.exit_code) + " after " + std::to_string(o.seconds) +
                           " s\nstdout:\n" + o.out + "stderr:\n" + o.err;

  EXPECT_EQ(o.exit_code, 2) << said;
  EXPECT_EQ(o.err.find("internal error"), std::string::npos) << said;
  // The input's file name, unless the case names another file (the broken file behind it).
  const std::string file = run.entry.value(
      "names", fs::path(run.entry.at("input").get<std::string>()).filename().string());
  EXPECT_NE(o.err.find(file), std::string::npos) << "the message does not name " << file << "\n"
                                                 << said;
  std::vector<std::string> expected = run.entry.at("expect");
  if (const json by_run = run.entry.value("expect_by_run", json::object());
      by_run.contains(run.command))
    for (const auto& e : by_run.at(run.command)) expected.push_back(e);
  for (const auto& e : expected)
    EXPECT_NE(o.err.find(e), std::string::npos) << "the message does not say \"" << e << "\"\n"
                                                << said;
  EXPECT_TRUE(o.changes.empty()) << "the working directory changed:\n" << o.changes << said;
  EXPECT_FALSE(o.fresh_created) << "{fresh} was created\n" << said;
  EXPECT_TRUE(b.corpus_changes.empty()) << "a run changed the corpus:\n" << b.corpus_changes;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputCorpus, ::testing::ValuesIn(corpusRuns()),
                         [](const ::testing::TestParamInfo<CorpusRun>& p) { return p.param.name; });

// Every file of the corpus is bad input of some case (or a file such a case needs), and there are
// at least 40 of them, each small.
TEST(BadInputCorpusFiles, EveryFileIsUsedByACase) {
  const json& m = manifest();
  std::set<std::string> used, names, categories;
  for (const json& c : m.at("cases")) {
    const std::string name = c.at("name");
    EXPECT_TRUE(names.insert(name).second) << "two cases named " << name;
    categories.insert(c.at("category").get<std::string>());
    // The input is a file, or a folder (whose files are among the uses).
    const std::string input = c.at("input");
    const bool special = input.rfind("fifo:", 0) == 0 || fs::path(input).is_absolute();
    EXPECT_TRUE(special || fs::exists(kCorpus / input)) << name << ": " << input << " is missing";
    used.insert(input);
    for (const auto& u : c.value("uses", json::array())) {
      EXPECT_TRUE(fs::is_regular_file(kCorpus / u.get<std::string>())) << name << ": " << u;
      used.insert(u.get<std::string>());
    }
    EXPECT_FALSE(c.at("expect").empty()) << name;
    EXPECT_FALSE(c.at("runs").empty()) << name << " runs no command";
    for (const auto& t : c.at("runs"))
      EXPECT_TRUE(m.at("commands").contains(t.get<std::string>())) << name << ": " << t;
    const json by_run = c.value("expect_by_run", json::object());
    for (const auto& [t, e] : by_run.items())
      EXPECT_NE(std::find(c.at("runs").begin(), c.at("runs").end(), t), c.at("runs").end())
          << name << ": expect_by_run names " << t << ", which it does not run";
  }
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = e.path().lexically_relative(kCorpus).string();
    if (kNotInput.count(rel)) continue;
    ++files;
    EXPECT_TRUE(used.count(rel)) << rel << " is used by no case of corpus.json";
    EXPECT_LT(e.file_size(), 64u * 1024) << rel;
  }
  EXPECT_GE(files, 40u);
  EXPECT_EQ(categories, (std::set<std::string>{"image", "gltf", "scene", "sweep", "glsl", "mapping",
                                               "result", "special"}));
}

}  // namespace
}  // namespace pbrcheck
