#include "gpu/gl_faults.h"

#include <epoxy/gl.h>

#include <cstdio>
#include <mutex>
#include <vector>

namespace pbrcheck::gpu {
namespace {

std::mutex& faultMutex() {
  static std::mutex m;
  return m;
}

std::vector<std::string>& faultMessages() {
  static std::vector<std::string> messages;
  return messages;
}

}  // namespace

std::string glErrorName(unsigned error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    default: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "GL error 0x%04x", error);
      return buf;
    }
  }
}

void noteGlFaultMessage(const std::string& text) {
  std::lock_guard lock(faultMutex());
  if (faultMessages().size() < 16) faultMessages().push_back(text);
}

void checkGlFaults(const std::string& what) {
  std::string errors;
  for (int k = 0; k < 16; ++k) {  // glGetError returns each recorded error once
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    errors += (errors.empty() ? "" : ", ") + glErrorName(e);
  }
  std::vector<std::string> messages;
  {
    std::lock_guard lock(faultMutex());
    messages.swap(faultMessages());
  }
  if (errors.empty() && messages.empty()) return;
  std::string text = "GL fault in " + what + ":";
  if (!errors.empty()) text += " " + errors;
  for (const auto& m : messages)
    text += (errors.empty() && &m == &messages.front() ? " " : "; ") + m;
  throw GlFault(text);
}

}  // namespace pbrcheck::gpu
