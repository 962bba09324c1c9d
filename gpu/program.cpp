#include "gpu/program.h"

#include <vector>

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

GLuint compileStage(GLenum stage, const ShaderSource& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    std::string what = source.files.empty() ? "shader" : source.files.front();
    if (source.files.size() > 1) {
      what += " (with";
      for (size_t i = 1; i < source.files.size(); ++i) what += " " + source.files[i];
      what += ")";
    }
    throw ShaderError("the " + std::string(stageName(stage)) + " shader " + what +
                      " does not compile:\n" + mapCompilerLog(log.c_str(), source.files));
  }
  return shader;
}

GLuint link(const std::vector<GLuint>& shaders, const ShaderSource& source) {
  const GLuint program = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program, s);
  glLinkProgram(program);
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
