#include "gpu/macro_expansion.h"

#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "gpu/program.h"

namespace pbrcheck::gpu {
namespace {

using Tokens = std::vector<std::string>;

struct Macro {
  bool function_like = false;
  std::vector<std::string> params;
  Tokens body;
};

bool isIdentifierStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Identifiers, numbers (with their suffixes and exponents as one token) and single punctuators;
// comments were removed before.
Tokens tokenize(const std::string& text) {
  Tokens out;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (isIdentifierStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      size_t j = i + 1;
      while (j < text.size() && (isIdentifierChar(text[j]) || text[j] == '.')) ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    } else {
      out.emplace_back(1, c);
      ++i;
    }
  }
  return out;
}

// Saturating: once a count passes the limit it stays there.
class Counter {
 public:
  Counter(const std::map<std::string, Macro>& macros, uint64_t limit)
      : macros_(macros), cap_(limit + 1) {}

  // Tokens after replacement of tokens[begin, end), with `args` the sizes of the parameters of
  // the macro whose body this is.
  uint64_t size(const Tokens& t, size_t begin, size_t end,
                const std::map<std::string, uint64_t>& args) {
    uint64_t n = 0;
    for (size_t i = begin; i < end && n < cap_; ++i) {
      if (auto a = args.find(t[i]); a != args.end()) {
        n = add(n, a->second);
        continue;
      }
      const auto m = macros_.find(t[i]);
      if (m == macros_.end() || active_.count(t[i])) {
        n = add(n, 1);
      } else if (!m->second.function_like) {
        n = add(n, expand(m->first, m->second, {}));
      } else if (i + 1 < end && t[i + 1] == "(") {
        std::vector<uint64_t> sizes;
        i = arguments(t, i + 1, end, args, sizes);
        n = add(n, expand(m->first, m->second, sizes));
      } else {
        n = add(n, 1);  // a function-like macro's name without arguments is not replaced
      }
    }
    return n;
  }

 private:
  static uint64_t addSat(uint64_t a, uint64_t b, uint64_t cap) {
    return a + b >= cap ? cap : a + b;
  }
  uint64_t add(uint64_t a, uint64_t b) const { return addSat(a, b, cap_); }

  // The sizes of the arguments of the call whose "(" is at `open`; returns the index of its ")".
  size_t arguments(const Tokens& t, size_t open, size_t end,
                   const std::map<std::string, uint64_t>& args, std::vector<uint64_t>& sizes) {
    int depth = 0;
    size_t from = open + 1, i = open;
    for (; i < end; ++i) {
      if (t[i] == "(") {
        ++depth;
      } else if (t[i] == ")" && --depth == 0) {
        break;
      } else if (t[i] == "," && depth == 1) {
        sizes.push_back(size(t, from, i, args));
        from = i + 1;
      }
    }
    sizes.push_back(size(t, from, std::min(i, end), args));
    return std::min(i, end - 1);
  }

  uint64_t expand(const std::string& name, const Macro& m, const std::vector<uint64_t>& sizes) {
    const auto key = std::make_pair(name, sizes);
    if (auto hit = memo_.find(key); hit != memo_.end()) return hit->second;
    std::map<std::string, uint64_t> params;
    for (size_t k = 0; k < m.params.size(); ++k)
      params[m.params[k]] = k < sizes.size() ? sizes[k] : 0;
    active_.insert(name);
    const uint64_t n = size(m.body, 0, m.body.size(), params);
    active_.erase(name);
    return memo_[key] = n;
  }

  const std::map<std::string, Macro>& macros_;
  uint64_t cap_;
  std::set<std::string> active_;
  std::map<std::pair<std::string, std::vector<uint64_t>>, uint64_t> memo_;
};

// The text without comments, line structure kept; line continuations joined.
std::vector<std::string> logicalLines(const std::string& text) {
  std::string plain;
  plain.reserve(text.size());
  int joined = 0;  // newlines of continuations, put back after the logical line
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;  // the newline is kept
    } else if (text.compare(i, 2, "/*") == 0) {
      const size_t close = text.find("*/", i + 2);
      const size_t stop = close == std::string::npos ? text.size() : close + 2;
      for (size_t j = i; j < stop; ++j)
        if (text[j] == '\n') plain += '\n';
      plain += ' ';
      i = stop - 1;
    } else if (text.compare(i, 2, "\\\n") == 0) {
      ++i;
      ++joined;
    } else if (text[i] == '\n') {
      plain.append(1 + joined, '\n');
      joined = 0;
    } else {
      plain += text[i];
    }
  }
  std::vector<std::string> lines;
  std::istringstream in(plain);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void define(std::map<std::string, Macro>& macros, const std::string& rest) {
  size_t i = 0;
  while (i < rest.size() && std::isspace(static_cast<unsigned char>(rest[i]))) ++i;
  size_t j = i;
  while (j < rest.size() && isIdentifierChar(rest[j])) ++j;
  if (j == i) return;
  Macro m;
  size_t body = j;
  if (j < rest.size() && rest[j] == '(') {  // function-like: "(" right after the name
    m.function_like = true;
    const size_t close = rest.find(')', j);
    if (close == std::string::npos) return;
    for (const std::string& p : tokenize(rest.substr(j + 1, close - j - 1)))
      if (p != ",") m.params.push_back(p);
    body = close + 1;
  }
  m.body = tokenize(rest.substr(body));
  macros[rest.substr(i, j - i)] = std::move(m);
}

}  // namespace

MacroExpansion measureMacroExpansion(const ShaderSource& source, uint64_t limit) {
  std::map<std::string, Macro> macros;
  MacroExpansion result;
  int string_id = 0, line = 0;
  for (const std::string& raw : logicalLines(source.text)) {
    ++line;
    size_t i = raw.find_first_not_of(" \t");
    if (i != std::string::npos && raw[i] == '#') {
      std::istringstream directive(raw.substr(i + 1));
      std::string word;
      directive >> word;
      std::string rest;
      std::getline(directive, rest);
      if (word == "define") {
        define(macros, rest);
      } else if (word == "undef") {
        std::istringstream name(rest);
        std::string n;
        name >> n;
        macros.erase(n);
      } else if (word == "line") {
        long long number = 0, id = 0;
        std::istringstream(rest) >> number >> id;
        string_id = static_cast<int>(id);
        line = static_cast<int>(string_id > 0 ? number - string_id * 1'000'000LL : number) - 1;
      }
      continue;
    }
    const Tokens tokens = tokenize(raw);
    if (tokens.empty()) continue;
    Counter counter(macros, limit);
    const uint64_t n = counter.size(tokens, 0, tokens.size(), {});
    if (n > result.worst_tokens) {
      result.worst_tokens = n;
      for (const std::string& t : tokens)
        if (macros.count(t)) {
          result.worst = t;
          break;
        }
      const std::string file = static_cast<size_t>(string_id) < source.files.size()
                                   ? source.files[static_cast<size_t>(string_id)]
                                   : "shader";
      result.where = file + ":" + std::to_string(line);
    }
    result.tokens = std::min(result.tokens + n, limit + 1);
  }
  return result;
}

void checkMacroExpansion(const ShaderSource& source, uint64_t limit) {
  const MacroExpansion e = measureMacroExpansion(source, limit);
  if (e.tokens <= limit) return;
  throw ShaderError(e.where + ": " + (e.worst.empty() ? "the source" : "the macro " + e.worst) +
                    " expands to more than " + std::to_string(limit) +
                    " tokens (macros that each use the one before more than once?); refused "
                    "before the compiler expands it");
}

}  // namespace pbrcheck::gpu
