// The declared sizes of an OpenEXR file (its attributes, windows and tiles), checked before
// OpenEXR reads its header.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pbrcheck {

// OpenEXR 3.1 allocates each header attribute at the size the file declares before reading it: a
// 429-byte file whose string attribute claimed 1.8 GB took 16 s and 1.9 GB to be refused (found by
// fuzz/environment_fuzzer.cpp). So the declared sizes of an OpenEXR file (magic 76 2f 31 01,
// whatever its name) are checked against the file first. The header is a list of attributes (name
// and type NUL-terminated, a little-endian int32 size, the value) ended by an empty name; a
// multi-part file (version bit 12) has several, ended by an empty header. Anything else malformed
// is left to OpenEXR, which reports it.
// OpenEXR also sizes its line and tile buffers by the declared windows before a pixel is read (a
// 320-byte file whose data window was 16777223 pixels wide took over 10 s under ASan, found by
// fuzz_environment_million): so the windows (dataWindow, displayWindow: box2i) and the tile size
// (tiles: tiledesc) of every part are returned, for the caller to check against its limits.
// Throws InputError "PATH: corrupt or truncated image: OpenEXR attribute ... claims N bytes";
// returns nothing for a file that is not OpenEXR.
struct ExrDeclaredSize {
  std::string attribute;  // "dataWindow", "displayWindow" or "tiles"
  int64_t width = 0, height = 0;
};
std::vector<ExrDeclaredSize> checkExrHeader(const std::filesystem::path& path);

}  // namespace pbrcheck
