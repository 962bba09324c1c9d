#include "io/exr_header.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "io/error.h"

namespace pbrcheck {
namespace {

// The bytes a channel list takes as OpenEXR reads it (entries of a NUL-terminated name and 16
// bytes of pixel type, pLinear, reserved and sampling, then an empty name), or 0 where it runs
// past `value`. OpenEXR reads the list by its entries, not by the attribute's declared size, and
// goes on from where the list ended: where the two disagree, it reads the next attribute from
// another place than this check does (found by fuzz_environment_million: an attribute it then
// read claimed gigabytes).
size_t channelListBytes(const std::string& value) {
  for (size_t at = 0; at < value.size();) {
    const size_t end = value.find('\0', at);
    if (end == std::string::npos) return 0;
    if (end == at) return at + 1;  // the empty name that ends the list
    at = end + 1 + 16;
  }
  return 0;
}

// The size of a value of a fixed-size OpenEXR type (OpenEXR 3.1, ImfStandardAttributes), 0 for
// the others. OpenEXR reads such a value by its type and the next attribute right after it,
// whatever size the file declares (found by fuzz_environment_million: a float declared as 12
// bytes): the two readings of the header part there.
int fixedSize(const std::string& type) {
  static const std::pair<const char*, int> kSizes[] = {
      {"box2i", 16},   {"box2f", 16}, {"compression", 1}, {"deepImageState", 1}, {"double", 8},
      {"envmap", 1},   {"float", 4},  {"int", 4},         {"lineOrder", 1},      {"m33f", 36},
      {"m33d", 72},    {"m44f", 64},  {"m44d", 128},      {"rational", 8},       {"tiledesc", 9},
      {"timecode", 8}, {"v2i", 8},    {"v2f", 8},         {"v2d", 16},           {"v3i", 12},
      {"v3f", 12},     {"v3d", 24},   {"keycode", 28},    {"chromaticities", 32}};
  for (const auto& [name, size] : kSizes)
    if (type == name) return size;
  return 0;
}

}  // namespace

std::vector<ExrDeclaredSize> checkExrHeader(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), sizeof head) ||
      std::memcmp(head, "\x76\x2f\x31\x01", 4) != 0)
    return {};
  std::error_code ec;
  const uintmax_t file_size = fs::file_size(path, ec);
  if (ec) return {};
  std::vector<ExrDeclaredSize> sizes;
  const bool multipart = (head[5] & 0x10) != 0;  // version flags: bit 12 of the little-endian word
  const auto readName = [&](std::string& out) {  // false where it is not NUL-terminated in time
    out.clear();
    for (char c; in.get(c);) {
      if (c == '\0') return true;
      if (out.size() == 255) return false;
      out += c;
    }
    return false;
  };
  std::string name, type;
  bool header_empty = true;
  while (readName(name)) {
    if (name.empty()) {
      if (!multipart || header_empty) return sizes;
      header_empty = true;
      continue;
    }
    header_empty = false;
    int32_t size = 0;  // little-endian, as the hosts pbrcheck runs on
    if (!readName(type) || !in.read(reinterpret_cast<char*>(&size), sizeof size)) return sizes;
    const auto at = static_cast<uintmax_t>(in.tellg());
    if (size < 0 || static_cast<uintmax_t>(size) > file_size - at)
      throw InputError(path.string() + ": corrupt or truncated image: OpenEXR attribute \"" + name +
                       "\" claims " + std::to_string(size) + " bytes, the file has " +
                       std::to_string(file_size));
    if ((type == "box2i" && size == 16) || (type == "tiledesc" && size == 9)) {
      int32_t v[4] = {};
      if (!in.read(reinterpret_cast<char*>(v), type == "box2i" ? 16 : 8)) return sizes;
      if (type == "box2i")  // xMin, yMin, xMax, yMax
        sizes.push_back({name, int64_t{v[2]} - v[0] + 1, int64_t{v[3]} - v[1] + 1});
      else  // xSize, ySize (unsigned), then the level mode
        sizes.push_back({name, static_cast<uint32_t>(v[0]), static_cast<uint32_t>(v[1])});
      in.seekg(size - (type == "box2i" ? 16 : 8), std::ios::cur);
      continue;
    }
    if (const int fixed = fixedSize(type); fixed > 0 && size != fixed)
      throw InputError(path.string() + ": corrupt or truncated image: OpenEXR attribute \"" + name +
                       "\" of type " + type + " declares " + std::to_string(size) + " bytes, not " +
                       std::to_string(fixed));
    if (type == "chlist") {
      std::string value(static_cast<size_t>(size), '\0');
      if (!in.read(value.data(), size)) return sizes;
      const size_t parsed = channelListBytes(value);
      if (parsed != value.size())
        throw InputError(path.string() + ": corrupt or truncated image: OpenEXR attribute \"" +
                         name + "\" declares " + std::to_string(size) +
                         " bytes, its channel list " +
                         (parsed == 0 ? std::string("does not end in them")
                                      : "takes " + std::to_string(parsed)));
      continue;
    }
    in.seekg(size, std::ios::cur);
  }
  return sizes;
}

}  // namespace pbrcheck
