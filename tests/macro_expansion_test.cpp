// The bound on macro expansion (gpu/macro_expansion.h): it counts tokens as the preprocessor
// would replace them, finds the bombs (object-like and function-like) at once, and leaves the
// shipped shaders far below the limit.
#include "gpu/macro_expansion.h"

#include <gtest/gtest.h>

#include <chrono>

#include "gpu/program.h"
#include "gpu/shader_library.h"

namespace pbrcheck::gpu {
namespace {

ShaderSource source(const std::string& text) { return {text, {"test.glsl"}}; }

uint64_t tokens(const std::string& text) { return measureMacroExpansion(source(text)).tokens; }

TEST(MacroExpansion, CountsTokensAsThePreprocessorReplacesThem) {
  EXPECT_EQ(tokens("float x = 1.0;\n"), 5u);
  EXPECT_EQ(tokens("#define TWO a a\nTWO TWO\n"), 4u);
  EXPECT_EQ(tokens("#define F(x, y) x + y\nF(a b, c)\n"), 4u) << "a b + c";
  EXPECT_EQ(tokens("#define F(x) x\nF\n"), 1u) << "a function-like name without ( stays";
  EXPECT_EQ(tokens("#define X X X\nX\n"), 2u) << "no replacement inside its own expansion";
  EXPECT_EQ(tokens("#define A B\n#define B A\nA\n"), 1u) << "A -> B -> A stops";
  EXPECT_EQ(tokens("#define T a a\n#undef T\nT\n"), 1u);
  EXPECT_EQ(tokens("// #define T a a\n/* T T */ x\n"), 1u) << "comments hold no tokens";
  EXPECT_EQ(tokens("#define L a \\\n  b\nL\n"), 2u) << "a continued definition";
}

TEST(MacroExpansion, AnObjectLikeBombIsMeasuredAtOnce) {
  std::string text = "#define S0 x\n";
  for (int k = 1; k <= 60; ++k)
    text += "#define S" + std::to_string(k) + " S" + std::to_string(k - 1) + " S" +
            std::to_string(k - 1) + "\n";
  text += "float y = S60;\n";
  const MacroExpansion e = measureMacroExpansion(source(text));  // 2^60 tokens, counted, not made
  EXPECT_GT(e.tokens, kMaxExpandedTokens);
  EXPECT_EQ(e.worst, "S60");
  EXPECT_EQ(e.where, "test.glsl:62");
}

TEST(MacroExpansion, AFunctionLikeBombIsMeasuredAtOnce) {
  std::string text = "#define F0(x) x x\n";
  for (int k = 1; k <= 40; ++k)
    text += "#define F" + std::to_string(k) + "(x) F" + std::to_string(k - 1) + "(F" +
            std::to_string(k - 1) + "(x))\n";
  text += "F40(y)\n";
  EXPECT_GT(tokens(text), kMaxExpandedTokens);
}

TEST(MacroExpansion, CheckNamesTheFileTheLineAndTheMacro) {
  const std::string text =
      "#version 450\n#line 1000001 1\n#define A b b b b\n#define B A A A A\n"
      "#define C B B B B\n#define D C C C C\n#define E D D D D\n"
      "#define G E E E E\n#define H G G G G\n#define I H H H H\n"
      "#define J I I I I\nJ\n";
  try {
    checkMacroExpansion({text, {"top.comp", "brdf/my.glsl"}});
    FAIL() << "4^9 tokens passed";
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("brdf/my.glsl:10: the macro J expands"), std::string::npos)
        << e.what();
  }
}

// The limit's margin: every shipped program is at least 5x below it.
TEST(MacroExpansion, TheShippedShadersAreFarBelowTheLimit) {
  for (const char* file :
       {"render/shaders/frame.frag", "render/shaders/post.frag", "render/shaders/skybox.frag",
        "ibl/bake/prefilter.comp", "ibl/bake/irradiance.comp"}) {
    const MacroExpansion e = measureMacroExpansion(loadProjectShader(file));
    EXPECT_LT(e.tokens * 5, kMaxExpandedTokens) << file << ": " << e.tokens << " tokens";
    RecordProperty(file, static_cast<int>(e.tokens));
  }
}

}  // namespace
}  // namespace pbrcheck::gpu
