#include "gpu/program.h"

#include <vector>

#include "gpu/macro_expansion.h"
#include "gpu/watchdog.h"

namespace pbrcheck::gpu {
namespace {

const char* stageName(GLenum stage) {
  switch (stage) {
    case GL_COMPUTE_SHADER:
      return "compute";
    case GL_VERTEX_SHADER:
      return "vertex";
    case GL_FRAGMENT_SHADER:
      return "fragment";
    default:
      return "shader";
  }
}

// "brdf/brdf.glsl (with ...)": the top file and its includes.
std::string describe(const ShaderSource& source) {
  std::string what = source.files.empty() ? "shader" : source.files.front();
  if (source.files.size() > 1) {
    what += " (with";
    for (size_t i = 1; i < source.files.size(); ++i) what += " " + source.files[i];
    what += ")";
  }
  return what;
}

// Compiling runs the driver's preprocessor and optimizer, which a small hostile source can keep
// busy for minutes: the expansion is bounded first, and the compile is under the watchdog.
GLuint compileStage(GLenum stage, const ShaderSource& source) {
  checkMacroExpansion(source);
  const GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  {
    const WatchdogScope watchdog(describe(source) + " (compiling the " +
                                 std::string(stageName(stage)) + " shader)");
    glCompileShader(shader);
    GLint done = GL_FALSE;  // a driver may compile in the background: wait for it here
    glGetShaderiv(shader, GL_COMPILE_STATUS, &done);
  }
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw ShaderError("the " + std::string(stageName(stage)) + " shader " + describe(source) +
                      " does not compile:\n" + mapCompilerLog(log.c_str(), source.files));
  }
  return shader;
}

GLuint link(const std::vector<GLuint>& shaders, const ShaderSource& source) {
  const GLuint program = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program, s);
  {
    const WatchdogScope watchdog(describe(source) + " (linking)");
    glLinkProgram(program);
    GLint done = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &done);
  }
  for (GLuint s : shaders) {
    glDetachShader(program, s);
    glDeleteShader(s);
  }
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    const std::string top = source.files.empty() ? "shader" : source.files.front();
    throw ShaderError(top + ": the program does not link:\n" +
                      mapCompilerLog(log.c_str(), source.files));
  }
  return program;
}

}  // namespace

Program Program::compute(const ShaderSource& source) {
  return Program(link({compileStage(GL_COMPUTE_SHADER, source)}, source));
}

Program Program::graphics(const ShaderSource& vertex, const ShaderSource& fragment) {
  const GLuint vs = compileStage(GL_VERTEX_SHADER, vertex);
  GLuint fs = 0;
  try {
    fs = compileStage(GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  return Program(link({vs, fs}, fragment));
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

Program& Program::operator=(Program&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteProgram(id_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

}  // namespace pbrcheck::gpu
