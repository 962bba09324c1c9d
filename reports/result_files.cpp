#include "reports/result_files.h"

#include "io/error.h"
#include "io/files.h"
#include "io/image_io.h"
#include "reports/result_json.h"

namespace pbrcheck::reports {

namespace fs = std::filesystem;

void checkOutputFile(const std::string& path, const char* option) {
  if (path.empty()) return;
  const auto parent = fs::absolute(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw InputError(path + ": cannot write " + option + ": folder " + parent.string() +
                     " does not exist");
  if (fs::is_directory(path, ec))
    throw InputError(path + ": cannot write " + option + ": it is a folder (" + option +
                     " names a file)");
}

std::vector<fs::path> writeResultFolder(const fs::path& dir, check::ResultDocument& doc,
                                        const std::string& json_name) {
  std::error_code ec;
  if (!fs::is_directory(fs::absolute(dir).parent_path(), ec))
    throw InputError(dir.string() + ": cannot write the result: folder " +
                     fs::absolute(dir).parent_path().string() + " does not exist");
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string() + ": cannot create the output folder" +
                     (ec ? ": " + ec.message() : std::string()));
  std::vector<fs::path> written;
  for (auto& stage : doc.stages)
    for (auto& im : stage.images) {
      if (im.image.pixels.empty() || im.file.empty()) continue;
      const fs::path file = dir / im.file;
      fs::create_directories(file.parent_path(), ec);
      if (file.extension() == ".png")
        writePng(file, im.image);
      else
        writeExr(file, im.image, im.exr);
      im.width = im.image.width;
      im.height = im.image.height;
      im.pixel_sha1 = pixelHash(im.image);
      written.push_back(file);
    }
  writeFileAtomic(dir / json_name, toJson(doc).dump(2) + "\n");
  written.push_back(dir / json_name);
  return written;
}

void writeResultFile(const fs::path& file, const check::ResultDocument& doc) {
  check::ResultDocument without = doc;
  for (auto& s : without.stages)
    for (auto& im : s.images) im.pixel_sha1.clear();
  writeFileAtomic(file, toJson(without).dump(2) + "\n");
}

}  // namespace pbrcheck::reports
