// Frame cost: each map's cost relative to no maps, cost against resolution, every benchmark's
// median; with two sets, both medians side by side (the verdict on a change is bench --baseline's).
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "bench/compare.h"
#include "bench/frame_figures.h"
#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {
namespace {

using html::format;

struct Matrix {
  // Frame/MAPS/rR/WxH medians in ms.
  std::map<std::tuple<std::string, std::string, std::string>, double> cells;
  const std::map<std::string, bench::BenchmarkRuns>* runs = nullptr;
};

Matrix matrixOf(const BenchFile& f) {
  Matrix m;
  m.runs = &f.runs;
  static const std::regex kCell(R"(Frame/([a-z]+)/r([0-9.]+)/([0-9]+x[0-9]+)(/manual_time)?)");
  for (const auto& [name, r] : f.runs) {
    std::smatch s;
    if (std::regex_match(name, s, kCell))
      m.cells[{s[1], s[2], s[3]}] = bench::median(r.real_ns) / 1e6;
  }
  return m;
}

double pixelsOf(const std::string& wxh) {
  const auto x = wxh.find('x');
  return std::stod(wxh.substr(0, x)) * std::stod(wxh.substr(x + 1));
}

// Each map's frame time over the time without maps: the geometric mean of the ratio over the
// (roughness, resolution) cells measured with both, with its bootstrap interval
// (bench/frame_figures.h, as the terminal summary gives it).
std::map<std::string, bench::RatioFigure> mapRatios(const Matrix& m) {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> cells;
  for (const auto& [key, ms] : m.cells) {
    const auto& [map, r, res] = key;
    if (m.cells.count({"none", r, res}))
      cells[map].push_back({"Frame/" + map + "/r" + r + "/" + res, "Frame/none/r" + r + "/" + res});
  }
  std::map<std::string, bench::RatioFigure> out;
  for (const auto& [map, c] : cells) out[map] = bench::geometricMeanRatio(*m.runs, c);
  return out;
}

void mapCost(Page& page, const Runs& runs, const std::vector<std::optional<Matrix>>& m) {
  std::vector<std::map<std::string, bench::RatioFigure>> ratios;
  for (const auto& x : m)
    ratios.push_back(x ? mapRatios(*x) : std::map<std::string, bench::RatioFigure>{});
  std::vector<std::string> maps;  // the matrix's own order of map cases
  for (const char* name : {"none", "albedo", "normal", "roughness", "metalness", "ao", "emissive",
                           "opacity", "displacement", "all"})
    if (std::any_of(ratios.begin(), ratios.end(), [&](const auto& r) { return r.count(name); }))
      maps.push_back(name);
  if (maps.empty()) return;
  nlohmann::json bars = nlohmann::json::array();
  HtmlTable t;
  t.head = {"maps"};
  for (size_t k = 0; k < m.size(); ++k) {
    if (!m[k]) continue;
    nlohmann::json y = nlohmann::json::array();
    for (const auto& map : maps)
      y.push_back(ratios[k].count(map) ? nlohmann::json(ratios[k][map].estimate)
                                       : nlohmann::json(nullptr));
    bars.push_back({{"label", runs.comparing() ? runs.name(k) : "ratio to no maps"}, {"y", y}});
    t.head.push_back(runs.label("ratio to none", k));
  }
  for (const auto& map : maps) {
    std::vector<HtmlTable::Cell> row = {{map, ""}};
    for (size_t k = 0; k < m.size(); ++k)
      if (m[k])
        row.push_back({ratios[k].count(map) ? bench::describeRatio(ratios[k][map]) : "-", ""});
    t.add(row);
  }
  page.figure(page.plot({{"kind", "bars"},
                         {"title", "Frame cost of each map, relative to no maps"},
                         {"ylabel", "time / time without maps"},
                         {"categories", maps},
                         {"hline", {{"y", 1.0}, {"label", "no maps"}}},
                         {"series", bars}},
                        "map_cost"),
              "The geometric mean over roughness and resolution of each map's frame time over the "
              "time without maps; the table gives each with its 95% bootstrap interval");
  page.table(t);
}

void resolutionCost(Page& page, const Runs& runs, const std::vector<std::optional<Matrix>>& m) {
  nlohmann::json series = nlohmann::json::array(), bands = nlohmann::json::array();
  HtmlTable t;
  t.head = {"every map, roughness 0.5"};
  for (size_t k = 0; k < m.size(); ++k) {
    if (!m[k]) continue;
    t.head.push_back(runs.label("ms", k));
    t.head.push_back(runs.label("Mpix/s", k));
    for (const char* map : {"none", "all"}) {
      nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
      nlohmann::json low = nlohmann::json::array(), high = nlohmann::json::array();
      for (const auto& [key, ms] : m[k]->cells)
        if (std::get<0>(key) == map && std::get<1>(key) == "0.50") {
          x.push_back(pixelsOf(std::get<2>(key)) / 1e6);
          y.push_back(ms);
          const bench::MedianInterval i = bench::frameMs(
              *m[k]->runs, "Frame/" + std::get<0>(key) + "/r0.50/" + std::get<2>(key));
          low.push_back(i.bounded() ? i.low : ms);
          high.push_back(i.bounded() ? i.high : ms);
        }
      if (!x.empty())
        bands.push_back({{"label", "95% interval"}, {"x", x}, {"low", low}, {"high", high}});
      if (!x.empty())
        series.push_back(
            {{"label",
              std::string(map == std::string("all") ? "every map" : "no maps") + runs.suffix(k)},
             {"x", x},
             {"y", y},
             {"style", k == 0 ? "-" : "--"}});
    }
  }
  if (series.empty()) return;
  page.figure(page.plot({{"kind", "lines"},
                         {"title", "Frame cost against resolution (roughness 0.5)"},
                         {"xlabel", "megapixels"},
                         {"ylabel", "ms per frame"},
                         {"series", series},
                         {"bands", bands}},
                        "resolution_cost"),
              "Median frame time against the number of pixels, shaded over its 95% interval");
  for (const char* res : {"640x360", "1280x720", "1920x1080"}) {
    std::vector<HtmlTable::Cell> row = {{res, ""}};
    for (const auto& x : m) {
      if (!x) continue;
      const bench::MedianInterval cost =
          bench::frameMs(*x->runs, std::string("Frame/all/r0.50/") + res);
      const double ms = cost.median;
      row.push_back({std::isfinite(ms) ? bench::describeMs(cost) : "-", ""});
      row.push_back({format(pixelsOf(res) / 1e3 / ms), ""});
    }
    t.add(row);
  }
  page.table(t);
}

// The medians of A and B side by side. Whether a change is a regression is a verdict, and the
// report makes none: pbrcheck bench --baseline decides (bench/compare.h).
void deltas(Page& page, const Matrix& a, const Matrix& b) {
  page.heading("B against A");
  page.para(
      "The median frame time of each benchmark in both runs and their ratio. Whether a change is "
      "a regression is for pbrcheck bench to decide: run it with --baseline A's JSON (a "
      "Mann-Whitney U test over the repetitions and a minimum change); this report computes no "
      "verdict.");
  HtmlTable t;
  t.cls = "deltas";
  t.head = {"benchmark", "A (ms)", "B (ms)", "B / A"};
  std::set<std::string> names;
  for (const auto* m : {&a, &b})
    for (const auto& [name, r] : *m->runs) names.insert(name);
  for (const auto& name : names) {
    const auto ia = a.runs->find(name), ib = b.runs->find(name);
    const double ma = ia == a.runs->end() ? NAN : bench::median(ia->second.real_ns) / 1e6;
    const double mb = ib == b.runs->end() ? NAN : bench::median(ib->second.real_ns) / 1e6;
    t.add({{name, ""}, {format(ma), ""}, {format(mb), ""}, {format(mb / ma), ""}});
  }
  page.table(t);
}

void everyBenchmark(Page& page, const Runs& runs, const std::vector<std::optional<Matrix>>& m) {
  page.beginDetails("Every benchmark (median ms)");
  HtmlTable t;
  t.head = {"benchmark"};
  for (size_t k = 0; k < runs.sets.size(); ++k)
    t.head.push_back(runs.comparing() ? runs.name(k) : "ms");
  std::set<std::string> names;
  for (const auto& x : m)
    if (x)
      for (const auto& [name, r] : *x->runs) names.insert(name);
  for (const auto& name : names) {
    std::vector<HtmlTable::Cell> row = {{name, ""}};
    for (const auto& x : m) {
      const auto it = x ? x->runs->find(name) : decltype(x->runs->end()){};
      row.push_back(
          {x && it != x->runs->end() ? format(bench::median(it->second.real_ns) / 1e6) : "-", ""});
    }
    t.add(row);
  }
  page.table(t);
  page.endDetails();
}

}  // namespace

void benchSection(Page& page, const Runs& runs) {
  std::vector<std::optional<Matrix>> m;
  for (const auto& s : runs.sets)
    m.push_back(s.bench ? std::optional(matrixOf(*s.bench)) : std::nullopt);
  if (std::none_of(m.begin(), m.end(), [](const auto& x) { return x.has_value(); })) return;
  page.section("bench", "Frame cost");
  for (size_t k = 0; k < runs.sets.size(); ++k)
    if (const auto& b = runs.sets[k].bench) {
      auto get = [&](const char* key) {
        const auto it = b->context.find(key);
        return it == b->context.end() ? std::string() : it->second;
      };
      page.para((runs.comparing() ? runs.name(k) + ": " : "") +
                "median wall time of a frame after glFinish over the repetitions; " +
                get("gl_renderer") + ", " + get("num_cpus") + " CPUs, LP_NUM_THREADS " +
                get("LP_NUM_THREADS") + ", bake " + get("bake_size") + ", " + get("date") + ".");
    }
  mapCost(page, runs, m);
  resolutionCost(page, runs, m);
  if (runs.comparing() && m[0] && m[1]) deltas(page, *m[0], *m[1]);
  everyBenchmark(page, runs, m);
  page.endSection();
}

}  // namespace pbrcheck::reports
