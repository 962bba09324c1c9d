#include "gpu/context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "gpu/gl_faults.h"
#include "io/error.h"

namespace pbrcheck::gpu {
namespace {

std::string str(const char* s) { return s ? s : ""; }

bool hasToken(const std::string& list, const std::string& token) {
  std::istringstream in(list);
  for (std::string t; in >> t;)
    if (t == token) return true;
  return false;
}

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "EGL error 0x%04x", e);
      return buf;
    }
  }
}

// libepoxy aborts when a function it is asked for does not exist; say which, and exit with 2.
epoxy_resolver_stub_t onMissingFunction(const char* name) {
  std::fprintf(stderr, "pbrcheck: the OpenGL/EGL driver does not provide %s\n", name);
  std::fflush(stderr);
  std::_Exit(kExitInputError);
}

void requireEgl() {
  epoxy_set_resolver_failure_handler(onMissingFunction);
  if (!epoxy_has_egl())
    throw InputError(
        "no EGL: libEGL.so.1 could not be loaded (Debian: apt-get install libegl1 libegl-mesa0)");
}

std::string clientExtensions() { return str(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)); }

std::vector<EGLDeviceEXT> queryDevices(const std::string& client) {
  if (!hasToken(client, "EGL_EXT_device_enumeration") && !hasToken(client, "EGL_EXT_device_base"))
    return {};
  EGLint n = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &n) || n <= 0) return {};
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(n));
  eglQueryDevicesEXT(n, devices.data(), &n);
  devices.resize(static_cast<size_t>(n));
  return devices;
}

const char* severityName(GLenum s) {
  switch (s) {
    case GL_DEBUG_SEVERITY_HIGH:
      return "high";
    case GL_DEBUG_SEVERITY_MEDIUM:
      return "medium";
    case GL_DEBUG_SEVERITY_LOW:
      return "low";
    default:
      return "notification";
  }
}
const char* sourceName(GLenum s) {
  switch (s) {
    case GL_DEBUG_SOURCE_API:
      return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
      return "window-system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER:
      return "shader-compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY:
      return "third-party";
    case GL_DEBUG_SOURCE_APPLICATION:
      return "application";
    default:
      return "other";
  }
}
const char* typeName(GLenum t) {
  switch (t) {
    case GL_DEBUG_TYPE_ERROR:
      return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
      return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
      return "undefined-behavior";
    case GL_DEBUG_TYPE_PORTABILITY:
      return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
      return "performance";
    case GL_DEBUG_TYPE_MARKER:
      return "marker";
    default:
      return "other";
  }
}

}  // namespace

struct Context::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
  std::string platform;
  std::vector<DebugMessage> messages;

  ~Impl() {
    if (display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
    eglReleaseThread();
  }
};

namespace {

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void* user) {
  auto* impl = static_cast<Context::Impl*>(const_cast<void*>(user));
  DebugMessage m{sourceName(source), typeName(type), severityName(severity), id,
                 std::string(message, length >= 0 ? static_cast<size_t>(length) : 0)};
  // Compiler messages reach the user through the compile log, mapped to file:line.
  if ((severity == GL_DEBUG_SEVERITY_HIGH || type == GL_DEBUG_TYPE_ERROR) &&
      source != GL_DEBUG_SOURCE_SHADER_COMPILER) {
    std::fprintf(stderr, "pbrcheck: GL debug [%s %s %s] %s\n", m.severity.c_str(), m.source.c_str(),
                 m.type.c_str(), m.text.c_str());
    noteGlFaultMessage("KHR_debug [" + m.severity + " " + m.source + " " + m.type + "] " + m.text);
  }
  if (impl->messages.size() < 1000) impl->messages.push_back(std::move(m));
}

// "NAME (EGL_VENDOR, EGL VERSION)"; NAME from EGL_MESA_query_driver where the display has it.
std::string driverName(EGLDisplay display) {
  std::string name;
  if (hasToken(str(eglQueryString(display, EGL_EXTENSIONS)), "EGL_MESA_query_driver")) {
    const auto query =
        reinterpret_cast<const char* (*)(EGLDisplay)>(eglGetProcAddress("eglGetDisplayDriverName"));
    if (query) name = str(query(display));
  }
  const std::string egl = str(eglQueryString(display, EGL_VENDOR)) + ", EGL " +
                          str(eglQueryString(display, EGL_VERSION));
  return name.empty() ? egl : name + " (" + egl + ")";
}

// Opens the display of the chosen platform and initialises it.
void openDisplay(Context::Impl& impl, const ContextOptions& options) {
  const std::string client = clientExtensions();
  if (!hasToken(client, "EGL_EXT_platform_base"))
    throw InputError(
        "no EGL driver offers a headless platform (EGL_EXT_platform_base is missing; Debian: "
        "apt-get install libegl-mesa0 libgl1-mesa-dri)");
  const bool surfaceless = hasToken(client, "EGL_MESA_platform_surfaceless");
  std::optional<int> device = options.device;
  if (!device && !surfaceless) device = 0;  // no Mesa: a GPU's EGL device is the way
  if (device) {
    const auto devices = queryDevices(client);
    if (!hasToken(client, "EGL_EXT_platform_device") || devices.empty())
      throw InputError(
          "no EGL device platform (EGL_EXT_platform_device) on this machine" +
          std::string(surfaceless ? "; run without --gpu-device for Mesa's surfaceless platform"
                                  : ""));
    if (*device < 0 || *device >= static_cast<int>(devices.size()))
      throw InputError("no EGL device " + std::to_string(*device) + ": this machine has " +
                       std::to_string(devices.size()) + " (indices 0.." +
                       std::to_string(devices.size() - 1) + "; `pbrcheck devices` lists them)");
    impl.display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT,
                                            devices[static_cast<size_t>(*device)], nullptr);
    impl.platform = "device " + std::to_string(*device);
  } else {
    impl.display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    impl.platform = "surfaceless";
  }
  if (impl.display == EGL_NO_DISPLAY)
    throw InputError("no EGL display on the " + impl.platform + " platform (" +
                     eglErrorName(eglGetError()) + ")");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(impl.display, &major, &minor)) {
    const EGLint e = eglGetError();
    impl.display = EGL_NO_DISPLAY;
    throw InputError("the EGL display on the " + impl.platform +
                     " platform could not be initialised (" + eglErrorName(e) + ")");
  }
}

// The highest GL version the display offers, from a context made without a version request.
std::string probeGlVersion(EGLDisplay display, EGLConfig config) {
  const EGLint attributes[] = {EGL_NONE};
  EGLContext c = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
  if (c == EGL_NO_CONTEXT) return "no OpenGL context at all";
  std::string version = "an unknown version";
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
    version = "OpenGL " + str(reinterpret_cast<const char*>(glGetString(GL_VERSION))) + " (" +
              str(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ")";
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display, c);
  return version;
}

void createGlContext(Context::Impl& impl, const ContextOptions& options) {
  if (!eglBindAPI(EGL_OPENGL_API))
    throw InputError("EGL on the " + impl.platform + " platform offers no desktop OpenGL");
  const std::string ext = str(eglQueryString(impl.display, EGL_EXTENSIONS));
  EGLConfig config = EGL_NO_CONFIG_KHR;
  const bool surfaceless_ok = hasToken(ext, "EGL_KHR_surfaceless_context");
  if (!hasToken(ext, "EGL_KHR_no_config_context") || !surfaceless_ok) {
    const EGLint wanted[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                             EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(impl.display, wanted, &config, 1, &n) || n < 1)
      throw InputError("EGL on the " + impl.platform + " platform has no OpenGL pbuffer config");
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               kRequiredGlMajor,
                               EGL_CONTEXT_MINOR_VERSION,
                               kRequiredGlMinor,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_CONTEXT_OPENGL_DEBUG,
                               options.debug ? EGL_TRUE : EGL_FALSE,
                               EGL_NONE};
  impl.context = eglCreateContext(impl.display, config, EGL_NO_CONTEXT, attributes);
  if (impl.context == EGL_NO_CONTEXT) {
    const EGLint e = eglGetError();
    throw InputError("OpenGL " + std::to_string(kRequiredGlMajor) + "." +
                     std::to_string(kRequiredGlMinor) + " core is needed, but the " +
                     impl.platform + " platform offers " + probeGlVersion(impl.display, config) +
                     " (" + eglErrorName(e) + ")");
  }
  if (!surfaceless_ok) {
    const EGLint pbuffer[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    impl.surface = eglCreatePbufferSurface(impl.display, config, pbuffer);
  }
  if (!eglMakeCurrent(impl.display, impl.surface, impl.surface, impl.context))
    throw InputError("the OpenGL context could not be made current (" +
                     eglErrorName(eglGetError()) + ")");
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < kRequiredGlMajor * 10 + kRequiredGlMinor)
    throw InputError("OpenGL 4.5 core is needed, but the context is OpenGL " +
                     std::to_string(major) + "." + std::to_string(minor));
}

}  // namespace

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Context::~Context() = default;

std::unique_ptr<Context> Context::create(const ContextOptions& options) {
  const Driver driver = chosenDriver(options.driver);
  selectDriver(driver);  // before EGL is initialised: Mesa reads the variables then
  requireEgl();
  auto impl = std::make_unique<Impl>();
  openDisplay(*impl, options);
  createGlContext(*impl, options);
  Impl* raw = impl.get();
  std::unique_ptr<Context> ctx(new Context(std::move(impl)));
  ctx->info_.platform = raw->platform;
  ctx->info_.renderer = str(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  ctx->info_.vendor = str(reinterpret_cast<const char*>(glGetString(GL_VENDOR)));
  ctx->info_.version = str(reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  ctx->info_.glsl_version =
      str(reinterpret_cast<const char*>(glGetString(GL_SHADING_LANGUAGE_VERSION)));
  ctx->info_.driver = driverName(raw->display);
  requireDriver(driver, ctx->info_.renderer, raw->platform);
  if (driver != Driver::kDefault)
    ctx->info_.driver = gpu::driverName(driver) + " on " + ctx->info_.driver;
  if (options.debug) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebugMessage, raw);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  }
  return ctx;
}

std::vector<DebugMessage> Context::takeDebugMessages() {
  std::vector<DebugMessage> out;
  out.swap(impl_->messages);
  return out;
}

std::vector<EglDevice> listEglDevices() {
  requireEgl();
  const std::string client = clientExtensions();
  const auto devices = queryDevices(client);
  std::vector<EglDevice> out;
  for (size_t i = 0; i < devices.size(); ++i) {
    EglDevice d;
    d.index = static_cast<int>(i);
    d.extensions = str(eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS));
    d.software = hasToken(d.extensions, "EGL_MESA_device_software");
    if (hasToken(d.extensions, "EGL_EXT_device_drm"))
      d.drm_device = str(eglQueryDeviceStringEXT(devices[i], EGL_DRM_DEVICE_FILE_EXT));
    try {
      auto ctx = Context::create({.device = d.index, .debug = false});
      d.renderer = ctx->info().renderer + " | " + ctx->info().version;
    } catch (const InputError& e) {
      d.renderer = std::string("(no OpenGL 4.5 context: ") + e.what() + ")";
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace pbrcheck::gpu
