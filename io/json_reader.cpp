#include "io/json_reader.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "io/error.h"
#include "io/files.h"

namespace pbrcheck {
namespace {

std::string typeName(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unknown value";
  }
}

std::string formatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

nlohmann::json parseJson(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Byte offset -> line and column.
    size_t line = 1, column = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": JSON " +
                     what);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond any double (1e999): "number overflow parsing '1e999'".
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw InputError(file + ": JSON " + what);
  }
}

nlohmann::json parseJsonFile(const std::filesystem::path& path) {
  return parseJson(readTextFile(path), path.string());
}

void JsonReader::fail(const std::string& problem) const {
  throw InputError(file_ + ": " + (path_.empty() ? "/" : path_) + ": " + problem);
}

double JsonReader::number() const {
  if (!value_->is_number()) fail("expected a number, got " + typeName(*value_));
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("expected a finite number");
  return x;
}

double JsonReader::number(double min, double max) const {
  const double x = number();
  if (x < min || x > max)
    fail("value " + formatNumber(x) + " is out of range [" + formatNumber(min) + ", " +
         formatNumber(max) + "]");
  return x;
}

int64_t JsonReader::integer(int64_t min, int64_t max) const {
  if (!value_->is_number_integer()) fail("expected an integer, got " + typeName(*value_));
  if (value_->is_number_unsigned() &&
      value_->get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
    fail("integer is too large");
  const int64_t x = value_->get<int64_t>();
  if (x < min || x > max)
    fail("value " + std::to_string(x) + " is out of range [" + std::to_string(min) + ", " +
         std::to_string(max) + "]");
  return x;
}

bool JsonReader::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + typeName(*value_));
  return value_->get<bool>();
}

std::string JsonReader::string() const {
  if (!value_->is_string()) fail("expected a string, got " + typeName(*value_));
  return value_->get<std::string>();
}

void JsonReader::requireObject(std::initializer_list<const char*> allowed) const {
  if (!value_->is_object()) fail("expected an object, got " + typeName(*value_));
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      JsonReader(it.value(), file_, path_ + "/" + it.key())
          .fail("unknown key (allowed here: " + list + ")");
    }
  }
}

bool JsonReader::has(const char* key) const { return value_->is_object() && value_->contains(key); }

JsonReader JsonReader::operator[](const char* key) const {
  if (!value_->is_object()) fail("expected an object, got " + typeName(*value_));
  auto it = value_->find(key);
  if (it == value_->end()) fail(std::string("missing key \"") + key + "\"");
  return JsonReader(*it, file_, path_ + "/" + key);
}

std::optional<JsonReader> JsonReader::optional(const char* key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

size_t JsonReader::arraySize() const {
  if (!value_->is_array()) fail("expected an array, got " + typeName(*value_));
  return value_->size();
}

JsonReader JsonReader::at(size_t i) const {
  return JsonReader((*value_)[i], file_, path_ + "/" + std::to_string(i));
}

}  // namespace pbrcheck
