// The interactive viewer (viewer/viewer.h). GLFW gives the window and its OpenGL 4.5 core
// context (GLX; under Xvfb, Mesa's llvmpipe), Debian's libimgui-dev its platform and renderer
// backends (imgui_impl_glfw, imgui_impl_opengl3). The scene is drawn by render::Renderer into its
// own target; its display image is blitted into the window, and the panels are drawn over it.
#include "viewer/viewer.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "check/frame_check.h"
#include "check/frame_stage.h"
#include "check/mutant.h"
#include "gpu/gl_faults.h"
#include "gpu/program.h"
#include "ibl/environments.h"
#include "io/error.h"
#include "io/files.h"
#include "io/image_io.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace pbrcheck::viewer {
namespace {

namespace fs = std::filesystem;
using scene::MapKind;

std::string g_glfw_error;  // the last GLFW error, for the no-display message
void onGlfwError(int, const char* description) { g_glfw_error = description ? description : ""; }

std::string noDisplayMessage() {
  const char* display = std::getenv("DISPLAY");
  const std::string why = (!display || !*display)
                              ? std::string("DISPLAY is not set")
                              : "cannot open display " + std::string(display) +
                                    (g_glfw_error.empty() ? "" : ": " + g_glfw_error);
  return "pbrcheck view: no display (" + why +
         "); for a headless frame use `pbrcheck render SCENE -o DIR`, or run under xvfb-run";
}

struct Command {
  std::string verb, argument;
  int line = 0;
};

std::vector<Command> readCommands(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the commands file");
  static const std::vector<std::string> verbs = {"set",        "frame",     "click", "drag",
                                                 "screenshot", "frame-png", "save",  "mutant",
                                                 "validate",   "overlay",   "stats"};
  std::vector<Command> commands;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (const auto hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    const auto b = text.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    const auto e = text.find_last_not_of(" \t\r");
    text = text.substr(b, e - b + 1);
    const auto space = text.find_first_of(" \t");
    Command c{text.substr(0, space), "", line};
    if (space != std::string::npos) c.argument = text.substr(text.find_first_not_of(" \t", space));
    const std::string where = file.string() + ":" + std::to_string(line) + ": ";
    if (std::find(verbs.begin(), verbs.end(), c.verb) == verbs.end())
      throw InputError(where + "unknown command '" + c.verb + "' (set, frame, click, drag, " +
                       "screenshot, frame-png, save, mutant, validate, overlay, stats)");
    if (c.verb != "validate" && c.verb != "stats" && c.argument.empty())
      throw InputError(where + "'" + c.verb + "' needs an argument");
    if (c.verb == "frame") {
      char* end = nullptr;
      const long n = std::strtol(c.argument.c_str(), &end, 10);
      if (*end || n < 1 || n > 100000)
        throw InputError(where + "frame " + c.argument + ": expected a count of 1 to 100000");
    }
    if (c.verb == "drag") {
      float dx = 0, dy = 0;
      char end = 0;
      if (std::sscanf(c.argument.c_str(), "%f %f %c", &dx, &dy, &end) != 2)
        throw InputError(where + "drag " + c.argument + ": expected DX DY (pixels)");
    }
    if (c.verb == "overlay" && c.argument != "on" && c.argument != "off")
      throw InputError(where + "overlay " + c.argument + ": expected on or off");
    commands.push_back(c);
  }
  return commands;
}

// An RGB(A) float image (row 0 at the top) as a GL texture (row 0 at the bottom).
GLuint uploadImage(const Image& img, GLuint tex) {
  if (tex) glDeleteTextures(1, &tex);
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, 1, GL_RGBA32F, img.width, img.height);
  std::vector<float> rgba(static_cast<size_t>(img.width) * img.height * 4, 1.0f);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < std::min(img.channels, 3); ++c)
        rgba[(static_cast<size_t>(img.height - 1 - y) * img.width + x) * 4 + c] = img.at(x, y, c);
  glTextureSubImage2D(tex, 0, 0, 0, img.width, img.height, GL_RGBA, GL_FLOAT, rgba.data());
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return tex;
}

// The environments the Global panel offers: the built-ins and the files of the shared assets.
std::vector<std::string> environmentChoices(const std::string& current) {
  std::vector<std::string> out;
  for (const auto& n : ibl::builtinEnvironmentNames()) out.push_back("builtin:" + n);
  std::error_code ec;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(scene::assetsDir() / "env", ec)) {
    const auto ext = e.path().extension().string();
    if (ext == ".hdr" || ext == ".exr") files.push_back(fs::absolute(e.path()).string());
  }
  std::sort(files.begin(), files.end());
  out.insert(out.end(), files.begin(), files.end());
  if (std::find(out.begin(), out.end(), current) == out.end()) out.push_back(current);
  return out;
}

// Texture sets of the shared assets (a folder of maps each), for the sphere's preset dropdown.
struct Preset {
  std::string name;
  std::array<std::string, scene::kMapKinds> files;
};

std::vector<Preset> texturePresets() {
  std::vector<Preset> out;
  std::error_code ec;
  for (const auto& dir : fs::directory_iterator(scene::assetsDir() / "textures", ec)) {
    if (!dir.is_directory()) continue;
    Preset p{dir.path().filename().string(), {}};
    // File names as the lab's sets spell them: basecolor / Color, normalmap / Normal, ...
    static const std::vector<std::pair<MapKind, std::vector<std::string>>> words = {
        {MapKind::kAlbedo, {"basecolor", "color", "albedo", "diffuse"}},
        {MapKind::kNormal, {"normal"}},
        {MapKind::kRoughness, {"rough"}},
        {MapKind::kMetalness, {"metal"}},
        {MapKind::kAo, {"aomap", "_ao", "ambientocclusion", "occlusion"}},
        {MapKind::kEmissive, {"emissive", "emission"}},
        {MapKind::kOpacity, {"opacity", "alpha"}},
        {MapKind::kDisplacement, {"height", "displacement", "disp"}}};
    std::vector<fs::path> files;
    for (const auto& f : fs::directory_iterator(dir.path(), ec)) files.push_back(f.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::string lower = f.filename().string();
      std::transform(lower.begin(), lower.end(), lower.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      for (const auto& [kind, keys] : words)
        for (const auto& k : keys)
          if (lower.find(k) != std::string::npos && p.files[static_cast<size_t>(kind)].empty() &&
              !(kind == MapKind::kAo && lower.find("normal") != std::string::npos))
            p.files[static_cast<size_t>(kind)] = fs::absolute(f).string();
    }
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(),
            [](const Preset& a, const Preset& b) { return a.name < b.name; });
  return out;
}

constexpr int kPanelWidth = 380, kMinHeight = 720;  // docs/VIEWER.md

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

class Viewer {
 public:
  Viewer(const ViewerOptions& o, scene::Scene s) : options_(o), scene_(std::move(s)) {
    render_options_.bake.size = o.bake_size;
    render_options_.bake.irradiance_source_size =
        std::min(render_options_.bake.irradiance_source_size, o.bake_size);
    render_options_.bake.irradiance_size =
        std::min(render_options_.bake.irradiance_size, std::max(1, o.bake_size / 2));
    if (const auto problem = render_options_.bake.validate(); !problem.empty())
      throw InputError("--bake-size " + std::to_string(o.bake_size) + ": " + problem);
    if (!o.commands.empty()) {
      commands_file_ = o.commands;
      const auto list = readCommands(o.commands);
      commands_.assign(list.begin(), list.end());
    }
    mutants_ = check::loadMutants(check::frameMutantsFile()).mutants;
    environments_ = environmentChoices(scene_.environment.source);
    presets_ = texturePresets();
  }

  ~Viewer() {
    renderer_.reset();
    if (heat_texture_) glDeleteTextures(1, &heat_texture_);
    if (blit_fbo_) glDeleteFramebuffers(1, &blit_fbo_);
    if (query_) glDeleteQueries(1, &query_);
    if (window_) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
      glfwDestroyWindow(window_);
    }
    glfwTerminate();
  }

  int run();

 private:
  bool open();
  void sync();
  void rebuild();
  void drawScene();
  void drawPanels();
  void orbit();
  bool runCommands();  // false when the script is done
  void screenshot(const fs::path& file);
  void framePng(const fs::path& file);
  void save(const fs::path& file);
  void validate();
  void applySet(const std::string& assignment);
  void note(const std::string& key) {
    rects_[key] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  }
  void entityPanel(scene::Entity& e);

  ViewerOptions options_;
  scene::Scene scene_;  // the model every control edits
  render::RendererOptions render_options_;
  std::unique_ptr<render::Renderer> renderer_;
  std::string renderer_mutant_;
  std::string mutant_;  // the frame mutant switched on, empty for none
  std::vector<check::Mutant> mutants_;
  std::vector<std::string> environments_;
  std::vector<Preset> presets_;
  std::string error_;  // the last failed change, shown in the panel

  GLFWwindow* window_ = nullptr;
  int width_ = 0, height_ = 0;
  GLuint blit_fbo_ = 0, blit_texture_ = 0, query_ = 0, heat_texture_ = 0;
  double wall_ms_ = 0.0, gpu_ms_ = 0.0, loop_ms_ = 0.0;
  int64_t frames_ = 0;
  // Renderers built (the first included) and changes applied in place, and the last one's time.
  int64_t builds_ = 0, updates_ = 0;
  double build_ms_ = 0.0, update_ms_ = 0.0;

  std::optional<check::FrameComparison> validation_;
  bool validation_stale_ = false, overlay_ = true;

  std::map<std::string, std::pair<ImVec2, ImVec2>> rects_;  // controls by key, last frame
  std::deque<Command> commands_;
  std::string commands_file_;
  int wait_frames_ = 0;
  // Scripted mouse states, one a frame (position, left button down), fed to Dear ImGui's input.
  std::deque<std::pair<ImVec2, bool>> mouse_script_;
  bool dirty_ = false;  // a scripted change not drawn yet
};

bool Viewer::open() {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) return false;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  // The panels on the left, the frame beside them at its own size (never covered).
  width_ = kPanelWidth + scene_.width;
  height_ = std::max(scene_.height, kMinHeight);
  window_ = glfwCreateWindow(width_, height_, "pbrcheck view", nullptr, nullptr);
  if (!window_) {
    // A display without OpenGL 4.5 core says so; no display at all is the caller's message.
    if (g_glfw_error.find("version") != std::string::npos ||
        g_glfw_error.find("GLX") != std::string::npos)
      throw InputError("view: no OpenGL 4.5 core context on this display (" + g_glfw_error +
                       "); for a headless frame use `pbrcheck render SCENE -o DIR`");
    return false;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);
  glfwGetFramebufferSize(window_, &width_, &height_);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the same layout on every run
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 450");
  glGenQueries(1, &query_);
  glCreateFramebuffers(1, &blit_fbo_);
  return true;
}

void Viewer::rebuild() {
  render::RendererOptions o = render_options_;
  if (!mutant_.empty())
    for (const auto& m : mutants_)
      if (m.id == mutant_) {
        const gpu::IncludeOptions over = check::mutantOverride(m);
        o.overrides.overrides.insert(over.overrides.begin(), over.overrides.end());
      }
  const auto t0 = std::chrono::steady_clock::now();
  auto next = std::make_unique<render::Renderer>(scene_, o);
  renderer_.reset();
  renderer_ = std::move(next);
  renderer_mutant_ = mutant_;
  ++builds_;
  build_ms_ = msSince(t0);
}

// Brings the renderer to the model: what render::Renderer::update takes (the view, every
// entity's transform and material factors) in place, the rest (render::needsRebuild) by a new
// Renderer. A change that fails (a missing file, a mutant that does not compile) is undone and
// named.
void Viewer::sync() {
  const bool same_shaders = renderer_ && renderer_mutant_ == mutant_;
  if (same_shaders && scene::toJson(scene_) == scene::toJson(renderer_->scene())) return;
  validation_stale_ = true;
  if (same_shaders) {
    const auto t0 = std::chrono::steady_clock::now();
    if (renderer_->update(scene_)) {
      ++updates_;
      update_ms_ = msSince(t0);
      return;
    }
  }
  // A new renderer bakes the environment again: while a slider is held, the frame waits for it.
  if (renderer_ && commands_file_.empty() && ImGui::GetCurrentContext() && ImGui::IsAnyItemActive())
    return;
  try {
    rebuild();
    error_.clear();
  } catch (const InputError& e) {
    if (!renderer_ || !commands_file_.empty()) throw;
    error_ = e.what();
    scene_ = renderer_->scene();
    mutant_ = renderer_mutant_;
  }
}

void Viewer::drawScene() {
  glGetError();  // what the panels' backend left is not the frame's fault
  glBeginQuery(GL_TIME_ELAPSED, query_);
  wall_ms_ = renderer_->renderTimed();
  glEndQuery(GL_TIME_ELAPSED);
  GLuint64 ns = 0;
  glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
  gpu_ms_ = static_cast<double>(ns) * 1e-6;
  // The heat map belongs to the frame it checked: after a change the frame shows again.
  const bool heat = overlay_ && validation_ && heat_texture_ && !validation_stale_;
  const GLuint tex = heat ? heat_texture_ : renderer_->displayTexture();
  if (tex != blit_texture_) {
    glNamedFramebufferTexture(blit_fbo_, GL_COLOR_ATTACHMENT0, tex, 0);
    blit_texture_ = tex;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width_, height_);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const int w = std::min(width_ - kPanelWidth, scene_.width), h = std::min(height_, scene_.height);
  glBlitNamedFramebuffer(blit_fbo_, 0, 0, 0, w, h, kPanelWidth, height_ - h, kPanelWidth + w,
                         height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void Viewer::validate() {
  sync();
  const render::Frame recorded = renderer_->renderRecorded();
  validation_ = check::checkFrame(recorded, *renderer_);
  heat_texture_ = uploadImage(check::errorHeatMap(validation_->error), heat_texture_);
  blit_texture_ = 0;
  validation_stale_ = false;
}

void Viewer::screenshot(const fs::path& file) {
  std::vector<unsigned char> rgb(static_cast<size_t>(width_) * height_ * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  Image img;
  img.width = width_;
  img.height = height_;
  img.channels = 3;
  img.pixels.resize(rgb.size());
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      for (int c = 0; c < 3; ++c)
        img.at(x, y, c) = rgb[(static_cast<size_t>(height_ - 1 - y) * width_ + x) * 3 + c] / 255.0f;
  writePng(file, img);
  if (!options_.quiet) std::printf("%s\n", file.string().c_str());
}

void Viewer::framePng(const fs::path& file) {
  sync();
  writePng(file, renderer_->render().display);
  if (!options_.quiet) std::printf("%s\n", file.string().c_str());
}

void Viewer::save(const fs::path& file) {
  writeFileAtomic(file, scene::toJson(scene_).dump(2) + "\n");
  if (!options_.quiet) std::printf("%s\n", file.string().c_str());
}

void Viewer::applySet(const std::string& assignment) {
  nlohmann::json doc = scene::toJson(scene_);
  scene::applyOverride(doc, assignment);
  scene_ = scene::parseScene(doc, "--set " + assignment, fs::current_path());
}

// Runs the script's commands until one asks for frames; false once it is done.
bool Viewer::runCommands() {
  if (wait_frames_ > 0) --wait_frames_;
  if (!mouse_script_.empty()) mouse_script_.pop_front();
  while (wait_frames_ == 0 && mouse_script_.empty() && !commands_.empty()) {
    const Command c = commands_.front();
    if ((c.verb == "screenshot") && dirty_) {  // the change shows in the next frame
      wait_frames_ = 1;
      break;
    }
    commands_.pop_front();
    const std::string where = commands_file_ + ":" + std::to_string(c.line) + ": ";
    try {
      if (c.verb == "set") {
        applySet(c.argument);
        dirty_ = true;
      } else if (c.verb == "frame") {
        wait_frames_ = std::stoi(c.argument);
      } else if (c.verb == "click") {
        const auto it = rects_.find(c.argument);
        if (it == rects_.end())
          throw InputError("click " + c.argument + ": no such control on the panels");
        // The centre of the control's own box (its left square for a checkbox).
        const auto [lo, hi] = it->second;
        const float side = hi.y - lo.y;
        const ImVec2 at(lo.x + std::min(side, hi.x - lo.x) * 0.5f, lo.y + side * 0.5f);
        if (at.x < 0 || at.y < 0 || at.x >= width_ || at.y >= height_)
          throw InputError("click " + c.argument +
                           ": the control is outside the window (collapse a section above it)");
        mouse_script_ = {{at, false}, {at, true}, {at, false}};  // hover, press, release
        dirty_ = true;
      } else if (c.verb == "drag") {  // in the frame, from its centre: orbits the camera
        float dx = 0, dy = 0;
        std::sscanf(c.argument.c_str(), "%f %f", &dx, &dy);
        const ImVec2 a(kPanelWidth + scene_.width * 0.5f, scene_.height * 0.5f);
        const ImVec2 half(a.x + dx * 0.5f, a.y + dy * 0.5f), b(a.x + dx, a.y + dy);
        mouse_script_ = {{a, false}, {a, true}, {half, true}, {b, true}, {b, false}};
        dirty_ = true;
      } else if (c.verb == "screenshot") {
        screenshot(c.argument);
      } else if (c.verb == "frame-png") {
        framePng(c.argument);
      } else if (c.verb == "save") {
        save(c.argument);
      } else if (c.verb == "mutant") {
        const std::string id = c.argument == "none" ? "" : c.argument;
        if (!id.empty() && std::none_of(mutants_.begin(), mutants_.end(),
                                        [&](const check::Mutant& m) { return m.id == id; }))
          throw InputError("mutant " + id + ": not in " + check::frameMutantsFile().string());
        mutant_ = id;
        dirty_ = true;
      } else if (c.verb == "validate") {
        validate();
        dirty_ = true;
        if (!options_.quiet) {
          std::printf("validate: %s\n", validation_->pass() ? "pass" : "FAIL");
          for (const auto& r : validation_->rows)
            std::printf("  %-10s err/tol %.3g fails %lld\n", r.stats.term.c_str(),
                        r.stats.max_bound_ratio, static_cast<long long>(r.stats.failures));
        }
      } else if (c.verb == "overlay") {
        overlay_ = c.argument == "on";
        dirty_ = true;
      } else if (c.verb == "stats") {
        sync();
        if (!options_.quiet)
          std::printf("renderer builds: %lld (last %.1f ms), in place: %lld (last %.3f ms)\n",
                      static_cast<long long>(builds_), build_ms_, static_cast<long long>(updates_),
                      update_ms_);
      }
    } catch (const gpu::GlFault&) {
      throw;
    } catch (const InputError& e) {
      throw InputError(where + e.what());
    }
  }
  return !commands_.empty() || wait_frames_ > 0 || !mouse_script_.empty();
}

// Dragging outside the panels orbits the camera around its target; the wheel moves it nearer.
void Viewer::orbit() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  auto& c = scene_.camera;
  glm::vec3 offset = c.position - c.target;
  float r = glm::length(offset);
  if (r <= 0.0f) return;
  float yaw = std::atan2(offset.x, offset.z);
  float pitch = std::asin(std::clamp(offset.y / r, -1.0f, 1.0f));
  bool moved = false;
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    yaw -= io.MouseDelta.x * 0.01f;
    pitch = std::clamp(pitch + io.MouseDelta.y * 0.01f, -1.5f, 1.5f);
    moved = io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f;
  }
  if (io.MouseWheel != 0.0f) {
    r = std::max(1e-3f, r * std::pow(0.9f, io.MouseWheel));
    moved = true;
  }
  if (moved)
    c.position = c.target + r * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                          std::cos(pitch) * std::cos(yaw));
}

bool Drag3(const char* label, glm::vec3& v, float speed) {
  return ImGui::DragFloat3(label, glm::value_ptr(v), speed);
}

void Viewer::entityPanel(scene::Entity& e) {
  const std::string key = "entities." + e.name;
  ImGui::PushID(e.name.c_str());
  ImGui::Checkbox("##enabled", &e.enabled);
  note(key + ".enabled");
  ImGui::SameLine();
  const bool is_open = ImGui::TreeNodeEx(e.name.c_str(), e.mesh.kind == scene::MeshKind::kUvSphere
                                                             ? ImGuiTreeNodeFlags_DefaultOpen
                                                             : ImGuiTreeNodeFlags_None);
  if (is_open) {
    if (e.mesh.kind == scene::MeshKind::kSkybox) {
      ImGui::TextDisabled("the environment's source, as the background");
      ImGui::TreePop();
      ImGui::PopID();
      return;
    }
    Drag3("translation", e.transform.translation, 0.01f);
    Drag3("rotation", e.transform.rotation_degrees, 0.5f);
    Drag3("scale", e.transform.scale, 0.005f);
    scene::Material& m = e.material;
    ImGui::ColorEdit3("color", glm::value_ptr(m.color), ImGuiColorEditFlags_Float);
    ImGui::SliderFloat("roughness", &m.roughness, 0.0f, 1.0f);
    note(key + ".material.roughness");
    ImGui::SliderFloat("metalness", &m.metalness, 0.0f, 1.0f);
    note(key + ".material.metalness");
    if (m.map(MapKind::kDisplacement).enabled || e.mesh.kind == scene::MeshKind::kUvSphere)
      ImGui::SliderFloat("displacement scale", &m.displacement_scale, 0.0f, 0.2f);
    ImGui::Text("maps");
    for (int k = 0; k < scene::kMapKinds; ++k) {
      const auto kind = static_cast<MapKind>(k);
      if (k % 4 != 0) ImGui::SameLine();
      ImGui::Checkbox(scene::mapName(kind), &m.map(kind).enabled);
      note(key + ".material.maps." + scene::mapName(kind));
    }
    if (e.mesh.kind == scene::MeshKind::kUvSphere) {
      const std::string current = m.preset.empty() ? "procedural" : m.preset;
      if (ImGui::BeginCombo("texture preset", current.c_str())) {
        if (ImGui::Selectable("procedural", current == "procedural")) {
          m.preset = "procedural";
          for (auto& slot : m.maps) {
            slot.file.clear();
            slot.channel = -1;
          }
        }
        for (const auto& p : presets_)
          if (ImGui::Selectable(p.name.c_str(), current == p.name)) {
            m.preset = p.name;
            for (int k = 0; k < scene::kMapKinds; ++k) {
              auto& slot = m.maps[static_cast<size_t>(k)];
              slot.file = p.files[static_cast<size_t>(k)];
              slot.channel = -1;
              slot.enabled = !slot.file.empty();
            }
          }
        ImGui::EndCombo();
      }
    }
    ImGui::TreePop();
  }
  ImGui::PopID();
}

void Viewer::drawPanels() {
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kPanelWidth), static_cast<float>(height_)),
                           ImGuiCond_Always);
  ImGui::Begin("pbrcheck view", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
  ImGui::PushItemWidth(-130.0f);
  // A section's header, noted as "panel.NAME" for the commands file's click.
  const auto header = [&](const char* name, ImGuiTreeNodeFlags flags = 0) {
    const bool open = ImGui::CollapsingHeader(name, flags);
    note(std::string("panel.") + name);
    return open;
  };
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", error_.c_str());

  if (header("Global", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::BeginCombo("environment", scene_.environment.source.c_str())) {
      for (const auto& env : environments_)
        if (ImGui::Selectable(fs::path(env).filename().string().c_str(),
                              env == scene_.environment.source))
          scene_.environment.source = env;
      ImGui::EndCombo();
    }
    ImGui::SliderFloat("env intensity", &scene_.environment.intensity, 0.0f, 4.0f);
  }
  if (header("Camera")) {
    auto& c = scene_.camera;
    int projection = c.perspective ? 0 : 1;
    ImGui::RadioButton("perspective", &projection, 0);
    ImGui::SameLine();
    ImGui::RadioButton("orthographic", &projection, 1);
    c.perspective = projection == 0;
    Drag3("position", c.position, 0.01f);
    Drag3("target", c.target, 0.01f);
    if (c.perspective)
      ImGui::SliderFloat("fovy", &c.fovy_degrees, 1.0f, 170.0f);
    else
      ImGui::DragFloat("height", &c.height, 0.01f, 0.01f, 1000.0f);
    ImGui::DragFloat("near", &c.near, 0.001f, 1e-4f, c.far * 0.999f);
    ImGui::DragFloat("far", &c.far, 0.1f, c.near * 1.001f, 1e6f);
    ImGui::TextDisabled("drag in the frame to orbit, wheel to zoom");
  }
  if (header("Entities", ImGuiTreeNodeFlags_DefaultOpen))
    for (auto& e : scene_.entities) entityPanel(e);
  if (header("Light")) {
    auto& l = scene_.light;
    ImGui::Checkbox("enabled", &l.enabled);
    note("light.enabled");
    ImGui::SameLine();
    ImGui::Checkbox("show mesh", &l.show_mesh);
    note("light.show_mesh");
    Drag3("light position", l.position, 0.01f);
    ImGui::DragFloat("reach", &l.range, 0.05f, 0.01f, 1000.0f);
    ImGui::ColorEdit3("light color", glm::value_ptr(l.color), ImGuiColorEditFlags_Float);
    ImGui::DragFloat("intensity", &l.intensity, 0.1f, 0.0f, 1e5f);
  }
  if (header("Post")) {
    auto& p = scene_.post;
    int tm = static_cast<int>(p.tone_mapping);
    ImGui::Combo("tone mapping", &tm, "none\0reinhard\0aces\0pbr-neutral\0");
    p.tone_mapping = static_cast<scene::ToneMapping>(tm);
    ImGui::SliderFloat("exposure", &p.exposure, 0.01f, 8.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
    int g = static_cast<int>(p.gamma);
    ImGui::Combo("gamma", &g, "none\0srgb\0002.2\0");
    p.gamma = static_cast<scene::Gamma>(g);
  }
  if (header("Validate")) {
    if (ImGui::Button("validate this frame")) validate();
    note("validate");
    ImGui::SameLine();
    ImGui::Checkbox("heat map over the frame", &overlay_);
    if (validation_) {
      ImGui::Text("pixel check: %s%s", validation_->pass() ? "pass" : "FAIL",
                  validation_stale_ ? " (before the last change)" : "");
      if (ImGui::BeginTable("rows", 3, ImGuiTableFlags_Borders)) {
        ImGui::TableSetupColumn("row");
        ImGui::TableSetupColumn("err/tol");
        ImGui::TableSetupColumn("fails");
        ImGui::TableHeadersRow();
        for (const auto& r : validation_->rows) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::Text("%s", r.stats.term.c_str());
          ImGui::TableNextColumn();
          ImGui::Text("%.2e", r.stats.max_bound_ratio);
          ImGui::TableNextColumn();
          ImGui::Text("%lld", static_cast<long long>(r.stats.failures));
        }
        ImGui::EndTable();
      }
    }
    ImGui::Text("frame mutants (render/mutants.json)");
    if (ImGui::RadioButton("none (the shipped shaders)", mutant_.empty())) mutant_.clear();
    for (const auto& m : mutants_) {
      if (ImGui::RadioButton(m.id.c_str(), mutant_ == m.id)) mutant_ = m.id;
      note("mutant." + m.id);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m.description.c_str());
    }
  }
  if (header("Frame time", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("frame %.2f ms (wall, to glFinish)", wall_ms_);
    ImGui::Text("GPU %.2f ms (GL_TIME_ELAPSED)", gpu_ms_);
    ImGui::Text("loop %.1f ms, %d x %d, %zu triangles", loop_ms_, scene_.width, scene_.height,
                renderer_ ? renderer_->triangles() : size_t{0});
    ImGui::Text("renderer: %lld built (last %.0f ms), %lld in place",
                static_cast<long long>(builds_), build_ms_, static_cast<long long>(updates_));
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

int Viewer::run() {
  if (!open()) {
    std::fprintf(stderr, "%s\n", noDisplayMessage().c_str());
    return kExitInputError;
  }
  sync();
  auto last = std::chrono::steady_clock::now();
  int64_t after_script = 0;
  const bool had_script = !commands_.empty();
  bool scripted = had_script;
  while (!glfwWindowShouldClose(window_)) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (!mouse_script_.empty()) {  // a scripted click or drag, through Dear ImGui's own input
      ImGuiIO& io = ImGui::GetIO();
      io.MousePos = mouse_script_.front().first;
      io.MouseDown[0] = mouse_script_.front().second;
    }
    ImGui::NewFrame();
    drawPanels();
    orbit();
    ImGui::Render();
    sync();
    drawScene();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frames_;
    dirty_ = false;
    if (scripted) scripted = runCommands();
    // With --frames N, N frames after the script; without, the script's end or the window's.
    if (!scripted && (options_.frames > 0 ? ++after_script >= options_.frames : had_script)) break;
    glfwSwapBuffers(window_);
    const auto now = std::chrono::steady_clock::now();
    loop_ms_ = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
  }
  if (!options_.screenshot.empty()) screenshot(options_.screenshot);
  if (!options_.save.empty()) save(options_.save);
  return kExitPass;
}

}  // namespace

int runViewer(const ViewerOptions& o) {
  std::vector<std::string> sets = o.sets;
  if (o.width) sets.push_back("width=" + std::to_string(*o.width));
  if (o.height) sets.push_back("height=" + std::to_string(*o.height));
  scene::Scene s =
      o.scene_file.empty() ? scene::defaultScene(sets) : scene::loadScene(o.scene_file, sets);
  Viewer viewer(o, std::move(s));
  return viewer.run();
}

}  // namespace pbrcheck::viewer
