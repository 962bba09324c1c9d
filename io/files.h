// Reading inputs and writing outputs. Reads name the file in their errors; writes go to a
// temporary file in the same folder that is renamed into place, so that a reader never sees a
// half-written result.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace pbrcheck {

// Whole file as text; InputError "PATH: cannot read: REASON" when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

// Writes `content` to PATH.tmp-PID-N in the same folder, flushes it, and renames it onto `path`.
// InputError "PATH: cannot write: REASON" on failure, and the temporary file is removed.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

}  // namespace pbrcheck
