// tinygltf's implementation compiled into the glTF fuzzer, so that its parsing is instrumented
// (coverage and sanitizers) like pbrcheck's own code; the rest of pbrcheck links Debian's
// libtinygltf. Third-party code: built without pbrcheck's warnings. fuzz/CMakeLists.txt leaves
// stb_image out (TINYGLTF_NO_STB_IMAGE): pbrcheck decodes the images, never tinygltf.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
