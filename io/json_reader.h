// Strict reading of JSON inputs (sweeps, scenes): every error names the file, the JSON path and
// the problem, e.g. "sweep.json: /roughness/min: expected a number, got a string".
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>

namespace pbrcheck {

// Parses JSON text; InputError "FILE:LINE:COLUMN: JSON syntax error: ..." when it does not parse.
nlohmann::json parseJson(const std::string& text, const std::string& file);
nlohmann::json parseJsonFile(const std::filesystem::path& path);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, std::string file, std::string path = "")
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& problem) const;

  const nlohmann::json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  // Type checks (and range checks, bounds inclusive).
  double number() const;
  double number(double min, double max) const;
  int64_t integer(int64_t min, int64_t max) const;
  bool boolean() const;
  std::string string() const;

  // Objects: every key must be in `allowed`.
  void requireObject(std::initializer_list<const char*> allowed) const;
  bool has(const char* key) const;
  JsonReader operator[](const char* key) const;  // fails where the key is absent
  std::optional<JsonReader> optional(const char* key) const;

  // Arrays.
  size_t arraySize() const;
  JsonReader at(size_t i) const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace pbrcheck
