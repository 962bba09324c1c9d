// Shards (validate --shard K/N, bench --shard K/N): one run cut into N deterministic parts that
// together cover exactly the unsharded work, for N machines of a fleet (deploy/slurm/). The BRDF
// sweep is cut into N contiguous ranges of whole chunks (the chunks its statistics merge in, so
// that merged shards give the unsharded statistics bit for bit: check/merge.h); every other piece
// of work is a unit, dealt round the shards: a stage's own checks (the IBL stage's, the frame's)
// and each of its mutants. docs/FLEET.md, "Shards".
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pbrcheck::check {

struct Shard {
  int index = 0;  // from 0; written K/N with K = index + 1
  int count = 1;
  bool whole() const { return count == 1; }
  // Unit `unit` of a list dealt round the shards is this shard's.
  bool owns(int64_t unit) const { return unit % count == index; }
  std::string text() const;  // "K/N"
  friend bool operator==(const Shard&, const Shard&) = default;
};

inline constexpr int kMaxShards = 4096;

// "K/N" with 1 <= K <= N <= kMaxShards; InputError naming `option` otherwise.
Shard parseShard(const std::string& text, const std::string& option);

struct IndexRange {
  int64_t begin = 0, end = 0;
  int64_t size() const { return end - begin; }
};
// Shard's part of `count` items cut at multiples of `chunk`: whole chunks, contiguous, the N parts
// in order tiling [0, count).
IndexRange shardRange(int64_t count, int64_t chunk, Shard shard);

// The work of one stage that a shard runs. The stage's units are its own checks (unit 0) and its
// mutants (unit 1 + i); unit u goes to shard (u + rotation) mod N, the rotation being the stage's
// place in validate's list, so that the stages' own checks fall on different shards.
struct StagePart {
  Shard shard;
  int rotation = 0;
  bool checks() const { return shard.owns(rotation); }
  bool runsMutant(size_t i) const { return shard.owns(rotation + 1 + static_cast<int64_t>(i)); }
};

// What a stage of a shard ran, as its parameters record it under "shard" (check/merge.h reads it):
// the part, whether the stage's own checks ran, the mutants run (their indices in the stage's
// list) of how many, and for a split sweep its range of configurations.
struct ShardRecord {
  Shard shard;
  bool checks = true;
  std::vector<int64_t> mutants;
  int64_t mutants_total = 0;
  std::optional<IndexRange> configurations;
};
nlohmann::json toJson(const ShardRecord& record);
// std::invalid_argument naming the field for a record toJson would not have written.
ShardRecord readShardRecord(const nlohmann::json& json);

}  // namespace pbrcheck::check
