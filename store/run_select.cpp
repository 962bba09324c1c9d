#include "store/run_select.h"

#include <regex.h>

#include <functional>
#include <map>

#include "io/error.h"

namespace pbrcheck::store {
namespace {

using Field = std::function<std::string(const RunSummary&)>;

const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> f = {
      {"run_id", [](const RunSummary& r) { return r.run_id; }},
      {"tool", [](const RunSummary& r) { return r.tool; }},
      {"date", [](const RunSummary& r) { return r.date; }},
      {"commit", [](const RunSummary& r) { return r.commit; }},
      {"machine", [](const RunSummary& r) { return r.machine; }},
      {"gpu", [](const RunSummary& r) { return r.gpu; }},
      {"driver", [](const RunSummary& r) { return r.driver; }},
      {"shard", [](const RunSummary& r) { return r.shard; }},
      {"pass", [](const RunSummary& r) { return std::string(r.pass ? "1" : "0"); }}};
  return f;
}

std::vector<std::string> splitTerms(const std::string& expr) {
  std::vector<std::string> terms;
  size_t start = 0;
  while (start <= expr.size()) {
    const size_t comma = std::min(expr.find(',', start), expr.size());
    terms.push_back(expr.substr(start, comma - start));
    start = comma + 1;
  }
  return terms;
}

}  // namespace

struct RunSelect::Term {
  Field field;
  enum class Op { equal, not_equal, search } op = Op::equal;
  std::string value;
  regex_t re{};
  ~Term() {
    if (op == Op::search) regfree(&re);
  }
};

RunSelect::RunSelect(const std::string& expr) {
  if (expr.empty()) return;
  for (const std::string& text : splitTerms(expr)) {
    const std::string where = "--select " + expr + ": term '" + text + "'";
    const size_t at = text.find_first_of("=!~");
    if (at == std::string::npos || at == 0)
      throw InputError(where + ": expected FIELD=VALUE, FIELD!=VALUE or FIELD~REGEX");
    const std::string name = text.substr(0, at);
    const auto f = fields().find(name);
    if (f == fields().end())
      throw InputError(where + ": unknown field " + name +
                       " (run_id, tool, date, commit, machine, gpu, driver, shard, pass)");
    auto term = std::make_unique<Term>();
    term->field = f->second;
    if (text[at] == '!') {
      if (at + 1 >= text.size() || text[at + 1] != '=')
        throw InputError(where + ": expected != after " + name);
      term->op = Term::Op::not_equal;
      term->value = text.substr(at + 2);
    } else {
      term->value = text.substr(at + 1);
      if (text[at] == '~') {
        const int err = regcomp(&term->re, term->value.c_str(), REG_EXTENDED | REG_NOSUB);
        if (err != 0) {
          char msg[256];
          regerror(err, &term->re, msg, sizeof msg);
          throw InputError(where + ": not a regular expression: " + msg);
        }
        term->op = Term::Op::search;
      }
    }
    terms_.push_back(std::move(term));
  }
}

RunSelect::~RunSelect() = default;
RunSelect::RunSelect(RunSelect&&) noexcept = default;

bool RunSelect::operator()(const RunSummary& run) const {
  for (const auto& t : terms_) {
    const std::string v = t->field(run);
    const bool holds = t->op == Term::Op::equal ? v == t->value
                       : t->op == Term::Op::not_equal
                           ? v != t->value
                           : regexec(&t->re, v.c_str(), 0, nullptr, 0) == 0;
    if (!holds) return false;
  }
  return true;
}

}  // namespace pbrcheck::store
