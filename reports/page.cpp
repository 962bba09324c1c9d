#include "reports/page.h"

#include "reports/html.h"

namespace pbrcheck::reports {
namespace {

namespace fs = std::filesystem;
using html::escape;

constexpr const char* kStyle = R"(
body { font: 14px/1.45 "DejaVu Sans", sans-serif; margin: 0; color: #1d2330; background: #f6f7f9; }
header { background: #1d2330; color: #fff; padding: 14px 24px; }
header h1 { margin: 0; font-size: 20px; }
header p { margin: 4px 0 0; color: #c5cad6; }
nav { padding: 8px 24px; background: #e7e9ee; position: sticky; top: 0; z-index: 2; }
nav a { margin-right: 16px; color: #24478f; text-decoration: none; }
main { padding: 8px 24px 40px; }
section { background: #fff; border: 1px solid #dde0e6; border-radius: 6px; padding: 8px 18px 16px; margin: 16px 0; }
h2 { font-size: 18px; } h3 { font-size: 15px; margin-top: 22px; }
table { border-collapse: collapse; margin: 8px 0; font-size: 13px; }
th, td { border: 1px solid #dde0e6; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f0f2f5; }
td.pass { color: #16743a; font-weight: bold; } td.fail { color: #b3261e; font-weight: bold; }
td.heat0 { background: #e8f5e9; } td.heat1 { background: #c8e6c9; } td.heat2 { background: #dcedc8; }
td.heat3 { background: #f0f4c3; } td.heat4 { background: #fff9c4; } td.heat5 { background: #ffecb3; }
td.heat6 { background: #ffe0b2; } td.heat7 { background: #ffccbc; } td.heat8 { background: #ffab91; }
td.heat9 { background: #ef9a9a; } td.differs { background: #fff3cd; }
p.verdict { font-size: 16px; font-weight: bold; } p.verdict.pass { color: #16743a; } p.verdict.fail { color: #b3261e; }
p.note { color: #5b6270; font-size: 12px; }
.row { display: flex; flex-wrap: wrap; gap: 12px; align-items: flex-start; }
figure { margin: 6px 0; } figure img { max-width: 100%; border: 1px solid #dde0e6; }
figcaption { font-size: 12px; color: #5b6270; max-width: 640px; }
.pixelated img { image-rendering: pixelated; min-width: 192px; }
.strip figure { width: 256px; } .strip figure img { width: 256px; }
.swipe { margin: 10px 0; display: inline-block; }
.swipe .stack { position: relative; display: inline-block; }
.swipe .stack img { display: block; width: 576px; image-rendering: pixelated; }
.swipe .stack img.top { position: absolute; left: 0; top: 0; clip-path: inset(0 50% 0 0); }
.swipe .controls { display: flex; gap: 8px; align-items: center; font-size: 12px; }
.swipe input { width: 360px; }
table.meta td { white-space: pre-wrap; font-family: "DejaVu Sans Mono", monospace; font-size: 12px; }
pre { background: #f0f2f5; padding: 8px; overflow-x: auto; font-size: 12px; }
)";

// The swipe (a slider uncovers the second image over the first; the button shows one, then the
// other) and a check that every image loaded, reported on <body> for the browser test.
constexpr const char* kScript = R"(
document.querySelectorAll('.swipe').forEach(function (s) {
  var top = s.querySelector('img.top'), range = s.querySelector('input'), button = s.querySelector('button');
  function show(v) { top.style.clipPath = 'inset(0 ' + (100 - v) + '% 0 0)'; }
  range.addEventListener('input', function () { show(range.value); });
  button.addEventListener('click', function () { range.value = range.value > 50 ? 0 : 100; show(range.value); });
});
window.addEventListener('load', function () {
  var images = Array.prototype.slice.call(document.images);
  var broken = images.filter(function (i) { return !i.complete || i.naturalWidth === 0; });
  broken.forEach(function (i) { console.error('image did not load: ' + i.getAttribute('src')); });
  document.body.setAttribute('data-images', String(images.length));
  document.body.setAttribute('data-broken', String(broken.length));
});
)";

}  // namespace

Page::Page(fs::path dir) : dir_(std::move(dir)) {
  fs::create_directories(dir_ / "images");
  fs::create_directories(dir_ / "plots");
}

void Page::section(const std::string& id, const std::string& title) {
  body_ << "<section id=\"" << escape(id) << "\">\n<h2>" << escape(title) << "</h2>\n";
  nav_ << "<a href=\"#" << escape(id) << "\">" << escape(title) << "</a>\n";
}

void Page::endSection() { body_ << "</section>\n"; }

void Page::heading(const std::string& text) { body_ << "<h3>" << escape(text) << "</h3>\n"; }

void Page::para(const std::string& text, const char* cls) {
  body_ << "<p" << (cls ? std::string(" class=\"") + cls + "\"" : "") << ">" << escape(text)
        << "</p>\n";
}

void Page::table(const HtmlTable& t) {
  body_ << "<table" << (t.cls.empty() ? "" : " class=\"" + escape(t.cls) + "\"") << "><tr>";
  for (const auto& h : t.head) body_ << "<th>" << escape(h) << "</th>";
  body_ << "</tr>\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& rc = r < t.row_classes.size() ? t.row_classes[r] : "";
    body_ << "<tr" << (rc.empty() ? "" : " class=\"" + escape(rc) + "\"") << ">";
    for (const auto& c : t.rows[r]) {
      body_ << "<td";
      if (!c.cls.empty()) body_ << " class=\"" << escape(c.cls) << "\"";
      if (c.span > 1) body_ << " colspan=\"" << c.span << "\"";
      body_ << ">" << escape(c.text) << "</td>";
    }
    body_ << "</tr>\n";
  }
  body_ << "</table>\n";
}

void Page::beginDetails(const std::string& summary, bool open) {
  body_ << "<details" << (open ? " open" : "") << "><summary>" << escape(summary) << "</summary>\n";
}

void Page::endDetails() { body_ << "</details>\n"; }

void Page::preformatted(const std::string& text) { body_ << "<pre>" << escape(text) << "</pre>\n"; }

void Page::list(const std::vector<std::pair<std::string, std::string>>& items) {
  body_ << "<ul>\n";
  for (const auto& [code, more] : items)
    body_ << "<li><code>" << escape(code) << "</code>"
          << (more.empty() ? "" : ": <code>" + escape(more) + "</code>") << "</li>\n";
  body_ << "</ul>\n";
}

std::string Page::png(const Image& image, const std::string& name) {
  const std::string file = "images/" + name + ".png";
  writePng(dir_ / file, image);
  ++images_;
  return file;
}

std::string Page::copyPng(const fs::path& source, const std::string& name) {
  return png(readImage(source, {.channels = 3}), name);
}

std::string Page::plot(nlohmann::json spec, const std::string& name) {
  const std::string file = "plots/" + name + ".svg";
  spec["file"] = file;
  plots_.push_back(std::move(spec));
  return file;
}

void Page::figure(const std::string& file, const std::string& caption) {
  body_ << "<figure><img src=\"" << escape(file) << "\" alt=\"" << escape(caption)
        << "\"><figcaption>" << escape(caption) << "</figcaption></figure>\n";
}

void Page::imageRow(const std::vector<std::pair<std::string, std::string>>& images, bool pixelated,
                    bool strip) {
  if (strip) body_ << "<div class=\"strip\">";
  body_ << "<div class=\"row" << (pixelated ? " pixelated" : "") << "\">\n";
  for (const auto& [file, caption] : images) figure(file, caption);
  body_ << "</div>\n";
  if (strip) body_ << "</div>\n";
}

void Page::swipe(const std::string& a, const std::string& b, const std::string& label_a,
                 const std::string& label_b) {
  body_ << "<div class=\"swipe\"><div class=\"stack\"><img src=\"" << escape(a) << "\" alt=\""
        << escape(label_a) << "\"><img class=\"top\" src=\"" << escape(b) << "\" alt=\""
        << escape(label_b) << "\"></div>\n<div class=\"controls\"><span>" << escape(label_a)
        << "</span><input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"swipe "
           "between the two images\"><span>"
        << escape(label_b) << "</span><button type=\"button\">toggle</button></div></div>\n";
}

std::string Page::html(const std::string& title, const std::string& subtitle) const {
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << escape(title) << "</title>\n<style>" << kStyle
       << "</style>\n</head>\n<body>\n<header><h1>" << escape(title) << "</h1><p>"
       << escape(subtitle) << "</p></header>\n<nav>" << nav_.str() << "</nav>\n<main>\n"
       << body_.str() << "</main>\n<script>" << kScript << "</script>\n</body>\n</html>\n";
  return page.str();
}

}  // namespace pbrcheck::reports
