#include "reports/html.h"

#include <cmath>
#include <cstdio>

namespace pbrcheck::reports::html {

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

double number(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string s = j;
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
  }
  return NAN;
}

double number(const nlohmann::json& doc, const char* key) {
  if (!doc.is_object() || !doc.contains(key)) return NAN;
  return number(doc[key]);
}

std::string format(double x, int digits) {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0.0) return "0";
  char buf[48];
  const double a = std::abs(x);
  if (a >= 1e-3 && a < 1e5)
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  else
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, x);
  return buf;
}

std::pair<std::string, std::string> formatAgainst(double value, double threshold) {
  const int digits = std::abs(value - threshold) < 1e-3 * std::abs(threshold) ? 7 : 3;
  return {format(value, digits), format(threshold, digits)};
}

std::string percent(double r) {
  if (!std::isfinite(r)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f%%", 100.0 * r);
  return buf;
}

}  // namespace pbrcheck::reports::html
