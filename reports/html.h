// Small helpers for the report's HTML: escaping (every text and attribute value goes through
// it), number formatting, and the report's page skeleton.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <utility>

namespace pbrcheck::reports::html {

// &, <, >, " and ' as character references: safe in text and in quoted attribute values.
std::string escape(const std::string& text);

// A JSON number (or pbrcheck's "inf"/"nan" strings) as a double; NaN where absent.
double number(const nlohmann::json& j);
double number(const nlohmann::json& doc, const char* key);

// 3 significant digits: 0.0123, 1.23e-07, 123, "inf", "-" for NaN.
std::string format(double x, int digits = 3);
// A measurement and its threshold with enough digits to tell them apart (3, or 7 where they
// agree to 1e-3).
std::pair<std::string, std::string> formatAgainst(double value, double threshold);
// "+12.3%" from a relative change.
std::string percent(double relative_change);

}  // namespace pbrcheck::reports::html
