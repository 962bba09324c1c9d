// The stage model (check/stage.h): a stage passes when every row, every measurement with a
// threshold and every mutant does; the check closest to failing is the worst failure, else the
// largest fraction of its limit; a mutant's outcome names the rows that caught it.
#include <gtest/gtest.h>

#include <cmath>

#include "check/stage.h"

namespace pbrcheck::check {
namespace {

Row row(const std::string& name, double ratio, int64_t failures, const std::string& group = "") {
  Row r;
  r.group = group;
  r.stats.term = name;
  r.stats.max_bound_ratio = ratio;
  r.stats.failures = failures;
  r.where = name + " at somewhere";
  return r;
}

MutantOutcome mutant(const std::string& id, bool caught, double ratio) {
  MutantOutcome m;
  m.mutant.id = id;
  m.caught = caught;
  m.max_bound_ratio = ratio;
  if (caught) m.caught_by = {"D_GGX"};
  return m;
}

// A row whose bias fails fails the stage although no value does, and is the closest to failing,
// placed by its bias.
TEST(StageResult, ARowFailsByItsBiasAlone) {
  StageResult s;
  s.rows = {row("D_GGX", 0.7, 0), row("G_Smith", 0.9, 0)};
  BiasStats& b = s.rows[0].stats.bias;
  b.checked = true;
  b.values = 1000;
  b.mean = 8e-7;
  b.threshold = 5e-7;
  b.ratio = 1.6;
  EXPECT_FALSE(s.rows[0].pass());
  EXPECT_FALSE(s.pass());
  const auto c = s.closest();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->name, "D_GGX");
  EXPECT_DOUBLE_EQ(c->closeness, 1.6);
  EXPECT_EQ(c->where.rfind("bias: mean relative error +8e-07 over 1000 values", 0), 0u) << c->where;
}

TEST(StageResult, PassesWhenEveryCheckPasses) {
  StageResult s;
  s.rows = {row("D_GGX", 0.3, 0), row("G_Smith", 0.6, 0)};
  s.measurements = {{"sky", "irradiance RMS", 0.002, 0.005, ""}, {"sky", "a figure", 1e9, {}, ""}};
  s.mutants = {mutant("alpha-is-roughness", true, 1e8)};
  EXPECT_TRUE(s.pass()) << "a figure without a threshold is not a check";
  EXPECT_EQ(s.checks().size(), 4u) << "two rows, one checked measurement, the mutants as one";
}

TEST(StageResult, FailsOnAFailingRowMeasurementOrSurvivingMutant) {
  StageResult a;
  a.rows = {row("D_GGX", 2.0, 3)};
  EXPECT_FALSE(a.pass());
  StageResult b;
  b.measurements = {{"", "split sum", 3.0, 2.2, ""}};
  EXPECT_FALSE(b.pass());
  StageResult c;
  c.mutants = {mutant("survivor", false, 0.5)};
  EXPECT_FALSE(c.pass());
  StageResult d;
  d.mutants = {mutant("broken", true, 10.0)};
  d.mutants[0].compiled = false;
  EXPECT_FALSE(d.pass()) << "a mutant that does not compile proves nothing";
}

TEST(StageResult, ClosestToFailingRanksFailuresFirstThenTheFractionOfTheLimit) {
  StageResult s;
  s.rows = {row("D_GGX", 0.3, 0), row("F_Schlick", 0.9, 0)};
  s.measurements = {{"sky", "irradiance RMS", 0.004, 0.005, "texel (1, 2)"}};
  auto c = s.closest();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->name, "F_Schlick");
  EXPECT_DOUBLE_EQ(c->closeness, 0.9);
  s.measurements[0].value = 0.0049;  // 0.98 of its threshold
  EXPECT_EQ(s.closest()->name, "irradiance RMS");
  EXPECT_EQ(s.closest()->where, "texel (1, 2)");
  s.rows.push_back(row("G_Smith", 1.5, 1));
  s.measurements[0].value = 1.0;  // 200 times its threshold: fails worse, but G fails too
  const auto worst = s.closest();
  EXPECT_FALSE(worst->pass);
  EXPECT_EQ(worst->name, "irradiance RMS") << "among failures, the farthest past its limit";
}

TEST(StageResult, MutantsAreOneCheckRankedByTheNarrowestCatch) {
  StageResult s;
  s.mutants = {mutant("wide", true, 1e6), mutant("narrow", true, 20.0)};
  const auto c = s.closest();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, CheckSummary::Kind::kMutants);
  EXPECT_DOUBLE_EQ(c->closeness, 1.0 / 20.0);
  EXPECT_EQ(c->where, "narrowest: narrow");
  EXPECT_EQ(c->value, 2.0);
  s.mutants.push_back(mutant("survivor", false, 0.5));
  EXPECT_TRUE(std::isinf(s.closest()->closeness));
  EXPECT_EQ(s.closest()->where, "survived: survivor");
}

TEST(MutantOutcome, NamesEveryFailingRowOnce) {
  Mutant m{"k-from-alpha", "k from alpha", "a", "b", "brdf/brdf.glsl"};
  const auto out = mutantOutcome(
      m, {row("G_Smith", 5.0, 10, "bake: sky"), row("G_Smith", 4.0, 2, "bake: studio"),
          row("D_GGX", 0.5, 0), row("specularBRDF", 1e3, 40)});
  EXPECT_TRUE(out.caught);
  EXPECT_EQ(out.caught_by, (std::vector<std::string>{"G_Smith", "specularBRDF"}));
  EXPECT_EQ(out.failures, 52);
  EXPECT_DOUBLE_EQ(out.max_bound_ratio, 1e3);
  const auto none = mutantOutcome(m, {row("D_GGX", 0.5, 0)});
  EXPECT_FALSE(none.caught);
  EXPECT_FALSE(none.pass());
}

TEST(DataTable, CellsAreNumbersOrTexts) {
  DataTable t{"split_sum", "", {"environment", "NoV"}, {{std::string("builtin:sky"), 0.5}}};
  EXPECT_EQ(t.column("NoV"), 1);
  EXPECT_EQ(t.column("absent"), -1);
  EXPECT_EQ(t.text(0, 0), "builtin:sky");
  EXPECT_EQ(t.number(0, 1), 0.5);
  EXPECT_TRUE(std::isnan(t.number(0, 0)));
  EXPECT_TRUE(std::isnan(t.number(3, 1)));
}

}  // namespace
}  // namespace pbrcheck::check
