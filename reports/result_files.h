// Results on disk: a result document as JSON, with the images of its stages beside it. Every file
// is written through a temporary file renamed into place (io/files.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "check/result.h"

namespace pbrcheck::reports {

// Writes each stage image that has pixels into `dir` (its `file`: ".png" as 8-bit PNG, anything
// else as OpenEXR with its options), records its size and pixel hash, then writes the document as
// `dir`/`json_name`. `dir` is created where missing (its parent must exist). Returns the files,
// the JSON last.
std::vector<std::filesystem::path> writeResultFolder(const std::filesystem::path& dir,
                                                     check::ResultDocument& document,
                                                     const std::string& json_name);

// The document alone, without its images (validate --json).
void writeResultFile(const std::filesystem::path& file, const check::ResultDocument& document);

// An output file's folder must exist, and the path must not be a folder, before any work is done:
// InputError naming `option`.
void checkOutputFile(const std::string& path, const char* option);

}  // namespace pbrcheck::reports
