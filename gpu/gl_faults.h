// GL faults: an OpenGL error (glGetError) or a KHR_debug message of high severity (or of type
// error) means the work just done is not to be trusted. checkGlFaults, called after each stage's
// GPU work, turns one into a GlFault that names the call or stage, the GL error and the debug
// message; the CLI prints it and exits with 1 (the check that caused it fails). Shader compiler
// messages are not faults: they reach the user through the compile log.
#pragma once

#include <stdexcept>
#include <string>

namespace pbrcheck::gpu {

class GlFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws GlFault naming `what` ("glDispatchCompute (the BRDF kernel, brdf/brdf.glsl)") when
// glGetError reports an error or a fault message arrived since the last call; clears both.
void checkGlFaults(const std::string& what);

// Called by the KHR_debug callback (gpu/context.cpp) for a message of high severity or of type
// error that does not come from the shader compiler.
void noteGlFaultMessage(const std::string& text);

// "GL_INVALID_ENUM", "GL_OUT_OF_MEMORY", ...
std::string glErrorName(unsigned error);

}  // namespace pbrcheck::gpu
