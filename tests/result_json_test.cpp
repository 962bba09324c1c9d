// The result schema (reports/result_json.h) is written and read in one place: a document read
// back is the document written (every field, infinities and NaNs included), and the reader refuses
// what the writer would not write, naming the file and the JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "io/error.h"
#include "reports/result_json.h"

namespace pbrcheck::reports {
namespace {

using nlohmann::json;

check::Row row(const std::string& name) {
  check::TermAccumulator acc(name, {"r", "g", "b"});
  acc.setProfileContext(0.3, 0.7);
  acc.add(0, 0, 1.0f, ref::GlslFloat::withBound(1.0, 1e-7));
  acc.add(0, 1, 0.5f, ref::GlslFloat::withBound(0.5000001, 1e-8));
  acc.add(1, 2, NAN, ref::GlslFloat::withBound(0.25, 1e-8));  // a NaN where the reference is finite
  acc.add(2, 0, 2.0f, ref::GlslFloat::withBound(2.0, INFINITY));  // unbounded
  return {"bake: builtin:sky", acc.finish(), "sample 1, b", "N = (0, 0, 1)"};
}

check::ResultDocument document() {
  check::ResultDocument d;
  d.tool = "pbrcheck validate";
  d.provenance = {{"0.1.0", "0123456789ab"},
                  {"pbrcheck validate --out 'a b'", "2026-12-17T07:00:00Z", "host"},
                  {"surfaceless", "llvmpipe", "Mesa", "4.5 (Core Profile)", "4.50", "swrast"}};
  check::StageResult s;
  s.id = "ibl";
  s.title = "Image-based lighting";
  s.parameters = {{"lookup_samples", 20000}, {"environments", {"builtin:sky"}}};
  s.rows = {row("integrateDFG")};
  s.measurements = {
      {"builtin:sky", "irradiance RMS relative error", 0.0025, 0.005, "texel (0, 16)"},
      {"builtin:sky", "3-band SH", INFINITY, std::nullopt, ""}};
  check::MutantOutcome m;
  m.mutant = {"lut-axes-swapped", "the LUT read with (roughness, NoV)", "", "", "ibl/ibl.glsl"};
  m.caught = true;
  m.caught_by = {"sampleDFG"};
  m.failures = 12;
  m.max_bound_ratio = 6.78e11;
  s.mutants = {m};
  check::StageImage im;
  im.id = "dfg_error";
  im.group = "builtin:sky";
  im.caption = "error / tolerance";
  im.kind = check::StageImage::Kind::kError;
  im.file = "images/dfg_error.exr";
  im.width = 32;
  im.height = 32;
  im.pixel_sha1 = "abc";
  s.images = {im};
  s.tables = {{"furnace",
               "white furnace",
               {"roughness", "albedo", "note"},
               {{0.5, 0.9, std::string("x")}, {1.0, NAN, std::string("y")}}}};
  s.timing = {3.5, {{"equivalence", 1.5}, {"mutants", 2.0}}};
  d.stages = {s};
  d.gl_messages = {{"API", "OTHER", "LOW", 7, "a message"}};
  return d;
}

TEST(ResultJson, ADocumentReadBackIsTheDocumentWritten) {
  const json written = toJson(document());
  EXPECT_EQ(written["schema"], "pbrcheck-result");
  EXPECT_EQ(written["schema_version"], 3);
  const check::ResultDocument read = readResultDocument(json::parse(written.dump()), "r.json");
  EXPECT_EQ(toJson(read).dump(), written.dump());
  const auto& row = read.stages[0].rows[0];
  EXPECT_EQ(row.stats.gpu_nan, 1);
  EXPECT_EQ(row.stats.unbounded, 1);
  EXPECT_FALSE(row.stats.by_roughness.empty());
  EXPECT_TRUE(std::isinf(read.stages[0].measurements[1].value));
  EXPECT_TRUE(std::isnan(read.stages[0].tables[0].number(1, 1)));
  EXPECT_EQ(read.provenance.invocation.command, "pbrcheck validate --out 'a b'");
}

TEST(ResultJson, TheVerdictsAreTheNumbersVerdicts) {
  const auto d = document();
  EXPECT_FALSE(d.pass()) << "the row has failures";
  const json j = toJson(d);
  EXPECT_FALSE(j["pass"].get<bool>());
  EXPECT_FALSE(j["stages"][0]["rows"][0]["pass"].get<bool>());
  EXPECT_EQ(j["stages"][0]["closest"]["name"], "integrateDFG");
}

// Each case: a change to a written document and what the error must say.
struct Broken {
  const char* name;
  std::function<void(json&)> change;
  const char* expected;
};

class ResultJsonRefuses : public ::testing::TestWithParam<Broken> {};

TEST_P(ResultJsonRefuses, NamingTheFileAndThePath) {
  json j = toJson(document());
  GetParam().change(j);
  try {
    readResultDocument(j, "r.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("r.json", 0), 0u) << what;
    EXPECT_NE(what.find(GetParam().expected), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ResultJsonRefuses,
    ::testing::Values(
        Broken{"previous_schema", [](json& j) { j.erase("schema_version"); },
               "the previous schema, version 1"},
        Broken{"future_schema", [](json& j) { j["schema_version"] = 4; },
               "/schema_version: version 4 is not one this pbrcheck reads"},
        Broken{"unknown_key", [](json& j) { j["stages"][0]["extra"] = 1; },
               "/stages/0/extra: unknown key"},
        Broken{"a_pass_that_fails", [](json& j) { j["stages"][0]["rows"][0]["pass"] = true; },
               "/stages/0/rows/0/pass: says true, but its numbers say it fails"},
        Broken{"document_pass", [](json& j) { j["pass"] = true; }, "/pass: says true"},
        Broken{"wrong_type", [](json& j) { j["stages"][0]["rows"][0]["failures"] = "many"; },
               "/stages/0/rows/0/failures: expected an integer, got a string"},
        Broken{"bad_number", [](json& j) { j["stages"][0]["measurements"][0]["value"] = "big"; },
               "/stages/0/measurements/0/value: expected a number (or \"inf\""},
        Broken{"mutant_count", [](json& j) { j["stages"][0]["mutants"]["caught"] = 0; },
               "/stages/0/mutants/caught: disagrees with the list's 1"},
        Broken{"image_outside", [](json& j) { j["stages"][0]["images"][0]["file"] = "../x.exr"; },
               "/stages/0/images/0/file: expected a path inside the result's folder"},
        Broken{"table_cells", [](json& j) { j["stages"][0]["tables"][0]["rows"][0].erase(0); },
               "/stages/0/tables/0/rows/0: expected 3 cells"},
        Broken{"profile_bins",
               [](json& j) { j["stages"][0]["rows"][0]["by_NoV"]["values"].erase(0); },
               "/stages/0/rows/0/by_NoV/values: expected 20 values"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(ResultJson, RecognisesResultsOfEitherSchema) {
  EXPECT_TRUE(isResultDocument(toJson(document())));
  EXPECT_TRUE(isResultDocument(json{{"tool", "pbrcheck validate"}}));  // version 1
  EXPECT_FALSE(isResultDocument(json{{"context", {}}, {"benchmarks", json::array()}}));
  EXPECT_FALSE(isResultDocument(json{{"hello", 1}}));
}

}  // namespace
}  // namespace pbrcheck::reports
