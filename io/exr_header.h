// The declared attribute sizes of an OpenEXR file, checked before OpenEXR reads its header.
#pragma once

#include <filesystem>

namespace pbrcheck {

// OpenEXR 3.1 allocates each header attribute at the size the file declares before reading it: a
// 429-byte file whose string attribute claimed 1.8 GB took 16 s and 1.9 GB to be refused (found by
// fuzz/environment_fuzzer.cpp). So the declared sizes of an OpenEXR file (magic 76 2f 31 01,
// whatever its name) are checked against the file first. The header is a list of attributes (name
// and type NUL-terminated, a little-endian int32 size, the value) ended by an empty name; a
// multi-part file (version bit 12) has several, ended by an empty header. Anything else malformed
// is left to OpenEXR, which reports it.
// Throws InputError "PATH: corrupt or truncated image: OpenEXR attribute ... claims N bytes".
void checkExrAttributeSizes(const std::filesystem::path& path);

}  // namespace pbrcheck
