#include "check/shard.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "io/error.h"

namespace pbrcheck::check {
namespace {

std::optional<int> wholeNumber(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

}  // namespace

std::string Shard::text() const { return std::to_string(index + 1) + "/" + std::to_string(count); }

Shard parseShard(const std::string& text, const std::string& option) {
  const size_t slash = text.find('/');
  const auto k = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(slash + 1));
  if (!k || !n)
    throw InputError(option + " " + text + ": expected K/N, shard K of N (for example 3/8)");
  if (*n < 1 || *n > kMaxShards)
    throw InputError(option + " " + text + ": N must be between 1 and " +
                     std::to_string(kMaxShards));
  if (*k < 1 || *k > *n)
    throw InputError(option + " " + text + ": K must be between 1 and N (" + std::to_string(*n) +
                     "); shards are numbered from 1");
  return {*k - 1, *n};
}

IndexRange shardRange(int64_t count, int64_t chunk, Shard s) {
  const int64_t chunks = (count + chunk - 1) / chunk;
  auto edge = [&](int64_t part) { return std::min(count, chunks * part / s.count * chunk); };
  return {edge(s.index), edge(s.index + 1)};
}

nlohmann::json toJson(const ShardRecord& r) {
  nlohmann::json j{{"part", r.shard.text()},
                   {"checks", r.checks},
                   {"mutants", r.mutants},
                   {"mutants_total", r.mutants_total}};
  if (r.configurations) j["configurations"] = {r.configurations->begin, r.configurations->end};
  return j;
}

ShardRecord readShardRecord(const nlohmann::json& j) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("parameters.shard: " + what);
  };
  if (!j.is_object()) fail("expected an object");
  for (const auto& [key, value] : j.items())
    if (key != "part" && key != "checks" && key != "mutants" && key != "mutants_total" &&
        key != "configurations")
      fail("unknown key \"" + key + "\"");
  ShardRecord r;
  try {
    r.shard = parseShard(j.at("part").get<std::string>(), "part");
    r.checks = j.at("checks").get<bool>();
    r.mutants = j.at("mutants").get<std::vector<int64_t>>();
    r.mutants_total = j.at("mutants_total").get<int64_t>();
    if (j.contains("configurations")) {
      const auto c = j.at("configurations").get<std::vector<int64_t>>();
      if (c.size() != 2 || c[0] < 0 || c[1] < c[0]) fail("configurations: expected [begin, end]");
      r.configurations = IndexRange{c[0], c[1]};
    }
  } catch (const nlohmann::json::exception& e) {
    fail(e.what());
  } catch (const InputError& e) {
    fail(e.what());
  }
  for (const int64_t m : r.mutants)
    if (m < 0 || m >= r.mutants_total) fail("a mutant index out of range");
  return r;
}

}  // namespace pbrcheck::check
