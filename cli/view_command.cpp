// `pbrcheck view`: the interactive viewer (viewer/viewer.h). Where GLFW or Dear ImGui were not
// found when pbrcheck was configured, the subcommand is still there and says so (exit 2).
#include <cstdio>

#include "cli/commands.h"
#include "io/error.h"
#ifdef PBRCHECK_HAVE_VIEWER
#include "viewer/viewer.h"
#endif

namespace pbrcheck::cli {

void addViewCommand(CLI::App& app, ViewOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "view",
      "Interactive viewer: the scene in a window (GLFW, OpenGL 4.5) with the shaders of `render`, "
      "panels that edit the scene model, the pixel check and frame mutants live");
  sub->add_option("scene", o.scene_file, "Scene file (JSON); the built-in default scene otherwise");
  sub->add_option("--set", o.sets, "Override a scene value: PATH=VALUE (repeatable)")->take_all();
  sub->add_option("--width", o.width, "Window and frame width (overrides the scene's)")
      ->check(CLI::Range(1, 16384));
  sub->add_option("--height", o.height, "Window and frame height (overrides the scene's)")
      ->check(CLI::Range(1, 16384));
  sub->add_option("--frames", o.frames,
                  "Exit after N frames (after the commands file, if any); default: when the "
                  "window is closed, or the commands file is done")
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--screenshot", o.screenshot, "At exit, the window with its panels as PNG");
  sub->add_option(
      "--commands", o.commands,
      "A file of scripted changes, one a line: set PATH=VALUE, frame N, click KEY, drag DX DY, "
      "screenshot FILE, frame-png FILE, save FILE, mutant ID|none, validate, "
      "overlay on|off");
  sub->add_option("--save", o.save, "At exit, the scene as a scene file (for `pbrcheck render`)");
  sub->add_option("--bake-size", o.bake_size,
                  "Face size of the environment's bake (power of two, default 256)");
  sub->add_flag("--quiet", o.quiet, "Print nothing but errors");
}

int runView(const ViewOptions& o) {
#ifdef PBRCHECK_HAVE_VIEWER
  viewer::ViewerOptions v;
  v.scene_file = o.scene_file;
  v.sets = o.sets;
  v.width = o.width;
  v.height = o.height;
  v.frames = o.frames;
  v.screenshot = o.screenshot;
  v.commands = o.commands;
  v.save = o.save;
  v.bake_size = o.bake_size;
  v.quiet = o.quiet;
  return viewer::runViewer(v);
#else
  (void)o;
  std::fprintf(stderr,
               "pbrcheck view: the viewer was not built (%s); for a headless frame use `pbrcheck "
               "render SCENE -o DIR`\n",
               PBRCHECK_VIEWER_MISSING);
  return kExitInputError;
#endif
}

}  // namespace pbrcheck::cli
