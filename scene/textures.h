// The images behind a material's maps: the built-in procedural maps of the default sphere, and
// map files, decoded to linear float.
#pragma once

#include <filesystem>

#include "io/image_io.h"
#include "scene/scene.h"

namespace pbrcheck::scene {

// The height of the procedural stones in units of the unit sphere's radius: the procedural normal
// map is that of the sphere displaced by kProceduralRelief times the displacement map (so a scene
// that displaces by it, displacement_scale 0.03, draws the geometry its normal map describes).
inline constexpr double kProceduralRelief = 0.03;

// The procedural maps of the built-in sphere, generated in double from one height field so that
// they belong together: a tiled pattern of rounded stones (height), their normal map (tangent
// space, OpenGL / glTF convention as brdf/normal_mapping.glsl: x along +u, y up the image, i.e.
// towards decreasing v since v grows down the image, z out of the surface; stored (n + 1) / 2),
// mortar cavities darker in the AO, metal stones among dielectric ones (metalness 0 or 1), varied
// roughness, and colours; the emissive map glows in the mortar (warm orange, the stones black) and
// the opacity map makes the mortar see-through (0.35, the stones 1). Deterministic: the same image
// on every run. 3 channels (albedo, normal, emissive) or 1. Width is twice the height (the sphere's
// u runs around, v pole to pole); height in [8, 8192] (std::invalid_argument otherwise).
Image proceduralMap(MapKind kind, int height = 512);

// A map file as linear float: colour maps (albedo, emissive) in 8-bit files are sRGB-encoded and
// decoded with the IEC 61966-2-1 curve; every other map and every float file is read as stored.
// Scalar maps keep channel `channel` in [-1, 3] (-1: the first; 3: alpha, 1 where the file has
// none). 3 channels for albedo, normal, emissive, 1 otherwise. InputError from readImage for a
// bad file.
Image loadMapImage(const std::filesystem::path& file, MapKind kind, int channel = -1);

// srgbToLinear and linearToSrgb: io/image_io.h.

}  // namespace pbrcheck::scene
