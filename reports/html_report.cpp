#include "reports/html_report.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "bench/compare.h"
#include "check/frame_check.h"
#include "gpu/shader_library.h"
#include "io/error.h"
#include "io/files.h"
#include "io/image_io.h"
#include "reference/environment_integrals.h"
#include "reports/html.h"
#include "reports/validate_report.h"

namespace pbrcheck::reports {
namespace {

namespace fs = std::filesystem;
using html::escape;
using html::format;
using html::number;
using nlohmann::json;

// --- Checks: every verdict of a result set, keyed so that two sets can be matched ------------

struct Check {
  std::string stage, name;
  bool pass = true;
  double value = NAN;      // error over tolerance, or the measurement
  double threshold = NAN;  // for measurements: the regression threshold
  std::string where;
  bool mutants = false;  // value caught out of threshold mutants
  std::string key() const { return stage + " / " + name; }
  std::string shown() const {
    if (mutants) return format(value) + "/" + format(threshold) + " caught";
    if (!std::isnan(threshold)) return format(value) + " (threshold " + format(threshold) + ")";
    return format(value);
  }
  // How close to failing: the error over tolerance, a measurement over its threshold, or for
  // mutants 1 + the survivors (so that any survivor ranks above a passing check).
  double closeness() const {
    if (mutants) return value < threshold ? 1.0 + (threshold - value) : 0.0;
    if (!std::isnan(threshold)) return threshold > 0 ? value / threshold : value;
    return value;
  }
};

std::string worstWhere(const json& row) {
  if (!row.contains("worst") || !row["worst"].is_object()) return "";
  const json& w = row["worst"];
  if (w.contains("where") && w["where"].is_string()) return w["where"];
  if (w.contains("sample")) {
    std::string s = "sample " + std::to_string(w["sample"].get<long long>());
    if (w.contains("component") && w["component"].is_string())
      s += ", " + w["component"].get<std::string>();
    return s;
  }
  return "";
}

void addRows(std::vector<Check>& out, const std::string& stage, const json& rows) {
  if (!rows.is_array()) return;
  for (const auto& r : rows)
    out.push_back({stage, r.value("term", "?"), r.value("pass", false),
                   number(r, "max_error_over_tolerance"), NAN, worstWhere(r)});
}

void addMutants(std::vector<Check>& out, const std::string& stage, const json& m) {
  if (!m.is_object()) return;
  const int total = m.value("total", 0), caught = m.value("caught", 0);
  std::string survivors;
  for (const auto& e : m["list"])
    if (!e.value("caught", false)) survivors += (survivors.empty() ? "" : ", ") + e.value("id", "");
  out.push_back({stage, "mutants caught", caught == total, static_cast<double>(caught),
                 static_cast<double>(total), survivors.empty() ? "" : "survived: " + survivors,
                 true});
}

std::vector<Check> checksOf(const ResultSet& set) {
  std::vector<Check> out;
  if (set.validate) {
    const json& v = set.validate->doc;
    addRows(out, "BRDF equivalence", v["terms"]);
    if (v.contains("mutants")) addMutants(out, "BRDF mutants", v["mutants"]);
    if (v.contains("ibl")) {
      const json& ibl = v["ibl"];
      for (const auto& e : ibl["equivalence"]) {
        const std::string env = e.value("environment", "?");
        addRows(out, "IBL bake equivalence (" + env + ")", e["bake"]);
        addRows(out, "IBL lookup equivalence (" + env + ")", e["lookups"]);
        addRows(out, "IBL lookup equivalence (" + env + ")", e["lookups_compensated"]);
      }
      for (const auto& a : ibl["accuracy_checks"])
        out.push_back({"IBL accuracy", a.value("name", "?"), a.value("pass", false),
                       number(a, "value"), number(a, "threshold"), ""});
      if (ibl.contains("mutants")) addMutants(out, "IBL mutants", ibl["mutants"]);
    }
    if (v.contains("frame")) {
      addRows(out, "frame pixel check", v["frame"]["check"]["rows"]);
      if (v["frame"].contains("mutants")) addMutants(out, "frame mutants", v["frame"]["mutants"]);
    }
  }
  if (set.render_check) addRows(out, "render --check", set.render_check->doc["rows"]);
  return out;
}

// --- The page -----------------------------------------------------------------------------

class Report {
 public:
  Report(const std::vector<ResultSet>& runs, fs::path dir) : runs_(runs), dir_(std::move(dir)) {
    fs::create_directories(dir_ / "images");
    fs::create_directories(dir_ / "plots");
  }

  ReportOutcome write();

 private:
  const std::vector<ResultSet>& runs_;
  fs::path dir_;
  std::ostringstream body_, nav_;
  json plots_ = json::array();
  int image_count_ = 0;
  int checks_ = 0, failed_ = 0, changed_ = 0;

  bool comparing() const { return runs_.size() == 2; }
  std::string runName(size_t k) const {
    return comparing() ? std::string(k == 0 ? "A" : "B") : std::string("");
  }

  void section(const std::string& id, const std::string& title) {
    body_ << "<section id=\"" << escape(id) << "\">\n<h2>" << escape(title) << "</h2>\n";
    nav_ << "<a href=\"#" << escape(id) << "\">" << escape(title) << "</a>\n";
  }
  void endSection() { body_ << "</section>\n"; }
  void para(const std::string& text, const char* cls = nullptr) {
    body_ << "<p" << (cls ? std::string(" class=\"") + cls + "\"" : "") << ">" << escape(text)
          << "</p>\n";
  }

  std::string plot(json spec, const std::string& name) {
    const std::string file = "plots/" + name + ".svg";
    spec["file"] = file;
    plots_.push_back(std::move(spec));
    return file;
  }
  void figure(const std::string& file, const std::string& caption) {
    body_ << "<figure><img src=\"" << escape(file) << "\" alt=\"" << escape(caption)
          << "\"><figcaption>" << escape(caption) << "</figcaption></figure>\n";
  }
  std::string png(const Image& image, const std::string& name) {
    const std::string file = "images/" + name + ".png";
    writePng(dir_ / file, image);
    ++image_count_;
    return file;
  }
  std::string copyPng(const fs::path& source, const std::string& name) {
    return png(readImage(source, {.channels = 3}), name);
  }

  void summary();
  void brdf();
  void ibl();
  void mutants();
  void frames();
  void bench();
  void reproduce();

  void swipe(const std::string& a, const std::string& b, const std::string& label_a,
             const std::string& label_b);
  void imageRow(const std::vector<std::pair<std::string, std::string>>& images, bool pixelated);
};

// --- Images ---------------------------------------------------------------------------------

// Reinhard x / (1 + x), then the sRGB curve: a look at HDR radiance (levels of the environment).
Image toneMapped(Image im) {
  for (float& v : im.pixels) {
    const double x = std::max(0.0f, v) / (1.0 + std::max(0.0f, v));
    v = static_cast<float>(x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055);
  }
  return im;
}

// |a - b| per pixel (max over channels) as a heat map of log10 over [-6, 0] through OpenImageIO's
// "magma" colour map: black where the two runs agree to 1e-6, white where they differ by 1.
Image differenceHeatMap(const Image& a, const Image& b) {
  Image d;
  d.width = a.width;
  d.height = a.height;
  d.channels = 1;
  d.pixels.assign(static_cast<size_t>(a.width) * a.height, 0.0f);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      float m = 0.0f;
      for (int c = 0; c < std::min(a.channels, b.channels); ++c)
        m = std::max(m, std::abs(a.at(x, y, c) - b.at(x, y, c)));
      d.at(x, y, 0) = (std::clamp(std::log10(std::max(m, 1e-12f)), -6.0f, 0.0f) + 6.0f) / 6.0f;
    }
  return colorMapped(d, "magma");
}

// A cube written by pbrcheck bake (faces +X, -X, +Y, -Y, +Z, -Z stacked from the top, height = 6
// width) as the horizontal cross of reports/validate_output.h.
Image stackedToCross(const Image& stacked) {
  const int n = stacked.width;
  Image im;
  im.width = 4 * n;
  im.height = 3 * n;
  im.channels = stacked.channels;
  im.pixels.assign(static_cast<size_t>(im.width) * im.height * im.channels, 0.0f);
  constexpr int kCell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  for (int face = 0; face < 6 && (face + 1) * n <= stacked.height; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int c = 0; c < im.channels; ++c)
          im.at(kCell[face][0] * n + i, kCell[face][1] * n + j, c) = stacked.at(i, face * n + j, c);
  return im;
}

fs::path imagePath(const ResultFile& r, const json& relative) {
  return r.file.parent_path() / relative.get<std::string>();
}

void Report::imageRow(const std::vector<std::pair<std::string, std::string>>& images,
                      bool pixelated) {
  body_ << "<div class=\"row" << (pixelated ? " pixelated" : "") << "\">\n";
  for (const auto& [file, caption] : images) figure(file, caption);
  body_ << "</div>\n";
}

// Two images of the same size stacked: a slider uncovers the second over the first, a button
// shows one or the other.
void Report::swipe(const std::string& a, const std::string& b, const std::string& label_a,
                   const std::string& label_b) {
  body_ << "<div class=\"swipe\"><div class=\"stack\"><img src=\"" << escape(a) << "\" alt=\""
        << escape(label_a) << "\"><img class=\"top\" src=\"" << escape(b) << "\" alt=\""
        << escape(label_b) << "\"></div>\n<div class=\"controls\"><span>" << escape(label_a)
        << "</span><input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"swipe "
           "between the two images\"><span>"
        << escape(label_b) << "</span><button type=\"button\">toggle</button></div></div>\n";
}

// --- Summary ------------------------------------------------------------------------------

void Report::summary() {
  section("summary", "Summary");
  std::vector<std::vector<Check>> checks;
  for (const auto& r : runs_) checks.push_back(checksOf(r));
  // The runs: GPU, pbrcheck, date, command.
  body_ << "<table class=\"meta\"><tr><th></th>";
  for (size_t k = 0; k < runs_.size(); ++k)
    body_ << "<th>" << escape(comparing() ? runName(k) + ": " + runs_[k].label : runs_[k].label)
          << "</th>";
  body_ << "</tr>\n";
  auto metaRow = [&](const std::string& name, auto value_of) {
    body_ << "<tr><th>" << escape(name) << "</th>";
    for (const auto& r : runs_) body_ << "<td>" << escape(value_of(r)) << "</td>";
    body_ << "</tr>\n";
  };
  metaRow("GPU renderer", [](const ResultSet& r) { return r.gpu().value("renderer", ""); });
  metaRow("vendor", [](const ResultSet& r) { return r.gpu().value("vendor", ""); });
  metaRow("OpenGL", [](const ResultSet& r) { return r.gpu().value("version", ""); });
  metaRow("EGL platform", [](const ResultSet& r) { return r.gpu().value("platform", ""); });
  metaRow("pbrcheck", [](const ResultSet& r) { return r.pbrcheck(); });
  metaRow("command", [](const ResultSet& r) {
    std::string all;
    for (const auto* f : {&r.validate, &r.render, &r.bake, &r.bench})
      if (*f) {
        const json& d = (*f)->doc;
        std::string c = d.value("command", "");
        if (c.empty() && d.contains("context")) c = d["context"].value("command", "");
        if (!c.empty()) all += (all.empty() ? "" : "\n") + c;
      }
    return all;
  });
  metaRow("date", [](const ResultSet& r) {
    if (r.validate) return r.validate->doc.value("date", "");
    if (r.bench) return r.bench->doc["context"].value("date", "");
    return std::string();
  });
  body_ << "</table>\n";

  const auto& last = checks.back();
  int failed = 0;
  for (const auto& c : last) failed += c.pass ? 0 : 1;
  body_ << "<p class=\"verdict " << (failed ? "fail" : "pass") << "\">"
        << escape(failed ? std::to_string(failed) + " of " + std::to_string(last.size()) +
                               " checks fail"
                         : "Every one of the " + std::to_string(last.size()) + " checks passes")
        << (comparing() ? " (B)" : "") << "</p>\n";

  auto checkTable = [&](const std::vector<const Check*>& a, const std::vector<const Check*>& b) {
    body_ << "<table class=\"checks\"><tr><th>stage</th><th>check</th>";
    for (size_t k = 0; k < runs_.size(); ++k)
      body_ << "<th>verdict " << runName(k) << "</th><th>worst " << runName(k) << "</th>";
    if (comparing()) body_ << "<th>B / A</th>";
    body_ << "<th>where</th></tr>\n";
    for (size_t i = 0; i < a.size(); ++i) {
      const Check& c = a[i] ? *a[i] : *b[i];
      body_ << "<tr><td>" << escape(c.stage) << "</td><td>" << escape(c.name) << "</td>";
      for (const Check* x :
           comparing() ? std::vector<const Check*>{a[i], b[i]} : std::vector<const Check*>{a[i]}) {
        if (!x) {
          body_ << "<td>absent</td><td></td>";
          continue;
        }
        body_ << "<td class=\"" << (x->pass ? "pass" : "fail") << "\">"
              << (x->pass ? "pass" : "FAIL") << "</td><td>" << escape(x->shown()) << "</td>";
      }
      if (comparing())
        body_ << "<td>"
              << (a[i] && b[i] && a[i]->value > 0 ? escape(format(b[i]->value / a[i]->value)) : "")
              << "</td>";
      body_ << "<td>" << escape(comparing() && b[i] ? b[i]->where : c.where) << "</td></tr>\n";
    }
    body_ << "</table>\n";
  };

  // One line per stage: how many checks, how many fail, the closest to failing and where.
  {
    std::vector<std::string> stages;
    for (const auto& run : checks)
      for (const auto& c : run)
        if (std::find(stages.begin(), stages.end(), c.stage) == stages.end())
          stages.push_back(c.stage);
    body_ << "<table class=\"stages\"><tr><th>stage</th>";
    for (size_t k = 0; k < runs_.size(); ++k)
      body_ << "<th>verdict " << runName(k) << "</th><th>closest to failing " << runName(k)
            << "</th><th>worst " << runName(k) << "</th><th>where " << runName(k) << "</th>";
    body_ << "</tr>\n";
    for (const auto& stage : stages) {
      body_ << "<tr><td>" << escape(stage) << "</td>";
      for (const auto& run : checks) {
        int n = 0, fails = 0;
        const Check* worst = nullptr;
        for (const auto& c : run) {
          if (c.stage != stage) continue;
          ++n;
          fails += c.pass ? 0 : 1;
          if (!worst || c.closeness() > worst->closeness()) worst = &c;
        }
        if (!worst) {
          body_ << "<td colspan=\"4\">absent</td>";
          continue;
        }
        body_ << "<td class=\"" << (fails ? "fail" : "pass") << "\">"
              << escape(fails ? std::to_string(fails) + " of " + std::to_string(n) + " FAIL"
                              : std::to_string(n) + " pass")
              << "</td><td>" << escape(worst->name) << "</td><td>" << escape(worst->shown())
              << "</td><td>" << escape(worst->where) << "</td>";
      }
      body_ << "</tr>\n";
    }
    body_ << "</table>\n";
  }

  if (comparing()) {
    // Matched by stage and name; the changed verdicts first.
    std::map<std::string, std::pair<const Check*, const Check*>> both;
    std::vector<std::string> order;
    for (int k = 0; k < 2; ++k)
      for (const auto& c : checks[static_cast<size_t>(k)]) {
        if (!both.count(c.key())) order.push_back(c.key());
        (k == 0 ? both[c.key()].first : both[c.key()].second) = &c;
      }
    // Changed: in both runs with different verdicts; checks of one run only (a stage the other
    // did not run) are listed apart.
    std::vector<const Check*> ca, cb, sa, sb, oa, ob;
    for (const auto& key : order) {
      const auto [a, b] = both[key];
      if (!a || !b) {
        oa.push_back(a);
        ob.push_back(b);
        continue;
      }
      const bool changed = a->pass != b->pass;
      (changed ? ca : sa).push_back(a);
      (changed ? cb : sb).push_back(b);
    }
    changed_ = static_cast<int>(ca.size());
    body_ << "<h3>Verdicts that changed from A to B</h3>\n";
    if (ca.empty())
      para("None: every check run in both has the same verdict in both.");
    else
      checkTable(ca, cb);
    body_ << "<details><summary>Every check run in both, side by side (" << sa.size()
          << " with the same verdict)</summary>\n";
    checkTable(sa, sb);
    body_ << "</details>\n";
    if (!oa.empty()) {
      body_ << "<details><summary>Checks of one run only (" << oa.size() << ")</summary>\n";
      checkTable(oa, ob);
      body_ << "</details>\n";
    }
  } else {
    std::vector<const Check*> a, none;
    for (const auto& c : last) a.push_back(&c);
    // Failures first, then in stage order.
    std::stable_partition(a.begin(), a.end(), [](const Check* c) { return !c->pass; });
    none.assign(a.size(), nullptr);
    body_ << "<details" << (failed ? " open" : "") << "><summary>Every check (" << a.size()
          << ")</summary>\n";
    checkTable(a, none);
    body_ << "</details>\n";
  }
  para(
      "worst: the largest error over its tolerance (below 1 passes) for equivalence checks; the "
      "measurement and its regression threshold for accuracy; mutants caught out of the total.",
      "note");
  checks_ = static_cast<int>(last.size());
  failed_ = failed;
  endSection();
}

// --- Per-stage tables ------------------------------------------------------------------------

// One table of equivalence rows (terms), with each run's error over tolerance side by side.
struct RowTable {
  std::vector<std::string> names;
  std::vector<std::map<std::string, json>> runs;  // per run: term -> row
};

RowTable rowTable(const std::vector<const json*>& rows_of_each_run) {
  RowTable t;
  for (const json* rows : rows_of_each_run) {
    std::map<std::string, json> m;
    if (rows && rows->is_array())
      for (const auto& r : *rows) {
        const std::string name = r.value("term", "?");
        if (std::find(t.names.begin(), t.names.end(), name) == t.names.end())
          t.names.push_back(name);
        m[name] = r;
      }
    t.runs.push_back(std::move(m));
  }
  return t;
}

std::string equivalenceTable(const RowTable& t, bool comparing) {
  std::ostringstream o;
  o << "<table><tr><th>term</th>";
  const char* names[] = {"A", "B"};
  for (size_t k = 0; k < t.runs.size(); ++k) {
    const std::string n = comparing ? std::string(" ") + names[k] : "";
    o << "<th>values" << n << "</th><th>max rel" << n << "</th><th>p99 rel" << n
      << "</th><th>err/tol" << n << "</th><th>verdict" << n << "</th>";
  }
  if (comparing) o << "<th>err/tol B / A</th>";
  o << "<th>worst at</th></tr>\n";
  for (const auto& name : t.names) {
    o << "<tr><td>" << escape(name) << "</td>";
    std::string where;
    std::vector<double> ratio;
    for (const auto& run : t.runs) {
      const auto it = run.find(name);
      if (it == run.end()) {
        o << "<td colspan=\"5\">absent</td>";
        ratio.push_back(NAN);
        continue;
      }
      const json& r = it->second;
      const bool pass = r.value("pass", false);
      o << "<td>" << r.value("values", 0LL) << "</td><td>"
        << escape(format(number(r, "max_relative_error"))) << "</td><td>"
        << escape(format(number(r, "p99_relative_error"))) << "</td><td>"
        << escape(format(number(r, "max_error_over_tolerance"))) << "</td><td class=\""
        << (pass ? "pass" : "fail") << "\">" << (pass ? "pass" : "FAIL") << "</td>";
      ratio.push_back(number(r, "max_error_over_tolerance"));
      where = worstWhere(r);
    }
    if (comparing)
      o << "<td>" << escape(ratio[0] > 0 ? format(ratio[1] / ratio[0]) : std::string("-"))
        << "</td>";
    o << "<td>" << escape(where) << "</td></tr>\n";
  }
  o << "</table>\n";
  return o.str();
}

void Report::brdf() {
  std::vector<const json*> terms;
  for (const auto& r : runs_) terms.push_back(r.validate ? &r.validate->doc["terms"] : nullptr);
  if (std::all_of(terms.begin(), terms.end(), [](const json* t) { return !t; })) return;
  section("brdf", "BRDF: GPU against the double reference");
  const json& v = (runs_.back().validate ? runs_.back() : runs_.front()).validate->doc;
  para(
      "Every term of brdf/brdf.glsl on the GPU against the reference in double on the same float "
      "inputs, over " +
      std::to_string(v["sweep"].value("count", 0)) + " configurations of the sweep (" +
      v.value("sweep_source", "") + "). Tolerance: " + v["tolerance"].value("rule", "") + ".");
  body_ << equivalenceTable(rowTable(terms), comparing());

  // Where the error lives: the largest error over tolerance in 20 bins of roughness and of NoV.
  const std::vector<std::string> shown = {"D", "G", "F", "specular", "diffuse", "radiance"};
  for (const auto& [key, axis] : std::vector<std::pair<std::string, std::string>>{
           {"by_roughness", "perceptual roughness"}, {"by_NoV", "NoV"}}) {
    json series = json::array();
    for (size_t k = 0; k < runs_.size(); ++k) {
      if (!terms[k]) continue;
      for (const auto& t : *terms[k]) {
        const std::string name = t.value("term", "");
        if (std::find(shown.begin(), shown.end(), name) == shown.end() || !t.contains(key))
          continue;
        const json& p = t[key];
        json x = json::array(), y = json::array();
        const int bins = p.value("bins", 0);
        for (int b = 0; b < bins; ++b) {
          if (p["values"][static_cast<size_t>(b)].get<long long>() == 0) continue;
          x.push_back((b + 0.5) / bins);
          y.push_back(number(p["max_error_over_tolerance"][static_cast<size_t>(b)]));
        }
        series.push_back({{"label", comparing() ? name + " (" + runName(k) + ")" : name},
                          {"x", x},
                          {"y", y},
                          {"style", k == 0 ? "-" : "--"}});
      }
    }
    figure(plot({{"kind", "lines"},
                 {"title", "Largest error over tolerance against " + axis},
                 {"xlabel", axis},
                 {"ylabel", "max |gpu - ref| / tolerance"},
                 {"logy", true},
                 {"legend_columns", 3},
                 {"hline", {{"y", 1.0}, {"label", "tolerance"}}},
                 {"series", series}},
                "brdf_" + key),
           "D, G, F, the specular BRDF, the diffuse BRDF and the radiance: the largest error over "
           "its tolerance in each of 20 bins of " +
               axis + " (pass below 1)");
  }
  endSection();
}

// The split-sum table's oracles, measured on the GPU's table: A + B <= 1 everywhere; in the
// first row (the smallest roughness) A + B -> 1 and A -> 1 - (1 - NoV)^5 (Schlick's Fresnel of a
// mirror); Karis 2014's mobile fit agrees to about 1e-2 (Karis's own accuracy).
json dfgOracles(const Image& lut) {
  double max_sum = 0.0, row0_sum = 0.0, row0_schlick = 0.0, karis = 0.0, min_value = 1.0;
  double karis_sum = 0.0;
  int karis_n = 0;
  for (int y = 0; y < lut.height; ++y)
    for (int x = 0; x < lut.width; ++x) {
      const double A = lut.at(x, y, 0), B = lut.at(x, y, 1);
      const double NoV = (x + 0.5) / lut.width, roughness = (y + 0.5) / lut.height;
      max_sum = std::max(max_sum, A + B);
      min_value = std::min({min_value, A, B});
      if (y == 0) {
        row0_sum = std::max(row0_sum, std::abs(A + B - 1.0));
        row0_schlick = std::max(row0_schlick, std::abs(A - (1.0 - std::pow(1.0 - NoV, 5.0))));
      }
      if (roughness >= 0.1 && NoV >= 0.1) {
        const glm::dvec2 fit = ref::dfgKarisMobileFit(NoV, roughness);
        const double d = std::max(std::abs(A - fit.x), std::abs(B - fit.y));
        karis = std::max(karis, d);
        karis_sum += d;
        ++karis_n;
      }
    }
  const double r0 = 0.5 / lut.height;
  return json::array(
      {{{"oracle", "max A + B (energy: at most 1)"},
        {"value", max_sum},
        {"pass", max_sum <= 1.0 + 1e-6}},
       {{"oracle", "min of A and B (not negative)"},
        {"value", min_value},
        {"pass", min_value >= 0.0}},
       {{"oracle", "max |A + B - 1| at roughness " + format(r0) + " (1 at roughness 0)"},
        {"value", row0_sum},
        {"pass", row0_sum < 2e-2}},
       {{"oracle", "max |A - (1 - (1 - NoV)^5)| at roughness " + format(r0)},
        {"value", row0_schlick},
        {"pass", row0_schlick < 2e-2}},
       // Karis's fit strays by up to 0.18 at high roughness (tests/dfg_test.cpp).
       {{"oracle", "mean |LUT - Karis 2014 mobile fit| (roughness, NoV >= 0.1; below 0.07)"},
        {"value", karis_n ? karis_sum / karis_n : 0.0},
        {"pass", karis_n && karis_sum / karis_n < 0.07}},
       {{"oracle", "max |LUT - Karis 2014 mobile fit| (the fit strays up to 0.18; below 0.2)"},
        {"value", karis},
        {"pass", karis < 0.2}}});
}

void Report::ibl() {
  std::vector<const json*> ibls;
  for (const auto& r : runs_)
    ibls.push_back(r.validate && r.validate->doc.contains("ibl") ? &r.validate->doc["ibl"]
                                                                 : nullptr);
  const bool any_bake = std::any_of(runs_.begin(), runs_.end(),
                                    [](const auto& r) { return static_cast<bool>(r.bake); });
  if (std::all_of(ibls.begin(), ibls.end(), [](const json* t) { return !t; }) && !any_bake) return;
  section("ibl", "Image-based lighting");

  // Equivalence, per environment.
  std::vector<std::string> envs;
  for (const json* i : ibls)
    if (i)
      for (const auto& e : (*i)["equivalence"])
        if (std::find(envs.begin(), envs.end(), e.value("environment", "")) == envs.end())
          envs.push_back(e.value("environment", ""));
  for (const auto& env : envs) {
    body_ << "<h3>Equivalence: " << escape(env) << "</h3>\n";
    for (const char* part : {"bake", "lookups"}) {
      std::vector<json> rows;
      for (const json* i : ibls) {
        json r = json::array();
        if (i)
          for (const auto& e : (*i)["equivalence"])
            if (e.value("environment", "") == env) {
              r = e[part];
              if (std::string(part) == "lookups")
                for (const auto& c : e["lookups_compensated"]) r.push_back(c);
            }
        rows.push_back(r);
      }
      std::vector<const json*> ptrs;
      for (const auto& r : rows) ptrs.push_back(&r);
      para(std::string(part) == "bake"
               ? "The bake, stage by stage, texel by texel (borders included) on the GPU's own "
                 "inputs:"
               : "The shading-time lookups of ibl/ibl.glsl over the sweep:");
      body_ << equivalenceTable(rowTable(ptrs), comparing());
    }
  }

  // The split-sum table.
  for (size_t k = 0; k < runs_.size(); ++k) {
    const auto& r = runs_[k];
    if (!r.validate || !r.validate->doc["images"].contains("dfg")) continue;
    const json& d = r.validate->doc["images"]["dfg"];
    body_ << "<h3>Split-sum table" << escape(comparing() ? " (" + runName(k) + ")" : "")
          << "</h3>\n";
    para(
        "A (red) and B (green) of f0 A + B, NoV along x (0 left), perceptual roughness along y "
        "(0 at the top), as the equivalence bake of " +
        d.value("environment", "") +
        " computed them; the error is |gpu - ref| / tolerance through the inferno colour map "
        "over log10 in [-4, 1] (yellow: at the tolerance).");
    const Image gpu = readImage(imagePath(*r.validate, d["gpu"]), {.channels = 3});
    const Image ref = readImage(imagePath(*r.validate, d["reference"]), {.channels = 3});
    const Image err = readImage(imagePath(*r.validate, d["error"]), {.channels = 1});
    const std::string n = "dfg_" + std::to_string(k);
    imageRow({{png(gpu, n + "_gpu"), "GPU"},
              {png(ref, n + "_reference"), "reference (double)"},
              {png(check::errorHeatMap(err), n + "_error"), "error / tolerance"}},
             true);
    body_ << "<table><tr><th>oracle</th><th>measured</th><th>verdict</th></tr>\n";
    for (const auto& o : dfgOracles(gpu))
      body_ << "<tr><td>" << escape(o["oracle"].get<std::string>()) << "</td><td>"
            << escape(format(o["value"].get<double>())) << "</td><td class=\""
            << (o["pass"].get<bool>() ? "pass\">holds" : "fail\">VIOLATED") << "</td></tr>\n";
    body_ << "</table>\n";
  }

  // The prefiltered levels, a strip per environment.
  for (size_t k = 0; k < runs_.size(); ++k) {
    const auto& r = runs_[k];
    if (!r.validate || !r.validate->doc["images"].contains("prefiltered")) continue;
    for (const auto& p : r.validate->doc["images"]["prefiltered"]) {
      const std::string env = p.value("environment", "");
      body_ << "<h3>Prefiltered levels: " << escape(env)
            << escape(comparing() ? " (" + runName(k) + ")" : "") << "</h3>\n";
      // Per-level equivalence error of this run.
      std::map<std::string, double> level_error;
      for (const auto& e : r.validate->doc["ibl"]["equivalence"])
        if (e.value("environment", "") == env)
          for (const auto& row : e["bake"])
            level_error[row.value("term", "")] = number(row, "max_error_over_tolerance");
      std::map<int, double> level_accuracy;
      for (const auto& a : r.validate->doc["ibl"]["accuracy"])
        if (a.value("environment", "") == env)
          for (const auto& l : a["prefiltered"])
            level_accuracy[l.value("level", -1)] = number(l["relative_error"], "rms");
      std::vector<std::pair<std::string, std::string>> strip;
      for (const auto& l : p["levels"]) {
        const int level = l.value("level", 0);
        std::string caption = "L" + std::to_string(level) + " · roughness " +
                              format(number(l, "roughness")) + " · " +
                              std::to_string(l.value("size", 0)) + "² · err/tol " +
                              format(level_error["prefiltered-L" + std::to_string(level)]);
        if (level_accuracy.count(level))
          caption += " · RMS vs truth " + format(level_accuracy[level]);
        strip.push_back({png(toneMapped(readImage(imagePath(*r.validate, l["image"]),
                                                  {.channels = 3, .require_nonnegative = false})),
                             "prefiltered_" + std::to_string(k) + "_" +
                                 std::to_string(&p - &r.validate->doc["images"]["prefiltered"][0]) +
                                 "_L" + std::to_string(level)),
                         caption});
      }
      body_ << "<div class=\"strip\">";
      imageRow(strip, true);
      body_ << "</div>\n";
    }
    para(
        "Each level as a horizontal cross (+Y above +Z; -X, +Z, +X, -Z; -Y below), Reinhard "
        "tone-mapped; err/tol: the level's equivalence error; RMS vs truth: the shipped bake's "
        "relative error against the exact integral of the image, where measured.",
        "note");
  }

  // Accuracy against ground truth.
  std::vector<const json*> acc;
  for (const json* i : ibls) acc.push_back(i ? &(*i)["accuracy_checks"] : nullptr);
  if (std::any_of(acc.begin(), acc.end(), [](const json* a) { return a != nullptr; })) {
    body_ << "<h3>Accuracy against ground truth</h3>\n";
    para(
        "Measurements of the real-time approximations against converged integrals, each with "
        "its regression threshold (ibl/accuracy_thresholds.json): not equivalence checks.");
    body_ << "<table><tr><th>measurement</th>";
    for (size_t k = 0; k < runs_.size(); ++k) body_ << "<th>value " << runName(k) << "</th>";
    body_ << "<th>threshold</th><th>verdict</th>" << (comparing() ? "<th>change</th>" : "")
          << "</tr>\n";
    std::vector<std::string> names;
    for (const json* a : acc)
      if (a)
        for (const auto& c : *a)
          if (std::find(names.begin(), names.end(), c.value("name", "")) == names.end())
            names.push_back(c.value("name", ""));
    for (const auto& name : names) {
      body_ << "<tr><td>" << escape(name) << "</td>";
      std::vector<double> values;
      double threshold = NAN;
      bool pass = false;
      for (const json* a : acc) {
        double value = NAN;
        if (a)
          for (const auto& c : *a)
            if (c.value("name", "") == name) {
              value = number(c, "value");
              threshold = number(c, "threshold");
              pass = c.value("pass", false);
            }
        values.push_back(value);
        body_ << "<td>" << escape(format(value)) << "</td>";
      }
      body_ << "<td>" << escape(format(threshold)) << "</td><td class=\""
            << (pass ? "pass\">pass" : "fail\">FAIL") << "</td>";
      if (comparing())
        body_ << "<td>" << escape(html::percent(values[1] / values[0] - 1.0)) << "</td>";
      body_ << "</tr>\n";
    }
    body_ << "</table>\n";
  }

  // The split sum itself, as a heat map over (NoV, roughness) per environment.
  for (size_t k = 0; k < runs_.size(); ++k) {
    if (!ibls[k]) continue;
    const json& split = (*ibls[k])["split_sum"];
    std::map<std::string, std::map<std::pair<double, double>, double>> grid;
    std::set<double> rough, nov;
    for (const auto& e : split) {
      const double r = number(e, "roughness"), n = number(e, "NoV"),
                   err = number(e, "relative_error");
      double& cell = grid[e.value("environment", "")][{r, n}];
      if (std::abs(err) > std::abs(cell)) cell = err;
      rough.insert(r);
      nov.insert(n);
    }
    for (const auto& [env, cells] : grid) {
      json z = json::array();
      for (double r : rough) {
        json row = json::array();
        for (double n : nov) {
          const auto it = cells.find({r, n});
          row.push_back(it == cells.end() ? json(nullptr) : json(it->second));
        }
        z.push_back(row);
      }
      figure(plot({{"kind", "heatmap"},
                   {"title", "Split-sum relative error, " + env +
                                 (comparing() ? " (" + runName(k) + ")" : "")},
                   {"xlabel", "NoV"},
                   {"ylabel", "perceptual roughness"},
                   {"zlabel", "(split - truth) / truth"},
                   {"x", std::vector<double>(nov.begin(), nov.end())},
                   {"y", std::vector<double>(rough.begin(), rough.end())},
                   {"z", z},
                   {"annotate", true},
                   {"format", "{:+.2f}"},
                   {"diverging", true},
                   {"size", {6.4, 4.2}}},
                  "split_sum_" + std::to_string(k) + "_" +
                      std::to_string(std::distance(grid.begin(), grid.find(env)))),
             "The split-sum approximation prefiltered(R) (A + B) against the full integral of a "
             "white metal's specular lobe over " +
                 env +
                 ", both in double: the signed relative error of largest magnitude over the "
                 "normals measured, per (NoV, roughness) cell");
    }
  }

  // Results of pbrcheck bake: its table and levels as written, and its stage timings.
  for (size_t k = 0; k < runs_.size(); ++k) {
    const auto& r = runs_[k];
    if (!r.bake) continue;
    const json& b = r.bake->doc;
    const fs::path dir = r.bake->file.parent_path();
    body_ << "<h3>Bake of " << escape(b.value("source", ""))
          << escape(comparing() ? " (" + runName(k) + ")" : "") << "</h3>\n";
    std::vector<std::pair<std::string, std::string>> strip;
    const std::string n = "bake_" + std::to_string(k);
    if (fs::exists(dir / "dfg.exr")) {
      const Image lut = readImage(dir / "dfg.exr", {.channels = 3});
      strip.push_back({png(lut, n + "_dfg"), "split-sum table (A red, B green)"});
    }
    const json& levels = b["params"]["level_roughness"];
    for (size_t l = 0; l < levels.size(); ++l) {
      const fs::path f = dir / ("prefiltered_" + std::to_string(l) + ".exr");
      if (!fs::exists(f)) continue;
      strip.push_back({png(toneMapped(stackedToCross(readImage(f, {.channels = 3}))),
                           n + "_L" + std::to_string(l)),
                       "level " + std::to_string(l) + ", roughness " + format(number(levels[l]))});
    }
    body_ << "<div class=\"strip\">";
    imageRow(strip, true);
    body_ << "</div>\n<table><tr><th>stage</th><th>GPU time (ms)</th></tr>\n";
    for (const auto& [stage, ms] : b["timing_ms"].items())
      body_ << "<tr><td>" << escape(stage) << "</td><td>" << escape(format(number(ms)))
            << "</td></tr>\n";
    body_ << "</table>\n";
  }

  // The white furnace.
  json series = json::array();
  for (size_t k = 0; k < runs_.size(); ++k) {
    if (!ibls[k]) continue;
    std::map<double, std::vector<const json*>> by_nov;
    for (const auto& e : (*ibls[k])["furnace"]) by_nov[number(e, "NoV")].push_back(&e);
    if (by_nov.empty()) continue;
    std::vector<double> picks = {by_nov.begin()->first,
                                 std::next(by_nov.begin(), by_nov.size() / 2)->first,
                                 by_nov.rbegin()->first};
    picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
    const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
    for (size_t pick = 0; pick < picks.size(); ++pick) {
      const double n = picks[pick];
      for (const auto& [key, label, style] :
           std::vector<std::tuple<const char*, const char*, const char*>>{
               {"albedo", "E(mu) quadrature", ":"},
               {"gpu_single_scatter", "GPU, single scattering", "-"},
               {"gpu_compensated", "GPU, energy compensation", "--"}}) {
        if (k == 1 && std::string(key) == "albedo") continue;
        json x = json::array(), y = json::array();
        for (const json* e : by_nov[n]) {
          x.push_back(number(*e, "roughness"));
          y.push_back(number(*e, key));
        }
        series.push_back({{"label", std::string(label) + ", NoV " + format(n) +
                                        (comparing() ? " (" + runName(k) + ")" : "")},
                          {"x", x},
                          {"y", y},
                          {"style", style},
                          {"color", colours[pick]},
                          {"marker", k == 0 ? "o" : "x"}});
      }
    }
  }
  if (!series.empty())
    figure(plot({{"kind", "lines"},
                 {"title", "White furnace: a white metal in a uniform white environment"},
                 {"xlabel", "perceptual roughness"},
                 {"ylabel", "reflected radiance (1 = energy conserved)"},
                 {"legend_columns", 2},
                 {"size", {6.4, 4.4}},
                 {"series", series}},
                "furnace"),
           "The energy a white metal reflects: single-scattering GGX loses energy as roughness "
           "grows (E(mu) < 1); the multiscatter compensation 1 + f0 (1 / (A + B) - 1) restores "
           "it to 1");
  endSection();
}

// --- Mutants --------------------------------------------------------------------------------

void Report::mutants() {
  struct Stage {
    const char* name;
    std::vector<const json*> lists;  // per run
  };
  std::vector<Stage> stages = {{"BRDF", {}}, {"IBL", {}}, {"frame", {}}};
  bool any = false;
  for (const auto& r : runs_) {
    const json* v = r.validate ? &r.validate->doc : nullptr;
    auto at = [&](std::initializer_list<const char*> path) -> const json* {
      const json* j = v;
      for (const char* key : path) {
        if (!j || !j->is_object() || !j->contains(key)) return nullptr;
        j = &(*j)[key];
      }
      return j;
    };
    stages[0].lists.push_back(at({"mutants", "list"}));
    stages[1].lists.push_back(at({"ibl", "mutants", "list"}));
    stages[2].lists.push_back(at({"frame", "mutants", "list"}));
    for (auto& s : stages) any = any || s.lists.back();
  }
  if (!any) return;
  section("mutants", "Mutants: the checks catch seeded shader bugs");
  para(
      "Each mutant is a real shader bug seeded into the production GLSL (brdf/mutants.json, "
      "ibl/mutants.json, render/mutants.json); a mutant is caught when a check fails on it. "
      "err/tol is its largest error over the tolerance: how far past the tolerance it is caught.");
  body_ << "<table><tr><th>stage</th><th>mutant</th><th>the bug</th>";
  for (size_t k = 0; k < runs_.size(); ++k)
    body_ << "<th>verdict " << runName(k) << "</th><th>caught by " << runName(k)
          << "</th><th>err/tol " << runName(k) << "</th>";
  body_ << "</tr>\n";
  for (const auto& s : stages) {
    std::vector<std::string> ids;
    std::map<std::string, std::string> what;
    for (const json* l : s.lists)
      if (l)
        for (const auto& m : *l) {
          const std::string id = m.value("id", "");
          if (!what.count(id)) ids.push_back(id);
          what[id] = m.value("file", "") + ": " + m.value("description", "");
        }
    for (const auto& id : ids) {
      body_ << "<tr><td>" << s.name << "</td><td>" << escape(id) << "</td><td>" << escape(what[id])
            << "</td>";
      for (const json* l : s.lists) {
        const json* m = nullptr;
        if (l)
          for (const auto& e : *l)
            if (e.value("id", "") == id) m = &e;
        if (!m) {
          body_ << "<td colspan=\"3\">not run</td>";
          continue;
        }
        std::string by;
        for (const auto& t : (*m)["caught_by"])
          by += (by.empty() ? "" : ", ") + t.get<std::string>();
        const bool caught = m->value("caught", false);
        body_ << "<td class=\"" << (caught ? "pass\">caught" : "fail\">SURVIVED") << "</td><td>"
              << escape(by) << "</td><td>" << escape(format(number(*m, "max_error_over_tolerance")))
              << "</td>";
      }
      body_ << "</tr>\n";
    }
  }
  body_ << "</table>\n";
  endSection();
}

// --- Frames ---------------------------------------------------------------------------------

void Report::frames() {
  bool any = false;
  for (const auto& r : runs_)
    any = any || (r.validate && r.validate->doc["images"].contains("frame")) || r.render;
  if (!any) return;
  section("frames", "Frames");
  std::vector<std::string> gpu_frames;  // per run, for the A/B comparison
  for (size_t k = 0; k < runs_.size(); ++k) {
    const auto& r = runs_[k];
    const std::string suffix = comparing() ? " (" + runName(k) + ")" : "";
    if (r.validate && r.validate->doc["images"].contains("frame")) {
      const json& f = r.validate->doc["images"]["frame"];
      const json& fv = r.validate->doc["frame"];
      body_ << "<h3>Pixel check of the validation frame" << escape(suffix) << "</h3>\n";
      para("The built-in scene with every map at " + std::to_string(fv.value("width", 0)) + " x " +
           std::to_string(fv.value("height", 0)) +
           ", every pixel recomputed by the reference from the GPU's per-pixel inputs. The error "
           "image is the largest |gpu - ref| / tolerance of the pixel over every stage, through "
           "the inferno colour map over log10 in [-4, 1].");
      const std::string n = "frame_" + std::to_string(k);
      const std::string gpu = copyPng(imagePath(*r.validate, f["gpu"]), n + "_gpu");
      const std::string ref = copyPng(imagePath(*r.validate, f["reference"]), n + "_reference");
      const std::string err =
          png(check::errorHeatMap(readImage(imagePath(*r.validate, f["error"]), {.channels = 1})),
              n + "_error");
      imageRow({{gpu, "GPU"}, {ref, "reference (double)"}, {err, "error / tolerance"}}, true);
      swipe(gpu, ref, "GPU", "reference");
      std::vector<const json*> rows = {&fv["check"]["rows"]};
      body_ << equivalenceTable(rowTable(rows), false);
      gpu_frames.push_back(gpu);
    }
    if (r.render) {
      const fs::path dir = r.render->file.parent_path();
      body_ << "<h3>Rendered frame" << escape(suffix) << "</h3>\n";
      std::vector<std::pair<std::string, std::string>> row;
      const std::string n = "render_" + std::to_string(k);
      if (fs::exists(dir / "frame.png"))
        row.push_back({copyPng(dir / "frame.png", n), "frame.png"});
      if (r.render_check && fs::exists(dir / "error.png"))
        row.push_back(
            {copyPng(dir / "error.png", n + "_error"), "render --check: error / tolerance"});
      imageRow(row, false);
      const json& doc = r.render->doc;
      para(std::to_string(doc.value("triangles", 0LL)) + " triangles; frame " +
           format(number(doc["timing_ms"], "frame")) + " ms on the GPU.");
      if (r.render_check) {
        std::vector<const json*> rows = {&r.render_check->doc["rows"]};
        body_ << equivalenceTable(rowTable(rows), false);
      }
    }
  }
  if (comparing() && gpu_frames.size() == 2) {
    body_ << "<h3>A against B</h3>\n";
    const auto& a = runs_[0].validate->doc["images"]["frame"];
    const auto& b = runs_[1].validate->doc["images"]["frame"];
    const Image ia = readImage(imagePath(*runs_[0].validate, a["gpu"]), {.channels = 3});
    const Image ib = readImage(imagePath(*runs_[1].validate, b["gpu"]), {.channels = 3});
    if (ia.width == ib.width && ia.height == ib.height) {
      swipe(gpu_frames[0], gpu_frames[1], "A", "B");
      imageRow({{png(differenceHeatMap(ia, ib), "frame_difference"),
                 "|A - B| (display values), magma over log10 in [-6, 0]"}},
               true);
    } else {
      para("The two runs' frames differ in size; no pixel comparison.");
    }
  }
  endSection();
}

// --- Frame cost -----------------------------------------------------------------------------

struct Matrix {
  // Frame/MAPS/rR/WxH medians in ms, and the other benchmarks by name.
  std::map<std::tuple<std::string, std::string, std::string>, double> cells;
  std::map<std::string, double> other;
  std::map<std::string, bench::BenchmarkRuns> runs;
};

Matrix matrixOf(const ResultFile& f) {
  Matrix m;
  m.runs = bench::parseBenchmarkJson(f.doc.dump(), f.file.string());
  static const std::regex kCell(R"(Frame/([a-z]+)/r([0-9.]+)/([0-9]+x[0-9]+)(/manual_time)?)");
  for (const auto& [name, r] : m.runs) {
    const double ms = bench::median(r.real_ns) / 1e6;
    std::smatch s;
    if (std::regex_match(name, s, kCell))
      m.cells[{s[1], s[2], s[3]}] = ms;
    else
      m.other[std::regex_replace(name, std::regex("/manual_time$"), "")] = ms;
  }
  return m;
}

double pixelsOf(const std::string& wxh) {
  const auto x = wxh.find('x');
  return std::stod(wxh.substr(0, x)) * std::stod(wxh.substr(x + 1));
}

void Report::bench() {
  std::vector<std::optional<Matrix>> m;
  for (const auto& r : runs_)
    m.push_back(r.bench ? std::optional(matrixOf(*r.bench)) : std::nullopt);
  if (std::none_of(m.begin(), m.end(), [](const auto& x) { return x.has_value(); })) return;
  section("bench", "Frame cost");
  for (size_t k = 0; k < runs_.size(); ++k)
    if (runs_[k].bench) {
      const json& c = runs_[k].bench->doc["context"];
      para((comparing() ? runName(k) + ": " : "") +
           "median wall time of a frame after glFinish over " + "the repetitions; " +
           c.value("gl_renderer", "") + ", " + std::to_string(c.value("num_cpus", 0)) +
           " CPUs, LP_NUM_THREADS " + c.value("LP_NUM_THREADS", "") + ", bake " +
           c.value("bake_size", "") + ", " + c.value("date", "") + ".");
    }

  // Cost of each map relative to none: the geometric mean of the ratio over (roughness,
  // resolution) cells present in both.
  std::vector<std::string> maps;
  json bar_series = json::array();
  json ratio_rows = json::array();
  for (size_t k = 0; k < m.size(); ++k) {
    if (!m[k]) continue;
    std::map<std::string, std::pair<double, int>> logs;
    std::vector<std::string> order;
    for (const auto& [key, ms] : m[k]->cells) {
      const auto& [map, r, res] = key;
      const auto none = m[k]->cells.find({"none", r, res});
      if (none == m[k]->cells.end()) continue;
      if (!logs.count(map)) order.push_back(map);
      logs[map].first += std::log(ms / none->second);
      logs[map].second += 1;
    }
    json y = json::array();
    if (maps.empty()) {
      // The matrix's own order of map cases.
      for (const char* name : {"none", "albedo", "normal", "roughness", "metalness", "ao",
                               "emissive", "opacity", "displacement", "all"})
        if (logs.count(name)) maps.push_back(name);
    }
    for (const auto& map : maps)
      y.push_back(logs.count(map) ? json(std::exp(logs[map].first / logs[map].second))
                                  : json(nullptr));
    bar_series.push_back({{"label", comparing() ? runName(k) : "ratio to no maps"}, {"y", y}});
    ratio_rows.push_back(y);
  }
  if (!maps.empty()) {
    body_ << "<div class=\"row\">";
    figure(plot({{"kind", "bars"},
                 {"title", "Frame cost of each map, relative to no maps"},
                 {"ylabel", "time / time without maps"},
                 {"categories", maps},
                 {"hline", {{"y", 1.0}, {"label", "no maps"}}},
                 {"series", bar_series}},
                "map_cost"),
           "The geometric mean over roughness and resolution of each map's frame time over the "
           "time without maps");
    // Cost against resolution: none and all at roughness 0.5.
    json series = json::array();
    for (size_t k = 0; k < m.size(); ++k) {
      if (!m[k]) continue;
      for (const char* map : {"none", "all"}) {
        json x = json::array(), y = json::array();
        for (const auto& [key, ms] : m[k]->cells)
          if (std::get<0>(key) == map && std::get<1>(key) == "0.50") {
            x.push_back(pixelsOf(std::get<2>(key)) / 1e6);
            y.push_back(ms);
          }
        if (!x.empty())
          series.push_back(
              {{"label", std::string(map == std::string("all") ? "every map" : "no maps") +
                             (comparing() ? " (" + runName(k) + ")" : "")},
               {"x", x},
               {"y", y},
               {"style", k == 0 ? "-" : "--"}});
      }
    }
    figure(plot({{"kind", "lines"},
                 {"title", "Frame cost against resolution (roughness 0.5)"},
                 {"xlabel", "megapixels"},
                 {"ylabel", "ms per frame"},
                 {"series", series}},
                "resolution_cost"),
           "Median frame time against the number of pixels");
    body_ << "</div>\n";
    // Cost against pixels, every map at roughness 0.5.
    body_ << "<table><tr><th>every map, roughness 0.5</th>";
    for (size_t k = 0; k < m.size(); ++k)
      if (m[k])
        body_ << "<th>ms" << (comparing() ? " " + runName(k) : "") << "</th><th>Mpix/s"
              << (comparing() ? " " + runName(k) : "") << "</th>";
    body_ << "</tr>\n";
    for (const char* res : {"640x360", "1280x720", "1920x1080"}) {
      body_ << "<tr><td>" << res << "</td>";
      for (const auto& x : m) {
        if (!x) continue;
        const auto it = x->cells.find({"all", "0.50", res});
        const double ms = it == x->cells.end() ? NAN : it->second;
        body_ << "<td>" << escape(format(ms)) << "</td><td>"
              << escape(format(pixelsOf(res) / 1e3 / ms)) << "</td>";
      }
      body_ << "</tr>\n";
    }
    body_ << "</table>\n<table><tr><th>maps</th>";
    for (size_t k = 0; k < ratio_rows.size(); ++k)
      body_ << "<th>ratio to none" << (comparing() ? " " + runName(k) : "") << "</th>";
    body_ << "</tr>\n";
    for (size_t i = 0; i < maps.size(); ++i) {
      body_ << "<tr><td>" << escape(maps[i]) << "</td>";
      for (const auto& row : ratio_rows)
        body_ << "<td>" << escape(format(number(row[i]))) << "</td>";
      body_ << "</tr>\n";
    }
    body_ << "</table>\n";
  }

  // The deltas from A to B, Google Benchmark's compare.py colours (red above +5%, cyan below
  // -7%), the verdict by pbrcheck's rule (Mann-Whitney U at 0.05 and a 5% change).
  if (comparing() && m[0] && m[1]) {
    body_ << "<h3>B against A</h3>\n";
    const auto deltas = bench::compareRuns(m[0]->runs, m[1]->runs);
    int regressions = 0;
    for (const auto& d : deltas) regressions += d.regression ? 1 : 0;
    para(std::to_string(deltas.size()) + " benchmarks, " + std::to_string(regressions) +
         " regressed (two-sided Mann-Whitney U at alpha 0.05 and a change of the median beyond "
         "5%). Colours as Google Benchmark's compare.py: red slower by more than 5%, cyan faster "
         "by more than 7%.");
    body_ << "<table class=\"deltas\"><tr><th>benchmark</th><th>A (ms)</th><th>B (ms)</th>"
             "<th>change</th><th>p-value</th><th>verdict</th></tr>\n";
    for (const auto& d : deltas) {
      const char* cls = d.missing                   ? ""
                        : d.relative_change > 0.05  ? "slower"
                        : d.relative_change < -0.07 ? "faster"
                                                    : "";
      const std::string verdict = d.missing       ? "missing"
                                  : d.regression  ? "REGRESSION"
                                  : d.improvement ? "improvement"
                                  : d.too_few     ? "too few repetitions"
                                                  : "";
      body_ << "<tr class=\"" << cls << "\"><td>" << escape(d.name) << "</td><td>"
            << escape(format(d.baseline_median_ns / 1e6)) << "</td><td>"
            << escape(format(d.current_median_ns / 1e6)) << "</td><td>"
            << escape(d.missing ? "" : html::percent(d.relative_change)) << "</td><td>"
            << escape(d.missing ? "" : format(d.p_value)) << "</td><td>" << escape(verdict)
            << "</td></tr>\n";
    }
    body_ << "</table>\n";
  }

  // Every benchmark.
  body_ << "<details><summary>Every benchmark (median ms)</summary><table><tr><th>benchmark</th>";
  for (size_t k = 0; k < runs_.size(); ++k)
    body_ << "<th>" << (comparing() ? runName(k) : "ms") << "</th>";
  body_ << "</tr>\n";
  std::set<std::string> names;
  for (const auto& x : m)
    if (x)
      for (const auto& [name, r] : x->runs) names.insert(name);
  for (const auto& name : names) {
    body_ << "<tr><td>" << escape(name) << "</td>";
    for (const auto& x : m) {
      const auto it = x ? x->runs.find(name) : decltype(x->runs.end()){};
      body_ << "<td>"
            << escape(x && it != x->runs.end() ? format(bench::median(it->second.real_ns) / 1e6)
                                               : "-")
            << "</td>";
    }
    body_ << "</tr>\n";
  }
  body_ << "</table></details>\n";
  endSection();
}

// --- How to reproduce -------------------------------------------------------------------------

void Report::reproduce() {
  section("reproduce", "How to reproduce");
  for (size_t k = 0; k < runs_.size(); ++k) {
    const auto& r = runs_[k];
    body_ << "<h3>" << escape((comparing() ? runName(k) + ": " : "") + r.label) << "</h3>\n<ul>\n";
    for (const auto* f : {&r.validate, &r.render, &r.bake, &r.bench}) {
      if (!*f) continue;
      const json& d = (*f)->doc;
      std::string command = d.value("command", "");
      if (command.empty() && d.contains("context")) command = d["context"].value("command", "");
      body_ << "<li><code>" << escape((*f)->file.string()) << "</code>"
            << (command.empty() ? "" : ": <code>" + escape(command) + "</code>") << "</li>\n";
    }
    body_ << "</ul>\n";
    if (r.validate) {
      const json& v = r.validate->doc;
      json params{{"brdf", v.value("brdf", "")}, {"model", v["model"]}, {"sweep", v["sweep"]}};
      if (v.contains("ibl")) {
        params["ibl_equivalence_bake"] = v["ibl"]["equivalence_bake"];
        params["ibl_accuracy_bake"] = v["ibl"]["accuracy_bake"];
      }
      body_ << "<details><summary>Parameters of the validation</summary><pre>"
            << escape(params.dump(2)) << "</pre></details>\n";
    }
    if (r.render)
      body_ << "<details><summary>The rendered scene</summary><pre>"
            << escape(r.render->doc["scene"].dump(2)) << "</pre></details>\n";
  }
  endSection();
}

// --- The page ---------------------------------------------------------------------------------

// Debian's python3 (where python3-matplotlib installs) before whatever python3 is first on the
// PATH (a pyenv or a virtual environment may lack matplotlib); PBRCHECK_PYTHON overrides both.
std::string pythonCommand() {
  if (const char* p = std::getenv("PBRCHECK_PYTHON"); p && *p) return p;
  std::error_code ec;
  if (fs::exists("/usr/bin/python3", ec)) return "/usr/bin/python3";
  return "python3";
}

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
p.verdict { font-size: 16px; font-weight: bold; } p.verdict.pass { color: #16743a; } p.verdict.fail { color: #b3261e; }
p.note { color: #5b6270; font-size: 12px; }
tr.slower td { color: #b3261e; } tr.faster td { color: #0b7285; }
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

ReportOutcome Report::write() {
  summary();
  brdf();
  ibl();
  mutants();
  frames();
  bench();
  reproduce();

  // The plots, drawn by matplotlib.
  writeFileAtomic(dir_ / "plots" / "plots.json", json{{"plots", plots_}}.dump(1) + "\n");
  const fs::path log = dir_ / "plots" / "plots.log";
  auto quote = [](const fs::path& p) {
    std::string q = "'";
    for (char c : p.string()) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string command = pythonCommand() + " " + quote(plotsScript()) + " " +
                              quote(dir_ / "plots" / "plots.json") + " " + quote(dir_) + " 2> " +
                              quote(log);
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::string why;
    try {
      why = readTextFile(log);
    } catch (const InputError&) {
    }
    if (why.find("No module named 'matplotlib'") != std::string::npos || status == 127 * 256)
      throw InputError("report: the plots need python3 with matplotlib (" + pythonCommand() +
                       " has none: apt-get install python3-matplotlib, which ./setup.sh does, or "
                       "set PBRCHECK_PYTHON)");
    throw InputError("report: " + plotsScript().string() + " failed: " + why);
  }
  fs::remove(log);

  std::string title = "pbrcheck report";
  std::string subtitle = runs_.size() == 2
                             ? "A: " + runs_[0].label + "  against  B: " + runs_[1].label
                             : runs_[0].label;
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << escape(title) << "</title>\n<style>" << kStyle
       << "</style>\n</head>\n<body>\n<header><h1>" << escape(title) << "</h1><p>"
       << escape(subtitle) << "</p></header>\n<nav>" << nav_.str() << "</nav>\n<main>\n"
       << body_.str() << "</main>\n<script>" << kScript << "</script>\n</body>\n</html>\n";
  writeFileAtomic(dir_ / "index.html", page.str());
  return {dir_ / "index.html", checks_, failed_, changed_};
}

}  // namespace

fs::path plotsScript() { return gpu::shaderRoot() / "reports" / "plots.py"; }

ReportOutcome writeReport(const std::vector<ResultSet>& runs, const fs::path& dir_in) {
  if (runs.empty() || runs.size() > 2)
    throw InputError("report: give one result set, or two to compare (A, then B)");
  const fs::path dir = fs::absolute(dir_in).lexically_normal();
  std::error_code ec;
  if (!fs::is_directory(dir.parent_path(), ec))
    throw InputError(dir_in.string() + ": cannot write the report: folder " +
                     dir.parent_path().string() + " does not exist");
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw InputError(dir_in.string() + ": exists and is not a folder; not overwritten");
    if (!fs::is_empty(dir, ec) && !fs::exists(dir / "index.html", ec))
      throw InputError(dir_in.string() +
                       ": exists and is not a pbrcheck report (no index.html); not overwritten");
  }
  if (!fs::is_regular_file(plotsScript(), ec))
    throw InputError(plotsScript().string() +
                     ": pbrcheck's plot script is missing (set PBRCHECK_SHADER_DIR to the source "
                     "tree)");
  // Built beside its destination, renamed into place complete.
  const std::string pid = std::to_string(::getpid());
  const fs::path temp = dir.parent_path() / ("." + dir.filename().string() + ".tmp-" + pid);
  const fs::path old = dir.parent_path() / ("." + dir.filename().string() + ".old-" + pid);
  fs::remove_all(temp, ec);
  struct Cleanup {
    fs::path path;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(path, e);
    }
  } cleanup{temp};
  ReportOutcome outcome;
  {
    Report report(runs, temp);
    outcome = report.write();
  }
  if (fs::exists(dir, ec)) fs::rename(dir, old);
  fs::rename(temp, dir);
  fs::remove_all(old, ec);
  outcome.index = dir / "index.html";
  return outcome;
}

}  // namespace pbrcheck::reports
