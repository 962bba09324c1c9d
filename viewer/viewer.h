// `pbrcheck view`: the interactive viewer. A GLFW window with an OpenGL 4.5 core context draws the
// scene through render::Renderer (the GLSL of `pbrcheck render`) and Dear ImGui's panels on top:
// Global (environment), Camera, Entities (every node, its transform, material factors and maps),
// Light, Post (tone mapping, exposure, gamma), Validate (the pixel check of the current frame, its
// heat map and statistics, the frame mutants) and Frame time. Every control edits the same
// scene::Scene that scene files and --set edit; `save` writes it as a scene file that
// `pbrcheck render` reproduces.
//
// A commands file scripts the viewer (tests run it under Xvfb), one command a line, `#` comments:
//   set PATH=VALUE     a --set assignment (entities.sphere.material.roughness=0.9)
//   frame N            draw N frames
//   click KEY          a mouse click through Dear ImGui's input (io.MousePos, io.MouseDown) on
//                      the control KEY (its --set path: entities.sphere.material.maps.albedo)
//   drag DX DY         a left-button drag from the frame's centre by (DX, DY) pixels, through the
//                      same input: orbits the camera
//   screenshot FILE    the window, panels included (PNG)
//   frame-png FILE     the renderer's display frame alone, as `pbrcheck render` writes frame.png
//   save FILE          the scene as a scene file
//   mutant ID|none     a frame mutant (render/mutants.json) in place of its shader file
//   validate           the pixel check of the current frame (the heat map is shown over it)
//   overlay on|off     the heat map over the frame, or the frame
//   stats              prints "renderer builds: N (last T ms), in place: M (last T ms)": the
//                      Renderers built so far and the changes applied to one in place
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace pbrcheck::viewer {

struct ViewerOptions {
  std::string scene_file;  // empty: the built-in default scene
  std::vector<std::string> sets;
  std::optional<int> width, height;
  int frames = 0;  // exit after this many frames (after the commands); 0: when the window closes
  std::string screenshot, commands, save;
  int bake_size = 256;
  bool quiet = false;
};

// Exit codes as every subcommand: 0, 1 (a GL fault), 2 (bad input, no display).
int runViewer(const ViewerOptions& options);

}  // namespace pbrcheck::viewer
