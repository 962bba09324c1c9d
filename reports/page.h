// The report's page builder: sections, paragraphs, tables, figures (PNG images through
// OpenImageIO, plots described as data for reports/plots.py), the A/B swipe, and the page itself.
// It knows no section: each section of the report is a free function over a Page and the results
// (reports/sections.h). Every text and attribute value is escaped here.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "io/image_io.h"

namespace pbrcheck::reports {

// A table of text cells; a cell's class ("pass", "fail") colours it.
struct HtmlTable {
  struct Cell {
    std::string text, cls;
    int span = 1;
  };
  std::vector<std::string> head;
  std::vector<std::vector<Cell>> rows;
  std::string cls;                       // the table's own class
  std::vector<std::string> row_classes;  // per row, optional
  void add(std::vector<Cell> row, std::string row_class = "") {
    rows.push_back(std::move(row));
    row_classes.push_back(std::move(row_class));
  }
};

class Page {
 public:
  // Writes its images and plot descriptions under `dir` (images/, plots/).
  explicit Page(std::filesystem::path dir);

  void section(const std::string& id, const std::string& title);
  void endSection();
  void heading(const std::string& text);  // a heading within a section
  void para(const std::string& text, const char* cls = nullptr);
  void table(const HtmlTable& table);
  void beginDetails(const std::string& summary, bool open = false);
  void endDetails();
  void preformatted(const std::string& text);
  void list(const std::vector<std::pair<std::string, std::string>>& code_items);

  // An image of the report, as images/NAME.png; returns its path in the page.
  std::string png(const Image& image, const std::string& name);
  std::string copyPng(const std::filesystem::path& source, const std::string& name);
  // A plot for reports/plots.py, as plots/NAME.svg; returns its path in the page.
  std::string plot(nlohmann::json spec, const std::string& name);

  void figure(const std::string& file, const std::string& caption);
  // Figures side by side; `pixelated` for small images shown large; `strip` at a fixed width.
  void imageRow(const std::vector<std::pair<std::string, std::string>>& images, bool pixelated,
                bool strip = false);
  // Two images of one size stacked: a slider uncovers the second over the first, a button shows
  // one or the other.
  void swipe(const std::string& a, const std::string& b, const std::string& label_a,
             const std::string& label_b);

  const nlohmann::json& plots() const { return plots_; }
  int images() const { return images_; }
  // The whole page.
  std::string html(const std::string& title, const std::string& subtitle) const;

 private:
  std::filesystem::path dir_;
  std::ostringstream body_, nav_;
  nlohmann::json plots_ = nlohmann::json::array();
  int images_ = 0;
};

}  // namespace pbrcheck::reports
