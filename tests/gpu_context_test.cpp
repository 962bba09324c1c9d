// The headless OpenGL context (gpu/context.h) and programs: on a machine without a GPU this runs
// on Mesa's llvmpipe through the surfaceless EGL platform.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <filesystem>
#include <fstream>

#include "gpu/buffer.h"
#include "gpu/context.h"
#include "gpu/program.h"
#include "gpu/shader_source.h"

namespace pbrcheck::gpu {
namespace {

TEST(GpuContext, OpenGl45CoreWithRendererStrings) {
  auto ctx = Context::create();
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 45);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_FALSE(ctx->info().renderer.empty());
  EXPECT_FALSE(ctx->info().vendor.empty());
  EXPECT_FALSE(ctx->info().version.empty());
  EXPECT_EQ(ctx->info().platform, "surfaceless");
}

TEST(GpuContext, KhrDebugMessagesAreCollected) {
  auto ctx = Context::create();
  ctx->takeDebugMessages();
  glBindBuffer(0x1234, 0);  // GL_INVALID_ENUM
  const auto messages = ctx->takeDebugMessages();
  ASSERT_FALSE(messages.empty());
  EXPECT_EQ(messages.front().type, "error");
  EXPECT_TRUE(ctx->takeDebugMessages().empty());
}

TEST(GpuContext, DeviceIndexOutOfRangeIsAnInputError) {
  try {
    Context::create({.device = 99});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no EGL device 99"), std::string::npos) << e.what();
  }
}

TEST(GpuContext, EglDevicesAreListed) {
  const auto devices = listEglDevices();
  ASSERT_FALSE(devices.empty()) << "Mesa offers at least its software device";
  for (const auto& d : devices) EXPECT_FALSE(d.renderer.empty());
}

// Storage buffers round-trip floats bit-exactly through a compute shader.
TEST(GpuProgram, ComputeShaderRoundTripsFloatsExactly) {
  auto ctx = Context::create();
  const auto src = loadShaderSourceText(
      "double.comp",
      "#version 450 core\nlayout(local_size_x = 64) in;\n"
      "layout(std430, binding = 0) buffer B { float v[]; };\n"
      "void main() { v[gl_GlobalInvocationID.x] = v[gl_GlobalInvocationID.x] * 2.0; }\n",
      {}, {});
  const Program p = Program::compute(src);
  std::vector<float> data(256);
  for (size_t i = 0; i < data.size(); ++i) data[i] = 1.0f / static_cast<float>(i + 3);
  const auto buffer = StorageBuffer::from(std::span<const float>(data));
  buffer.bindBase(0);
  glUseProgram(p.id());
  glDispatchCompute(4, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  const auto out = buffer.read<float>(data.size());
  for (size_t i = 0; i < data.size(); ++i) ASSERT_EQ(out[i], data[i] * 2.0f);
}

// A compile error names the included file and the line in it, not the assembled source.
TEST(GpuProgram, CompileErrorsNameTheOriginalFileAndLine) {
  auto ctx = Context::create();
  const auto dir =
      std::filesystem::temp_directory_path() / ("pbrcheck_ctx_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "inc.glsl") << "float ok() { return 1.0; }\n\nfloat bad() { return nope; }\n";
  std::ofstream(dir / "main.comp") << "#version 450 core\nlayout(local_size_x = 1) in;\n"
                                      "#include \"inc.glsl\"\nvoid main() {}\n";
  try {
    Program::compute(loadShaderSource(dir / "main.comp", {}));
    FAIL();
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find("inc.glsl:3:"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pbrcheck::gpu
