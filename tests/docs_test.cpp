// The documentation cannot drift: every command that README.md and docs/*.md show in a ```sh
// block runs, in the order shown, from a scratch folder that looks like a checkout (the sources'
// folders linked, build/ the real build, ../shared/assets where the shared assets are), and exits
// as the docs say: 0, or the code of a trailing `# docs-test: exit N`. A command marked
// `# docs-test: dry-run` (minutes long, or needing a display) is parsed and checked only
// (PBRCHECK_DRY_RUN=1). Other programs on those lines (./setup.sh, ctest, cmake) are not run.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;

struct DocCommand {
  int line = 0;
  std::string text;  // the pbrcheck command, as shown
  std::string env;   // VAR=value assignments before it
  bool dry_run = false;
  int exit_code = 0;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// The pbrcheck commands of one logical line: the pieces of an && chain that run pbrcheck.
void commandsOfLine(const std::string& logical, int line, std::vector<DocCommand>& out) {
  std::string text = logical, annotation;
  static const std::regex note(R"(\s#\s*docs-test:\s*(.*)$)");
  std::smatch m;
  if (std::regex_search(text, m, note)) {
    annotation = trim(m[1]);
    text = text.substr(0, static_cast<size_t>(m.position(0)));
  } else if (const auto hash = text.find(" #"); hash != std::string::npos) {
    text = text.substr(0, hash);  // a comment for the reader
  }
  const bool display = text.find("xvfb-run") != std::string::npos;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find("&&", start), text.size());
    const std::string piece = trim(text.substr(start, end - start));
    start = end + 2;
    static const std::regex command(
        R"(^((?:\w+=\S*\s+)*)(?:xvfb-run\s+(?:-\S+\s+)*)?((?:build/)?pbrcheck)(\s.*)?$)");
    std::smatch c;
    if (!std::regex_match(piece, c, command)) continue;
    DocCommand d;
    d.line = line;
    d.env = trim(c[1]);
    d.text = "build/pbrcheck" + c[3].str();
    d.dry_run = display || annotation == "dry-run";
    if (annotation.rfind("exit ", 0) == 0) d.exit_code = std::stoi(annotation.substr(5));
    out.push_back(d);
  }
}

std::vector<DocCommand> commandsOf(const fs::path& file) {
  std::ifstream in(file);
  std::vector<DocCommand> out;
  std::string raw, logical, fence;
  bool in_sh = false;
  int line = 0, first = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string t = trim(raw);
    if (t.rfind("```", 0) == 0) {
      in_sh = fence.empty() && trim(t.substr(3)) == "sh";
      fence = fence.empty() ? t : "";
      continue;
    }
    if (!in_sh) continue;
    if (logical.empty()) first = line;
    if (!t.empty() && t.back() == '\\') {
      logical += t.substr(0, t.size() - 1) + " ";
      continue;
    }
    logical += t;
    if (!logical.empty() && logical[0] != '#') commandsOfLine(logical, first, out);
    logical.clear();
  }
  return out;
}

std::vector<fs::path> docFiles() {
  const fs::path root = PBRCHECK_SOURCE_DIR;
  std::vector<fs::path> files = {root / "README.md"};
  std::vector<fs::path> docs;
  for (const auto& e : fs::directory_iterator(root / "docs"))
    if (e.path().extension() == ".md") docs.push_back(e.path());
  std::sort(docs.begin(), docs.end());
  files.insert(files.end(), docs.begin(), docs.end());
  return files;
}

fs::path sharedAssets() {
  if (const char* a = std::getenv("PBRCHECK_ASSETS"); a && *a) return a;
  return fs::path(PBRCHECK_SOURCE_DIR) / ".." / "shared" / "assets";
}

// A folder that looks like a checkout: each of the sources' top-level entries linked, build/ the
// build that holds the binary, and ../shared/assets the shared assets.
fs::path scratchCheckout(const std::string& name) {
  const fs::path top =
      fs::temp_directory_path() / ("pbrcheck_docs_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(top);
  const fs::path checkout = top / "pbrcheck";
  fs::create_directories(checkout);
  for (const auto& e : fs::directory_iterator(PBRCHECK_SOURCE_DIR)) {
    const std::string n = e.path().filename().string();
    if (n == ".git" || n.rfind("build", 0) == 0) continue;
    fs::create_directory_symlink(e.path(), checkout / n);
  }
  fs::create_directory_symlink(fs::path(PBRCHECK_BINARY).parent_path(), checkout / "build");
  std::error_code ec;
  if (fs::is_directory(sharedAssets(), ec)) {
    fs::create_directories(top / "shared");
    fs::create_directory_symlink(fs::absolute(sharedAssets()), top / "shared" / "assets");
  }
  return checkout;
}

struct Ran {
  int exit_code = -1;
  std::string err;
};

Ran run(const fs::path& dir, const DocCommand& c) {
  const fs::path err = dir / ".docs_test_err";
  const std::string cmd = "cd '" + dir.string() + "' && " +
                          (c.dry_run ? "PBRCHECK_DRY_RUN=1 " : "") + c.env + " " + c.text +
                          " > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Ran r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::slurp(err)};
  fs::remove(err);
  return r;
}

class Docs : public ::testing::TestWithParam<fs::path> {};

TEST_P(Docs, EveryCommandRunsAsShown) {
  const fs::path file = GetParam();
  const auto commands = commandsOf(file);
  const fs::path checkout = scratchCheckout(file.stem().string());
  int ran = 0, dry = 0, skipped = 0;
  for (const auto& c : commands) {
    const std::string shown = c.env + " " + c.text;  // an assets path may be in either
    if (shown.find("../shared/assets") != std::string::npos &&
        !fs::exists(checkout / ".." / "shared")) {
      std::cout << file.filename().string() << ":" << c.line << ": skipped, the shared assets ("
                << sharedAssets().string() << ") are absent: " << c.text << "\n";
      ++skipped;
      continue;
    }
    const Ran r = run(checkout, c);
    EXPECT_EQ(r.exit_code, c.exit_code)
        << file.filename().string() << ":" << c.line << ": " << c.text << "\n"
        << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
    (c.dry_run ? dry : ran) += 1;
  }
  std::cout << file.filename().string() << ": " << ran << " commands run, " << dry
            << " parsed only (dry run), " << skipped << " skipped\n";
  fs::remove_all(checkout.parent_path());
}

INSTANTIATE_TEST_SUITE_P(Files, Docs, ::testing::ValuesIn(docFiles()), [](const auto& p) {
  std::string n = p.param.stem().string();
  for (auto& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

// The reader of the docs reads what the docs mean.
TEST(DocsParser, FindsChainsAnnotationsAndContinuations) {
  std::vector<DocCommand> out;
  commandsOfLine(
      "./setup.sh && build/pbrcheck validate --out run && build/pbrcheck report run -o r", 1, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].text, "build/pbrcheck validate --out run");
  EXPECT_EQ(out[1].text, "build/pbrcheck report run -o r");
  out.clear();
  commandsOfLine("PBRCHECK_PROGRESS=1 build/pbrcheck bench   # docs-test: dry-run", 2, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].dry_run);
  EXPECT_EQ(out[0].env, "PBRCHECK_PROGRESS=1");
  out.clear();
  commandsOfLine("build/pbrcheck validate --brdf bad.glsl  # docs-test: exit 2", 3, out);
  EXPECT_EQ(out.at(0).exit_code, 2);
  out.clear();
  commandsOfLine("ctest --test-dir build -j2   # the whole suite", 4, out);
  EXPECT_TRUE(out.empty());
  commandsOfLine("xvfb-run -a build/pbrcheck view", 5, out);
  EXPECT_TRUE(out.at(0).dry_run) << "no display in the test";
}

}  // namespace
}  // namespace pbrcheck
