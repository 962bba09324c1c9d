// Frames: the validation frame beside the reference's and the error heat map (with a swipe),
// pbrcheck render's frames and their --check, and with two sets the A/B swipe and |A - B|.
#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {
namespace {

// The validation frame of set k; returns its GPU image's path in the page ("" where none).
std::string validationFrame(Page& page, const Runs& runs, size_t k) {
  const auto [file, frame] = findStage(runs.sets[k], "frame");
  if (!frame || !frame->image("frame_gpu") || !frame->image("frame_reference") ||
      !frame->image("frame_error"))
    return "";
  page.heading("Pixel check of the validation frame" + runs.suffix(k));
  page.para("The built-in scene with every map at " +
            std::to_string(frame->image("frame_gpu")->width) + " x " +
            std::to_string(frame->image("frame_gpu")->height) +
            ", every pixel recomputed by the reference from the GPU's per-pixel inputs. The error "
            "image is the largest |gpu - ref| / tolerance of the pixel over every row, through the "
            "inferno colour map over log10 in [-4, 1]; the rows are in the equivalence section.");
  const std::string n = "frame_" + std::to_string(k);
  const std::string gpu = page.copyPng(file->imagePath(*frame->image("frame_gpu")), n + "_gpu");
  const std::string ref =
      page.copyPng(file->imagePath(*frame->image("frame_reference")), n + "_reference");
  const std::string err = page.png(
      errorHeatMapOf(readStageImage(*file, *frame->image("frame_error"), 1)), n + "_error");
  page.imageRow({{gpu, "GPU"}, {ref, "reference (double)"}, {err, "error / tolerance"}}, true);
  page.swipe(gpu, ref, "GPU", "reference");
  return gpu;
}

void renderedFrame(Page& page, const Runs& runs, size_t k) {
  const ResultSet& set = runs.sets[k];
  if (!set.render) return;
  const check::StageResult* render = set.render->doc.stage("render");
  if (!render) return;
  page.heading("Rendered frame" + runs.suffix(k));
  std::vector<std::pair<std::string, std::string>> row;
  const std::string n = "render_" + std::to_string(k);
  if (const auto* png = render->image("frame_display"))
    row.push_back({page.copyPng(set.render->imagePath(*png), n), png->file});
  const check::StageResult* checked =
      set.render_check ? set.render_check->doc.stage("render-check") : nullptr;
  if (checked)
    if (const auto* heat = checked->image("error_heat_map"))
      row.push_back({page.copyPng(set.render_check->imagePath(*heat), n + "_error"),
                     "render --check: error / tolerance"});
  page.imageRow(row, false);
  page.para(std::to_string(render->parameters.value("triangles", 0LL)) + " triangles; frame " +
            html::format(render->timing.seconds * 1e3) + " ms on the GPU" +
            (checked ? std::string("; its pixel check is in the equivalence section.") : "."));
}

}  // namespace

void framesSection(Page& page, const Runs& runs) {
  bool any = false;
  for (const auto& s : runs.sets) {
    const auto* f = findStage(s, "frame").stage;
    any = any || (f && f->image("frame_gpu")) || s.render;
  }
  if (!any) return;
  page.section("frames", "Frames");
  std::vector<std::string> gpu_frames;
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    const std::string gpu = validationFrame(page, runs, k);
    if (!gpu.empty()) gpu_frames.push_back(gpu);
    renderedFrame(page, runs, k);
  }
  if (runs.comparing() && gpu_frames.size() == 2) {
    page.heading("A against B");
    const auto a = findStage(runs.sets[0], "frame"), b = findStage(runs.sets[1], "frame");
    const Image ia = readStageImage(*a.file, *a.stage->image("frame_gpu"), 3);
    const Image ib = readStageImage(*b.file, *b.stage->image("frame_gpu"), 3);
    if (ia.width == ib.width && ia.height == ib.height) {
      page.swipe(gpu_frames[0], gpu_frames[1], "A", "B");
      page.imageRow({{page.png(differenceHeatMap(ia, ib), "frame_difference"),
                      "|A - B| (display values), magma over log10 in [-6, 0]"}},
                    true);
    } else {
      page.para("The two runs' frames differ in size; no pixel comparison.");
    }
  }
  page.endSection();
}

}  // namespace pbrcheck::reports
