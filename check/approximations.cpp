#include "check/approximations.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace pbrcheck::check {
namespace {

const std::map<std::string, std::vector<std::string>>& rowsOfTerm() {
  static const std::map<std::string, std::vector<std::string>> rows = {
      {"D", {"D_GGX"}},
      {"G", {"G_Smith", "V_Smith"}},
      {"V", {"V_Smith", "G_Smith"}},
      {"F", {"F_Schlick"}},
      {"specular", {"specularBRDF"}},
      {"diffuse", {"diffuseBRDF"}},
      {"attenuation", {"pointLightAttenuation"}}};
  return rows;
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace

const std::vector<std::string>& approximableTerms() {
  static const std::vector<std::string> terms = [] {
    std::vector<std::string> t;
    for (const auto& [key, rows] : rowsOfTerm()) t.push_back(key);
    return t;
  }();
  return terms;
}

std::vector<std::string> rowsOf(const Approximation& a) {
  const auto it = rowsOfTerm().find(a.term);
  return it == rowsOfTerm().end() ? std::vector<std::string>{} : it->second;
}

nlohmann::json toJson(const std::vector<Approximation>& approximations) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& a : approximations)
    out[a.term] = {{a.relative ? "max_relative_error" : "max_error", a.threshold},
                   {"about", a.about}};
  return out;
}

ApproximatedRows::ApproximatedRows(const BrdfTermLayout& layout,
                                   const std::vector<Approximation>& approximations)
    : of_(layout.terms.size(), nullptr) {
  static const std::map<std::string, Deviation> kByRow = {
      {"D_GGX", Deviation::kD},
      {"G_Smith", Deviation::kG},
      {"V_Smith", Deviation::kV},
      {"F_Schlick", Deviation::kF},
      {"specularBRDF", Deviation::kSpecular},
      {"diffuseBRDF", Deviation::kDiffuse},
      {"pointLightAttenuation", Deviation::kAttenuation}};
  for (const BrdfTerm* term : layout.terms) {
    const auto it = kByRow.find(term->name);
    deviation_.push_back(it == kByRow.end() ? Deviation::kNone : it->second);
  }
  for (const auto& a : approximations)
    for (const auto& row : rowsOf(a)) {
      const int t = layout.index(row);
      if (t < 0 || of_[static_cast<size_t>(t)]) continue;
      of_[static_cast<size_t>(t)] = &a;
      ++count_;
    }
  const int G = layout.index("G_Smith"), V = layout.index("V_Smith");
  derive_V_ = G >= 0 && of_[static_cast<size_t>(G)] && V < 0;
}

void ApproximatedRows::setDeviation(size_t t, const float* gpu, const ref::GlslFloat* ref,
                                    ref::TermDeviations& d) const {
  const auto delta = [&](int k) { return double(gpu[k]) - ref[k].value; };
  const auto delta3 = [&](std::array<double, 3>& v) {
    for (int k = 0; k < 3; ++k) v[static_cast<size_t>(k)] = delta(k);
  };
  switch (deviation_[t]) {
    case Deviation::kNone:
      break;
    case Deviation::kD:
      d.D = delta(0);
      break;
    case Deviation::kG:
      d.G = delta(0);
      break;
    case Deviation::kV:
      d.V = delta(0);
      break;
    case Deviation::kF:
      delta3(d.F);
      break;
    case Deviation::kSpecular:
      delta3(d.specular);
      break;
    case Deviation::kDiffuse:
      delta3(d.diffuse);
      break;
    case Deviation::kAttenuation:
      d.attenuation = delta(1);
      break;
  }
}

void ApproximatedRows::finish(const GpuIntermediates& gpu, ref::TermDeviations& d) const {
  if (derive_V_) d.V = d.G / std::max(4.0 * gpu.sv.NoL.value * gpu.sv.NoV.value, 1e-20);
}

Measurement approximationMeasurement(const Approximation& a, const TermStats& stats) {
  const WorstValue& w = a.relative ? stats.worst_relative : stats.worst_absolute;
  Measurement m;
  m.group = kApproximationsGroup;
  m.name = stats.term + ": max " + (a.relative ? "relative error" : "|error|") +
           " against the model" + (a.about.empty() ? "" : " (" + a.about + ")");
  m.value = a.relative ? w.relative : w.absolute;
  m.threshold = a.threshold;
  if (w.sample >= 0)
    m.where = "sample " + std::to_string(w.sample) + ", " +
              stats.components.at(static_cast<size_t>(w.component)) + ": shader " + fmt(w.gpu) +
              ", model " + fmt(w.ref);
  return m;
}

}  // namespace pbrcheck::check
