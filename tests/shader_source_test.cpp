// #include resolution and compiler-log mapping (gpu/shader_source.h), without a GPU.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gpu/shader_source.h"
#include "io/error.h"
#include "support/fixtures.h"

namespace pbrcheck::gpu {
namespace {

namespace fs = std::filesystem;

class ShaderSourceTest : public test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    fs::create_directories(dir_ / "lib");
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
};

TEST_F(ShaderSourceTest, NestedIncludesGetSourceStringNumbersAndLineDirectives) {
  write("main.comp", "#version 450 core\n#include \"lib/a.glsl\"\nvoid main() {}\n");
  write("lib/a.glsl", "// a\n#include \"b.glsl\"\nfloat a() { return b(); }\n");
  write("lib/b.glsl", "float b() { return 1.0; }\n");
  const auto s = loadShaderSource(dir_ / "main.comp", {});
  ASSERT_EQ(s.files.size(), 3u);
  EXPECT_EQ(fs::path(s.files[1]).filename(), "a.glsl");
  EXPECT_EQ(fs::path(s.files[2]).filename(), "b.glsl");  // found beside a.glsl, in lib/
  EXPECT_EQ(s.text.rfind("#version 450 core\n", 0), 0u) << "#version stays first";
  EXPECT_NE(s.text.find("#line 1000001 1\n// a\n"), std::string::npos) << "line 1 of string 1";
  EXPECT_NE(s.text.find("#line 2000001 2\nfloat b()"), std::string::npos);
  EXPECT_NE(s.text.find("#line 1000003 1\nfloat a()"), std::string::npos)
      << "back in a.glsl, line 3";
  EXPECT_NE(s.text.find("#line 3 0\nvoid main()"), std::string::npos) << "back in main, line 3";
}

TEST_F(ShaderSourceTest, IncludeDirectoriesAndOverrides) {
  write("main.comp", "#version 450 core\n#include \"brdf/brdf.glsl\"\n#include \"lib.glsl\"\n");
  write("lib/lib.glsl", "float fromLib;\n");
  IncludeOptions options;
  options.include_dirs = {dir_ / "lib"};
  options.overrides["brdf/brdf.glsl"] = {"my_brdf.glsl", "float mine;\n", dir_};
  const auto s = loadShaderSource(dir_ / "main.comp", options);
  EXPECT_EQ(s.files[1], "my_brdf.glsl");
  EXPECT_NE(s.text.find("float mine;"), std::string::npos);
  EXPECT_NE(s.text.find("float fromLib;"), std::string::npos);
}

TEST_F(ShaderSourceTest, IncludesInsideBlockCommentsAreIgnored) {
  write("main.comp", "#version 450 core\n/*\n#include \"missing.glsl\"\n*/\nvoid main() {}\n");
  EXPECT_NO_THROW(loadShaderSource(dir_ / "main.comp", {}));
}

TEST_F(ShaderSourceTest, MissingIncludeNamesFileAndLine) {
  write("main.comp", "#version 450 core\n\n#include \"nowhere.glsl\"\n");
  try {
    loadShaderSource(dir_ / "main.comp", {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("main.comp:3: cannot find include \"nowhere.glsl\""),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ShaderSourceTest, IncludeCycleIsAnError) {
  write("main.comp", "#version 450 core\n#include \"a.glsl\"\n");
  write("a.glsl", "#include \"b.glsl\"\n");
  write("b.glsl", "#include \"a.glsl\"\n");
  EXPECT_THROW(loadShaderSource(dir_ / "main.comp", {}), InputError);
}

TEST_F(ShaderSourceTest, VersionInAnIncludedFileIsAnError) {
  write("main.comp", "#version 450 core\n#include \"a.glsl\"\n");
  write("a.glsl", "#version 450 core\n");
  try {
    loadShaderSource(dir_ / "main.comp", {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.glsl:1: #version"), std::string::npos) << e.what();
  }
}

TEST(CompilerLog, MapsMesaNvidiaAndAmdFormats) {
  const std::vector<std::string> files = {"kernel.comp", "brdf/brdf.glsl"};
  EXPECT_EQ(mapCompilerLog("1:12(5): error: syntax error\n", files),
            "brdf/brdf.glsl:12:5: error: syntax error\n");
  EXPECT_EQ(mapCompilerLog("0(7) : error C1008: undefined variable \"x\"\n", files),
            "kernel.comp:7: error C1008: undefined variable \"x\"\n");
  EXPECT_EQ(mapCompilerLog("ERROR: 1:3: 'x' : undeclared identifier\n", files),
            "brdf/brdf.glsl:3: ERROR: 'x' : undeclared identifier\n");
  EXPECT_EQ(mapCompilerLog("some other line\n", files), "some other line\n");
  // Found by fuzz/shader_source_fuzzer.cpp: a string number beyond size_t threw std::out_of_range.
  EXPECT_EQ(mapCompilerLog("99999999999999999999999:2(1): error: x\n", files),
            "source 99999999999999999999999:2:1: error: x\n");
}

// An included file's line carries its string (N * 10^6 + L): Mesa 22 reports some errors (an
// unknown function, a bad initializer) with string 0, and the line still names the file.
TEST(CompilerLog, LinesOfIncludedFilesNameTheirFileWhateverTheStringReported) {
  const std::vector<std::string> files = {"kernel.comp", "brdf/brdf.glsl", "user.glsl"};
  EXPECT_EQ(mapCompilerLog("0:2000031(20): error: no function with name 'f'\n", files),
            "user.glsl:31:20: error: no function with name 'f'\n");
  EXPECT_EQ(mapCompilerLog("1(1000007) : error C1008: x\n", files),
            "brdf/brdf.glsl:7: error C1008: x\n");
  EXPECT_EQ(mapCompilerLog("0:9000001(1): error: x\n", files), "source 9:1:1: error: x\n");
}

}  // namespace
}  // namespace pbrcheck::gpu
