// GL faults (gpu/gl_faults.h): a GL error or a KHR_debug message of high severity after a stage's
// GPU work becomes a GlFault naming the call and the error, once; a map larger than the GPU's
// largest texture is an input error naming its file, with exit code 2 and nothing written.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <fstream>

#include "gpu/context.h"
#include "gpu/gl_faults.h"
#include "io/image_io.h"
#include "support/fixtures.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;

class GlFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ctx_ = gpu::Context::create(); }
  static void TearDownTestSuite() { ctx_.reset(); }
  static std::unique_ptr<gpu::Context> ctx_;
};
std::unique_ptr<gpu::Context> GlFaults::ctx_;

std::string faultOf(const std::string& what) {
  try {
    gpu::checkGlFaults(what);
  } catch (const gpu::GlFault& e) {
    return e.what();
  }
  return "";
}

TEST_F(GlFaults, NoFaultAfterCleanWork) {
  GLuint buffer = 0;
  glCreateBuffers(1, &buffer);
  glNamedBufferData(buffer, 64, nullptr, GL_STATIC_DRAW);
  glDeleteBuffers(1, &buffer);
  EXPECT_EQ(faultOf("clean work"), "");
}

TEST_F(GlFaults, AGlErrorNamesTheCallAndTheError) {
  glBindBuffer(GL_TEXTURE_2D, 0);  // not a buffer target: GL_INVALID_ENUM
  const std::string fault = faultOf("glBindBuffer in a test");
  EXPECT_NE(fault.find("glBindBuffer in a test"), std::string::npos) << fault;
  EXPECT_NE(fault.find("GL_INVALID_ENUM"), std::string::npos) << fault;
  EXPECT_EQ(faultOf("the next stage"), "") << "each fault is reported once";
  ctx_->takeDebugMessages();
}

TEST_F(GlFaults, AHighSeverityDebugMessageIsAFault) {
  const char* text = "a high-severity message from the test";
  glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_ERROR, 7, GL_DEBUG_SEVERITY_HIGH,
                       -1, text);
  const std::string fault = faultOf("a stage");
  EXPECT_NE(fault.find("a stage"), std::string::npos) << fault;
  EXPECT_NE(fault.find(text), std::string::npos) << fault;
  ctx_->takeDebugMessages();
}

TEST_F(GlFaults, ALowSeverityMessageIsNot) {
  glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 8,
                       GL_DEBUG_SEVERITY_NOTIFICATION, -1, "just a note");
  EXPECT_EQ(faultOf("a stage"), "");
  ctx_->takeDebugMessages();
}

// A map wider than GL_MAX_TEXTURE_SIZE (16384 on llvmpipe): one clear line, exit 2, no frame.
TEST(GlFaultCli, AMapLargerThanTheLargestTextureNamesItsFile) {
  GLint max_size = 0;
  {
    auto ctx = gpu::Context::create();
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  }
  ASSERT_GT(max_size, 0);
  const fs::path dir =
      fs::temp_directory_path() / ("pbrcheck_glfault_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Image wide;
  wide.width = max_size + 1;
  wide.height = 1;
  wide.channels = 3;
  wide.pixels.assign(static_cast<size_t>(wide.width) * 3, 0.5f);
  writePng(dir / "wide_albedo.png", wide);
  const auto r =
      test::runPbrcheck("render --quiet --set entities.sphere.material.maps.albedo=" +
                        (dir / "wide_albedo.png").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("wide_albedo.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("larger than this GPU's largest texture"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "frame.exr"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pbrcheck
