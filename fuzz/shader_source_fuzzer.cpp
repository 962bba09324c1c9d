// libFuzzer target: the GLSL #include resolver (gpu/shader_source.h). The bytes are a shader's
// text, resolved by loadShaderSourceText in a scratch folder that holds a few files to include
// (nested includes, an include directory, a file with #version, one that includes itself, and the
// input itself as fuzz.glsl), with an override and a define; then mapCompilerLog maps the same
// bytes, read as a compiler log, onto the source-string names.
#include <string>

#include "fuzz/fuzz_support.h"
#include "gpu/shader_source.h"

namespace {

namespace fs = std::filesystem;
using namespace pbrcheck;

fs::path shaderDir() { return fuzz::scratchDir() / "glsl"; }

const gpu::IncludeOptions& options() {
  static const gpu::IncludeOptions o = [] {
    gpu::IncludeOptions opt;
    opt.include_dirs = {shaderDir() / "lib"};
    opt.overrides["brdf/brdf.glsl"] = {"brdf.glsl (mutated)",
                                       "#include \"common.glsl\"\nfloat D(float x) { return x; }\n",
                                       shaderDir()};
    opt.defines = {"PBRCHECK_FUZZ 1"};
    return opt;
  }();
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path d = shaderDir();
  fuzz::writeFile(d / "common.glsl", "// common\nfloat sq(float x) { return x * x; }\n");
  fuzz::writeFile(d / "nested.glsl",
                  "#include \"common.glsl\"\n/* #include \"missing.glsl\" */\n"
                  "float cube(float x) { return sq(x) * x; }\n");
  fuzz::writeFile(d / "sub/inner.glsl", "#include \"../common.glsl\"  // up one\n");
  fuzz::writeFile(d / "lib/library.glsl", "#include <common.glsl>\nconst float kLib = 1.0;\n");
  fuzz::writeFile(d / "lib/common.glsl", "float libSq(float x) { return x * x; }\n");
  fuzz::writeFile(d / "versioned.glsl", "#version 460\nvoid f() {}\n");
  fuzz::writeFile(d / "self.glsl", "#include \"self.glsl\"\n");
  (void)options();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::bytes(data, size);
  fuzz::writeFile(shaderDir() / "fuzz.glsl", text);
  gpu::ShaderSource source;
  const bool accepted = fuzz::acceptsOrInputError(
      [&] { source = gpu::loadShaderSourceText("fuzz.glsl", text, shaderDir(), options()); });
  if (accepted && source.files.empty()) fuzz::fail("a resolved shader with no source strings");
  (void)gpu::mapCompilerLog(text, accepted ? source.files : std::vector<std::string>{"fuzz.glsl"});
  return 0;
}
