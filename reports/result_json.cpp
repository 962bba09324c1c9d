#include "reports/result_json.h"

#include <cmath>
#include <stdexcept>

#include "io/error.h"
#include "io/json_reader.h"
#include "reports/row_json.h"
#include "reports/term_stats_json.h"

namespace pbrcheck::reports {
namespace {

using check::StageImage;
using nlohmann::json;

// --- Provenance ---------------------------------------------------------------------------

json toJson(const check::Provenance& p) {
  return {{"pbrcheck", {{"version", p.build.version}, {"commit", p.build.commit}}},
          {"command", p.invocation.command},
          {"date", p.invocation.date},
          {"machine", p.invocation.machine},
          {"gpu",
           {{"platform", p.gpu.platform},
            {"renderer", p.gpu.renderer},
            {"vendor", p.gpu.vendor},
            {"version", p.gpu.version},
            {"glsl_version", p.gpu.glsl_version},
            {"driver", p.gpu.driver}}}};
}

check::Provenance readProvenance(const JsonReader& r) {
  r.requireObject({"pbrcheck", "command", "date", "machine", "gpu"});
  check::Provenance p;
  r["pbrcheck"].requireObject({"version", "commit"});
  p.build = {r["pbrcheck"]["version"].string(), r["pbrcheck"]["commit"].string()};
  p.invocation = {r["command"].string(), r["date"].string(), r["machine"].string()};
  const JsonReader g = r["gpu"];
  g.requireObject({"platform", "renderer", "vendor", "version", "glsl_version", "driver"});
  p.gpu = {g["platform"].string(), g["renderer"].string(),     g["vendor"].string(),
           g["version"].string(),  g["glsl_version"].string(), g["driver"].string()};
  return p;
}

// --- Checks -------------------------------------------------------------------------------

json toJson(const check::Measurement& m) {
  return {
      {"group", m.group},         {"name", m.name},
      {"value", number(m.value)}, {"threshold", m.threshold ? number(*m.threshold) : json(nullptr)},
      {"where", m.where},         {"pass", m.pass()}};
}

check::Measurement readMeasurement(const JsonReader& r) {
  r.requireObject({"group", "name", "value", "threshold", "where", "pass"});
  check::Measurement m{r["group"].string(), r["name"].string(), readNumber(r["value"]),
                       std::nullopt, r["where"].string()};
  if (!r["threshold"].json().is_null()) m.threshold = readNumber(r["threshold"]);
  agree(r["pass"], m.pass());
  return m;
}

json toJson(const check::MutantOutcome& m) {
  return {{"id", m.mutant.id},
          {"file", m.mutant.file},
          {"description", m.mutant.description},
          {"compiled", m.compiled},
          {"compile_log", m.compile_log},
          {"caught", m.caught},
          {"caught_by", m.caught_by},
          {"failures", m.failures},
          {"max_error_over_tolerance", number(m.max_bound_ratio)},
          {"max_bias_ratio", number(m.max_bias_ratio)},
          {"kind", m.mutant.kind}};
}

check::MutantOutcome readMutant(const JsonReader& r) {
  r.requireObject({"id", "file", "description", "compiled", "compile_log", "caught", "caught_by",
                   "failures", "max_error_over_tolerance", "max_bias_ratio", "kind"});
  check::MutantOutcome m;
  m.mutant.id = r["id"].string();
  m.mutant.file = r["file"].string();
  m.mutant.description = r["description"].string();
  m.compiled = r["compiled"].boolean();
  m.compile_log = r["compile_log"].string();
  m.caught = r["caught"].boolean();
  const JsonReader by = r["caught_by"];
  for (size_t i = 0; i < by.arraySize(); ++i) m.caught_by.push_back(by.at(i).string());
  m.failures = r["failures"].integer(0, INT64_MAX);
  m.max_bound_ratio = readNumber(r["max_error_over_tolerance"]);
  if (r.has("max_bias_ratio")) m.max_bias_ratio = readNumber(r["max_bias_ratio"]);
  if (r.has("kind")) m.mutant.kind = r["kind"].string();
  if (m.caught != !m.caught_by.empty())
    r["caught"].fail("disagrees with caught_by (" + std::to_string(m.caught_by.size()) + " rows)");
  return m;
}

// --- Images and tables ----------------------------------------------------------------------

constexpr std::pair<StageImage::Kind, const char*> kKinds[] = {
    {StageImage::Kind::kRadiance, "radiance"},
    {StageImage::Kind::kDisplay, "display"},
    {StageImage::Kind::kError, "error"},
    {StageImage::Kind::kTable, "table"}};

json toJson(const StageImage& im) {
  const char* kind = "";
  for (const auto& [k, name] : kKinds)
    if (k == im.kind) kind = name;
  return {{"id", im.id},           {"group", im.group},
          {"caption", im.caption}, {"kind", kind},
          {"file", im.file},       {"width", im.width},
          {"height", im.height},   {"pixel_sha1", im.pixel_sha1}};
}

StageImage readImage(const JsonReader& r) {
  r.requireObject({"id", "group", "caption", "kind", "file", "width", "height", "pixel_sha1"});
  StageImage im;
  im.id = r["id"].string();
  im.group = r["group"].string();
  im.caption = r["caption"].string();
  const std::string kind = r["kind"].string();
  bool known = false;
  for (const auto& [k, name] : kKinds)
    if (kind == name) {
      im.kind = k;
      known = true;
    }
  if (!known)
    r["kind"].fail("unknown image kind \"" + kind + "\" (radiance, display, error, table)");
  im.file = r["file"].string();
  if (im.file.empty() || im.file.front() == '/' || im.file.find("..") != std::string::npos)
    r["file"].fail("expected a path inside the result's folder, got \"" + im.file + "\"");
  im.width = static_cast<int>(r["width"].integer(1, 1 << 16));
  im.height = static_cast<int>(r["height"].integer(1, 1 << 16));
  im.pixel_sha1 = r["pixel_sha1"].string();
  return im;
}

json toJson(const check::DataTable& t) {
  json rows = json::array();
  for (const auto& row : t.rows) {
    json cells = json::array();
    for (const auto& c : row)
      cells.push_back(std::holds_alternative<double>(c) ? number(std::get<double>(c))
                                                        : json(std::get<std::string>(c)));
    rows.push_back(cells);
  }
  return {{"id", t.id}, {"title", t.title}, {"columns", t.columns}, {"rows", rows}};
}

check::DataTable readTable(const JsonReader& r) {
  r.requireObject({"id", "title", "columns", "rows"});
  check::DataTable t{r["id"].string(), r["title"].string(), {}, {}};
  for (size_t c = 0; c < r["columns"].arraySize(); ++c)
    t.columns.push_back(r["columns"].at(c).string());
  const JsonReader rows = r["rows"];
  for (size_t i = 0; i < rows.arraySize(); ++i) {
    const JsonReader row = rows.at(i);
    if (row.arraySize() != t.columns.size())
      row.fail("expected " + std::to_string(t.columns.size()) + " cells (the columns), got " +
               std::to_string(row.arraySize()));
    std::vector<check::DataTable::Cell> cells;
    for (size_t c = 0; c < row.arraySize(); ++c) {
      const JsonReader cell = row.at(c);
      const std::string s = cell.json().is_string() ? cell.string() : "";
      if (cell.json().is_number() || s == "inf" || s == "-inf" || s == "nan")
        cells.emplace_back(readNumber(cell));
      else
        cells.emplace_back(cell.string());
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

// --- Stages ---------------------------------------------------------------------------------

const char* kindName(check::CheckSummary::Kind k) {
  switch (k) {
    case check::CheckSummary::Kind::kRow:
      return "row";
    case check::CheckSummary::Kind::kMeasurement:
      return "measurement";
    case check::CheckSummary::Kind::kMutants:
      return "mutants";
  }
  return "";
}

json closestJson(const check::StageResult& s) {
  const auto c = s.closest();
  if (!c) return nullptr;
  return {{"kind", kindName(c->kind)},
          {"group", c->group},
          {"name", c->name},
          {"pass", c->pass},
          {"closeness", number(c->closeness)},
          {"value", number(c->value)},
          {"where", c->where}};
}

template <class T, class Read>
std::vector<T> readArray(const JsonReader& r, Read read) {
  std::vector<T> out;
  for (size_t i = 0; i < r.arraySize(); ++i) out.push_back(read(r.at(i)));
  return out;
}

check::StageResult readStage(const JsonReader& r) {
  r.requireObject({"id", "title", "pass", "closest", "parameters", "rows", "measurements",
                   "mutants", "images", "tables", "timing", "shard", "partials"});
  check::StageResult s;
  s.id = r["id"].string();
  s.title = r["title"].string();
  if (!r["parameters"].json().is_object()) r["parameters"].fail("expected an object");
  s.parameters = r["parameters"].json();
  s.rows = readArray<check::Row>(r["rows"], readRow);
  s.measurements = readArray<check::Measurement>(r["measurements"], readMeasurement);
  if (!r["mutants"].json().is_null()) {
    const JsonReader m = r["mutants"];
    m.requireObject({"total", "caught", "list"});
    s.mutants = readArray<check::MutantOutcome>(m["list"], readMutant);
    if (m["total"].integer(0, INT64_MAX) != static_cast<int64_t>(s.mutants.size()))
      m["total"].fail("disagrees with the list's " + std::to_string(s.mutants.size()));
    if (m["caught"].integer(0, INT64_MAX) != s.mutantsCaught())
      m["caught"].fail("disagrees with the list's " + std::to_string(s.mutantsCaught()));
  }
  s.images = readArray<StageImage>(r["images"], readImage);
  s.tables = readArray<check::DataTable>(r["tables"], readTable);
  const JsonReader timing = r["timing"];
  timing.requireObject({"seconds", "phases"});
  s.timing.seconds = timing["seconds"].number();
  s.timing.phases = readArray<check::Timing::Phase>(timing["phases"], [](const JsonReader& p) {
    p.requireObject({"name", "seconds"});
    return check::Timing::Phase{p["name"].string(), p["seconds"].number()};
  });
  if (!r["closest"].json().is_null() && !r["closest"].json().is_object())
    r["closest"].fail("expected an object or null");
  if (const auto shard = r.optional("shard")) {
    try {
      s.shard = check::readShardRecord(shard->json());
    } catch (const std::invalid_argument& e) {
      shard->fail(e.what());
    }
    if (static_cast<int64_t>(s.mutants.size()) != static_cast<int64_t>(s.shard->mutants.size()))
      shard->fail("lists " + std::to_string(s.shard->mutants.size()) + " mutants, the stage has " +
                  std::to_string(s.mutants.size()));
  }
  if (const auto partials = r.optional("partials"))
    s.partials = readArray<check::PartialTerm>(*partials, readPartialTerm);
  agree(r["pass"], s.pass());
  return s;
}

json toJson(const gpu::DebugMessage& d) {
  return {{"source", d.source},
          {"type", d.type},
          {"severity", d.severity},
          {"id", d.id},
          {"message", d.text}};
}

gpu::DebugMessage readDebugMessage(const JsonReader& r) {
  r.requireObject({"source", "type", "severity", "id", "message"});
  return {r["source"].string(), r["type"].string(), r["severity"].string(),
          static_cast<unsigned>(r["id"].integer(0, UINT32_MAX)), r["message"].string()};
}

}  // namespace

json toJson(const check::StageResult& s) {
  json rows = json::array(), measurements = json::array(), images = json::array(),
       tables = json::array(), phases = json::array();
  for (const auto& r : s.rows) rows.push_back(toJson(r));
  for (const auto& m : s.measurements) measurements.push_back(toJson(m));
  for (const auto& im : s.images)
    if (!im.pixel_sha1.empty()) images.push_back(toJson(im));  // only images that were written
  for (const auto& t : s.tables) tables.push_back(toJson(t));
  for (const auto& p : s.timing.phases)
    phases.push_back({{"name", p.name}, {"seconds", p.seconds}});
  json mutants = nullptr;
  if (!s.mutants.empty()) {
    json list = json::array();
    for (const auto& m : s.mutants) list.push_back(toJson(m));
    mutants = {{"total", s.mutants.size()}, {"caught", s.mutantsCaught()}, {"list", list}};
  }
  json j{{"id", s.id},
         {"title", s.title},
         {"pass", s.pass()},
         {"closest", closestJson(s)},
         {"parameters", s.parameters},
         {"rows", rows},
         {"measurements", measurements},
         {"mutants", mutants},
         {"images", images},
         {"tables", tables},
         {"timing", {{"seconds", s.timing.seconds}, {"phases", phases}}}};
  if (s.shard) j["shard"] = check::toJson(*s.shard);
  if (!s.partials.empty()) {
    json partials = json::array();
    for (const auto& p : s.partials) partials.push_back(toJson(p));
    j["partials"] = partials;
  }
  return j;
}

json toJson(const check::ResultDocument& d) {
  json stages = json::array(), messages = json::array();
  for (const auto& s : d.stages) stages.push_back(toJson(s));
  for (const auto& m : d.gl_messages) messages.push_back(toJson(m));
  json j{{"schema", kResultSchema},
         {"schema_version", kResultSchemaVersion},
         {"tool", d.tool},
         {"pass", d.pass()},
         {"provenance", toJson(d.provenance)},
         {"stages", stages},
         {"gl_debug_messages", messages}};
  if (d.shard) j["shard"] = d.shard->text();
  if (d.merged_shards > 0) j["merged_shards"] = d.merged_shards;
  return j;
}

bool isResultDocument(const json& j) {
  if (!j.is_object()) return false;
  if (j.contains("schema") && j["schema"] == kResultSchema) return true;
  return j.contains("tool") && j["tool"].is_string() &&
         j["tool"].get<std::string>().rfind("pbrcheck ", 0) == 0;
}

check::ResultDocument readResultDocument(const json& j, const std::string& file) {
  const JsonReader r(j, file);
  if (!j.is_object()) r.fail("expected an object");
  if (!j.contains("schema_version")) {
    const std::string by = j.contains("pbrcheck") && j["pbrcheck"].is_string()
                               ? " (written by pbrcheck " + j["pbrcheck"].get<std::string>() + ")"
                               : "";
    throw InputError(file + ": a result of the previous schema, version 1" + by +
                     ", before results had one; this pbrcheck reads versions " +
                     std::to_string(kOldestReadableSchemaVersion) + " to " +
                     std::to_string(kResultSchemaVersion) +
                     ": run the command again with this version to compare");
  }
  const int64_t version = r["schema_version"].integer(1, INT32_MAX);
  if (version < kOldestReadableSchemaVersion || version > kResultSchemaVersion)
    r["schema_version"].fail("version " + std::to_string(version) + " is not one this pbrcheck " +
                             "reads (it reads " + std::to_string(kOldestReadableSchemaVersion) +
                             " to " + std::to_string(kResultSchemaVersion) + ")");
  r.requireObject({"schema", "schema_version", "tool", "pass", "provenance", "stages",
                   "gl_debug_messages", "shard", "merged_shards"});
  if (r["schema"].string() != kResultSchema)
    r["schema"].fail("expected \"" + std::string(kResultSchema) + "\"");
  check::ResultDocument d;
  d.tool = r["tool"].string();
  d.provenance = readProvenance(r["provenance"]);
  d.stages = readArray<check::StageResult>(r["stages"], readStage);
  d.gl_messages = readArray<gpu::DebugMessage>(r["gl_debug_messages"], readDebugMessage);
  if (const auto shard = r.optional("shard")) {
    try {
      d.shard = check::parseShard(shard->string(), "shard");
    } catch (const InputError& e) {
      shard->fail(e.what());
    }
  }
  if (const auto merged = r.optional("merged_shards"))
    d.merged_shards = static_cast<int>(merged->integer(1, check::kMaxShards));
  agree(r["pass"], d.pass());
  return d;
}

}  // namespace pbrcheck::reports
