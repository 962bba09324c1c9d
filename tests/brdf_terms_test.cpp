// The table of BRDF rows (check/brdf_terms.h) is complete and consistent: every function
// brdf/brdf.glsl defines is a row (or a helper checked through one), every row names a function of
// the contract, and the kernel's record is laid out from the rows a shader defines. (That each row
// catches a bug: mutation_test's EveryRowCatchesAMutant.)
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "check/brdf_terms.h"
#include "io/files.h"

namespace pbrcheck::check {
namespace {

// "F_Schlick(float, vec3, float)" of a prototype or a definition's head.
std::string signature(const std::string& name, const std::string& parameters) {
  static const std::regex type(R"((\w+)\s+\w+\s*(,|$))");
  std::string types;
  for (auto it = std::sregex_iterator(parameters.begin(), parameters.end(), type);
       it != std::sregex_iterator(); ++it)
    types += (types.empty() ? "" : ", ") + (*it)[1].str();
  return name + "(" + types + ")";
}

std::set<std::string> definedFunctions(const std::string& glsl) {
  static const std::regex head(
      R"(^(?:vec[234]|float|SceneVectors|MatProps)\s+(\w+)\s*\(([^)]*)\)\s*\{)",
      std::regex::multiline);
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(glsl.begin(), glsl.end(), head); it != std::sregex_iterator();
       ++it)
    out.insert(signature((*it)[1], (*it)[2]));
  return out;
}

std::string rowSignature(const BrdfTerm& t) {
  static const std::regex head(R"(^\w+\s+(\w+)\s*\(([^)]*)\))");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(t.entry.prototype, m, head)) << t.entry.prototype;
  return signature(m[1], m[2]);
}

TEST(BrdfTerms, EveryFunctionOfTheShippedShaderIsARow) {
  const std::string glsl = readTextFile(std::string(PBRCHECK_SOURCE_DIR) + "/brdf/brdf.glsl");
  std::set<std::string> rows;
  for (const auto& t : brdfTerms()) rows.insert(rowSignature(t));
  // Helpers that the rows check through their callers.
  const std::set<std::string> helpers = {"G_SchlickGGX(float, float)", "schlickK(float)"};
  const auto defined = definedFunctions(glsl);
  EXPECT_GE(defined.size(), 12u);
  for (const auto& f : defined)
    EXPECT_TRUE(rows.count(f) || helpers.count(f))
        << f << " is defined by brdf/brdf.glsl but is no row of check/brdf_terms.cpp";
  for (const auto& r : rows)
    EXPECT_TRUE(defined.count(r)) << r << " is a row but brdf/brdf.glsl does not define it";
}

TEST(BrdfTerms, RowsAreUniqueAndComplete) {
  std::set<std::string> names;
  for (const auto& t : brdfTerms()) {
    EXPECT_TRUE(names.insert(t.name).second) << "two rows named " << t.name;
    EXPECT_FALSE(t.components.empty()) << t.name;
    EXPECT_LE(t.components.size(), 16u) << t.name;
    EXPECT_TRUE(t.reference) << t.name << " has no reference";
    EXPECT_NE(t.glsl.find("o["), std::string::npos) << t.name << " stores nothing";
    EXPECT_NE(t.name.find(rowSignature(t).substr(0, rowSignature(t).find('('))), std::string::npos)
        << t.name << " is not named after its function";
  }
}

TEST(BrdfTerms, TheRecordHoldsTheRowsTheShaderDefines) {
  const std::string glsl = readTextFile(std::string(PBRCHECK_SOURCE_DIR) + "/brdf/brdf.glsl");
  const BrdfTermLayout all = brdfTermLayout(glsl);
  EXPECT_EQ(all.terms.size(), brdfTerms().size());
  int slots = 0;
  for (size_t k = 0; k < all.terms.size(); ++k) {
    EXPECT_EQ(all.first_slot[k], slots);
    slots += all.terms[k]->slots();
  }
  EXPECT_EQ(all.slots, slots);
  // Without the optional overload, its row is left out and the record shrinks by its slot.
  std::string without = glsl;
  const auto at = without.find("vec3 F_Schlick(float LoH, vec3 f0, float f90)");
  ASSERT_NE(at, std::string::npos);
  without.replace(at, 4, "vec4");
  const BrdfTermLayout some = brdfTermLayout(without);
  EXPECT_EQ(some.index("F_Schlick(f90)"), -1);
  EXPECT_EQ(some.slots, all.slots - 1);
  EXPECT_NE(termStoresGlsl(all).find("F_Schlick(t.sv.LoH, t.f0, f90)"), std::string::npos);
  EXPECT_EQ(termStoresGlsl(some).find("F_Schlick(t.sv.LoH, t.f0, f90)"), std::string::npos);
  EXPECT_NE(termStoresGlsl(all).find("const uint TERM_SLOTS = " + std::to_string(all.slots) + "u;"),
            std::string::npos);
}

TEST(BrdfTerms, TheContractListsTheRequiredRowsAndTheStructs) {
  size_t required = 0;
  for (const auto& t : brdfTerms()) required += t.optional ? 0 : 1;
  EXPECT_EQ(brdfEntryPoints().size(), required + 3);
  for (const auto& t : brdfTerms())
    for (const auto& e : brdfEntryPoints()) {
      if (e.prototype == t.entry.prototype) {
        EXPECT_FALSE(t.optional) << t.name << ": an optional row's function is not required";
      }
    }
}

}  // namespace
}  // namespace pbrcheck::check
