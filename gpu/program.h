// Compiled and linked GL programs. Compile and link failures throw ShaderError (an InputError)
// whose message is the driver's log with every "string:line" mapped to the original file.
#pragma once

#include <epoxy/gl.h>

#include <string>

#include "gpu/shader_source.h"
#include "io/error.h"

namespace pbrcheck::gpu {

class ShaderError : public InputError {
 public:
  using InputError::InputError;
};

class Program {
 public:
  Program() = default;
  static Program compute(const ShaderSource& source);
  static Program graphics(const ShaderSource& vertex, const ShaderSource& fragment);
  ~Program();
  Program(Program&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  Program& operator=(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  explicit Program(GLuint id) : id_(id) {}
  GLuint id_ = 0;
};

}  // namespace pbrcheck::gpu
