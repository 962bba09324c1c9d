#include "gpu/shader_source.h"

#include <charconv>
#include <regex>
#include <sstream>

#include "io/error.h"
#include "io/files.h"

namespace pbrcheck::gpu {
namespace fs = std::filesystem;
namespace {

// The patterns below start with ^: tried at the start of the line only.
constexpr auto kAnchored = std::regex_constants::match_continuous;

constexpr int kMaxIncludeDepth = 32;

// `#line L N` for line L of source string N. Mesa (22.3) reports some errors (a call of an
// unknown function, a bad initializer) with source string 0 but the right line, so the line
// carries the string as well: N * kLineBase + L, which mapCompilerLog decodes (the top file, 0,
// keeps its own numbers). 2147 strings of up to 10^6 lines fit an int.
constexpr int kLineBase = 1'000'000;

std::string lineDirective(int line, int id) {
  return "#line " + std::to_string(id * kLineBase + line) + " " + std::to_string(id) + "\n";
}

struct Unit {
  std::string name;  // display name
  std::string text;
  fs::path directory;
  std::string identity;  // for cycle detection: canonical path or override key
  std::vector<SourcePart> before, after;
  int first_line = 1;
};

Unit overrideUnit(const SourceOverride& o, std::string identity) {
  return Unit{o.display_name, o.text, o.directory, std::move(identity), o.before, o.after};
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// Updates block-comment state across `line`; returns whether the line starts outside a comment.
bool scanComments(const std::string& line, bool& in_block) {
  const bool started_outside = !in_block;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    if (in_block) {
      if (line[i] == '*' && line[i + 1] == '/') in_block = false, ++i;
    } else if (line[i] == '/' && line[i + 1] == '/') {
      break;
    } else if (line[i] == '/' && line[i + 1] == '*') {
      in_block = true, ++i;
    }
  }
  return started_outside;
}

class Assembler {
 public:
  explicit Assembler(const IncludeOptions& options) : options_(options) {}

  ShaderSource run(const Unit& top) {
    addWithParts(top, 0, /*is_top=*/true);
    ShaderSource s;
    s.text = out_.str();
    s.files = files_;
    return s;
  }

 private:
  // `unit` between its generated parts, each part a source string of its own.
  void addWithParts(const Unit& unit, int depth, bool is_top) {
    for (const auto& p : unit.before) add(partUnit(p, unit), depth + 1, false);
    add(unit, depth, is_top);
    for (const auto& p : unit.after) add(partUnit(p, unit), depth + 1, false);
  }

  static Unit partUnit(const SourcePart& p, const Unit& owner) {
    Unit u{p.display_name, p.text, owner.directory, "part:" + p.display_name};
    u.first_line = p.first_line;
    return u;
  }

  // The source-string number of `unit`: a new one, except that the parts of one display name
  // share theirs.
  int sourceId(const Unit& unit) {
    if (unit.identity.rfind("part:", 0) == 0) {
      const auto [it, added] = part_ids_.emplace(unit.identity, static_cast<int>(files_.size()));
      if (!added) return it->second;
    }
    files_.push_back(unit.name);
    return static_cast<int>(files_.size()) - 1;
  }

  void add(const Unit& unit, int depth, bool is_top) {
    for (const auto& open : stack_)
      if (open == unit.identity)
        throw InputError(unit.name + ": include cycle (the file includes itself through " +
                         std::to_string(stack_.size()) + " level(s))");
    if (depth > kMaxIncludeDepth)
      throw InputError(unit.name + ": includes nested deeper than " +
                       std::to_string(kMaxIncludeDepth) + " levels");
    stack_.push_back(unit.identity);
    const int id = sourceId(unit);
    // The top file needs no directive unless generated parts precede it.
    if (!is_top || out_.tellp() > 0) out_ << lineDirective(unit.first_line, id);

    static const std::regex include_re(R"(^\s*#\s*include\s*(["<])([^">]+)[">]\s*(//.*)?$)");
    static const std::regex version_re(R"(^\s*#\s*version\b)");
    const auto lines = splitLines(unit.text);
    bool in_block = false;
    bool seen_code = false;
    for (size_t i = 0; i < lines.size(); ++i) {
      const std::string& line = lines[i];
      const int line_no = static_cast<int>(i) + 1;
      // Only a line that starts with '#' can be a directive: the regexes (slow in libstdc++) are
      // not run on the others.
      const auto hash = line.find_first_not_of(" \t\f\v\r");
      const bool directive_ok =
          scanComments(line, in_block) && hash != std::string::npos && line[hash] == '#';
      std::smatch m;
      if (directive_ok && std::regex_search(line, version_re, kAnchored)) {
        if (!is_top || seen_code)
          throw InputError(unit.name + ":" + std::to_string(line_no) +
                           ": #version must be the first line of the top-level shader" +
                           (is_top ? "" : ", not of an included file"));
        out_ << line << "\n";
        for (const auto& d : options_.defines) out_ << "#define " << d << "\n";
        if (!options_.defines.empty()) out_ << lineDirective(line_no + unit.first_line, id);
        seen_code = true;
        continue;
      }
      if (directive_ok && std::regex_match(line, m, include_re)) {
        addWithParts(resolve(m[2].str(), m[1].str() == "<", unit, line_no), depth + 1, false);
        out_ << lineDirective(line_no + unit.first_line, id);
        seen_code = true;
        continue;
      }
      const auto first = line.find_first_not_of(" \t");
      if (first != std::string::npos && line.compare(first, 2, "//") != 0) seen_code = true;
      out_ << line << "\n";
    }
    stack_.pop_back();
  }

  Unit resolve(const std::string& name, bool system, const Unit& from, int line_no) {
    if (auto it = options_.overrides.find(name); it != options_.overrides.end())
      return overrideUnit(it->second, "override:" + name);
    std::vector<fs::path> candidates;
    if (!system && !from.directory.empty()) candidates.push_back(from.directory / name);
    for (const auto& dir : options_.include_dirs) candidates.push_back(dir / name);
    std::error_code ec;
    for (const auto& c : candidates) {
      if (fs::is_regular_file(c, ec)) {
        const fs::path p = c.lexically_normal();
        return Unit{p.string(), readTextFile(p), fs::absolute(p).parent_path(),
                    fs::weakly_canonical(p, ec).string()};
      }
    }
    std::string looked;
    for (const auto& c : candidates)
      looked += (looked.empty() ? "" : ", ") + c.parent_path().string();
    throw InputError(from.name + ":" + std::to_string(line_no) + ": cannot find include \"" + name +
                     "\" (looked in: " + (looked.empty() ? "nowhere" : looked) + ")");
  }

  const IncludeOptions& options_;
  std::ostringstream out_;
  std::vector<std::string> files_;
  std::vector<std::string> stack_;
  std::map<std::string, int> part_ids_;
};

}  // namespace

ShaderSource loadShaderSource(const fs::path& file, const IncludeOptions& options) {
  const fs::path p = file.lexically_normal();
  std::error_code ec;
  return Assembler(options).run(Unit{p.string(), readTextFile(p), fs::absolute(p).parent_path(),
                                     fs::weakly_canonical(p, ec).string()});
}

ShaderSource loadShaderSourceText(const std::string& display_name, const std::string& text,
                                  const fs::path& directory, const IncludeOptions& options) {
  return Assembler(options).run(Unit{display_name, text, directory, "text:" + display_name});
}

ShaderSource loadShaderSourceText(const SourceOverride& source, const IncludeOptions& options) {
  return Assembler(options).run(overrideUnit(source, "text:" + source.display_name));
}

std::string mapCompilerLog(const std::string& log, const std::vector<std::string>& files) {
  // Mesa "0:12(5): ", NVIDIA "0(12) : ", AMD/others "ERROR: 0:12: ".
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\):\s*)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*)");
  static const std::regex amd(R"(^(ERROR|WARNING):\s*(\d+):(\d+):\s*)");
  // A number too large for size_t (std::stoul would throw) is no source string either.
  auto fileName = [&](const std::string& n) {
    size_t i = 0;
    const bool parsed = std::from_chars(n.data(), n.data() + n.size(), i).ec == std::errc();
    return parsed && i < files.size() ? files[i] : "source " + n;
  };
  // "file:line"; a line of kLineBase or more names its source string itself (lineDirective).
  auto place = [&](const std::string& n, const std::string& l) {
    size_t line = 0;
    if (std::from_chars(l.data(), l.data() + l.size(), line).ec != std::errc() ||
        line < static_cast<size_t>(kLineBase))
      return fileName(n) + ":" + l;
    const size_t base = static_cast<size_t>(kLineBase);
    return fileName(std::to_string(line / base)) + ":" + std::to_string(line % base);
  };
  std::ostringstream out;
  for (const auto& line : splitLines(log)) {
    std::smatch m;
    const bool digit = !line.empty() && line[0] >= '0' && line[0] <= '9';
    const bool word = !line.empty() && (line[0] == 'E' || line[0] == 'W');
    if (digit && std::regex_search(line, m, mesa, kAnchored))
      out << place(m[1], m[2]) << ":" << m[3] << ": " << m.suffix() << "\n";
    else if (digit && std::regex_search(line, m, nvidia, kAnchored))
      out << place(m[1], m[2]) << ": " << m.suffix() << "\n";
    else if (word && std::regex_search(line, m, amd, kAnchored))
      out << place(m[2], m[3]) << ": " << m[1].str() << ": " << m.suffix() << "\n";
    else if (!line.empty())
      out << line << "\n";
  }
  return out.str();
}

}  // namespace pbrcheck::gpu
