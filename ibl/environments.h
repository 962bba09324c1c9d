// Environments: the built-in procedural ones (no file needed) and loading from files. Every
// environment enters the bake as an equirectangular float image (ibl/cubemap.glsl's convention).
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <vector>

#include "io/image_io.h"

namespace pbrcheck::ibl {

// Built-in environments, each an analytic radiance function L(direction) in double:
//   white     L = 1 everywhere: the white furnace
//   sky       an analytic sky over a dim ground, with a sun 0.53 degrees across and 10^5 times
//             brighter than the sky (the firefly test)
//   studio    a dark room lit by four rectangular softboxes and strips of 10 to 300 units
//   gradient  a smooth gradient of colour over the whole sphere
const std::vector<std::string>& builtinEnvironmentNames();
bool isBuiltinEnvironment(const std::string& name);
glm::dvec3 builtinRadiance(const std::string& name, const glm::dvec3& direction);

// The built-in rasterised to width x height: each pixel is the mean radiance over its solid angle
// (4 x 4 samples, stratified in longitude and cos(latitude)), so that a sun smaller than a pixel
// keeps its power.
Image builtinEnvironment(const std::string& name, int width = 1024, int height = 512);

// "builtin:NAME" or a file: an equirectangular .hdr/.exr/.png, or a six-face EXR (a vertical strip
// of six square faces in OpenGL order and orientation, as `pbrcheck bake` writes), which is
// resampled to an equirect image of 4n x 2n. InputError naming the file and the first bad texel
// for NaN, Inf, negative or missing data. `options` are readImage's (the fuzzer lowers the size
// limits; the channels are always 3).
Image loadEnvironment(const std::string& spec, const ImageReadOptions& options = {});

}  // namespace pbrcheck::ibl
