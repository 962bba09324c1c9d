// Reading inputs and writing outputs. Reads name the file in their errors; writes go to a
// temporary file in the same folder that is renamed into place, so that a reader never sees a
// half-written result.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace pbrcheck {

// The largest text input read (a JSON document, a GLSL file): far above any real one, and it stops
// a 2 GB read of a device or a runaway file before the parser sees it.
inline constexpr uintmax_t kMaxTextInputBytes = uintmax_t{64} << 20;

// InputError "PATH: cannot read: is a FIFO (named pipe), not a regular file" (a character device,
// a block device, a socket, a folder), or the reason stat gives ("No such file or directory", "Too
// many levels of symbolic links"), before anything opens the path: open() blocks on a FIFO, and a
// device feeds a reader forever.
void requireRegularFile(const std::filesystem::path& path);

// Whole file as text; InputError "PATH: cannot read: REASON" when it cannot be read, is not a
// regular file, or is larger than `max_bytes`.
std::string readTextFile(const std::filesystem::path& path,
                         uintmax_t max_bytes = kMaxTextInputBytes);

// Writes `content` to PATH.tmp-PID-N in the same folder, flushes it, and renames it onto `path`.
// InputError "PATH: cannot write: REASON" on failure, and the temporary file is removed.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

}  // namespace pbrcheck
