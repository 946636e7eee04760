// The bundled four-quadrant series (docs/stopping.md section 2) and Hoerner's cross-flow drag
// (docs/stopping.md section 4).
#include "shipman/io/propeller_library.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <toml++/toml.h>
#include <utility>

#include "shipman/core/errors.hpp"
#include "wageningen_b_4q_data.hpp"  // generated: kWageningenB4qToml, the bundled file's text

namespace shipman {

namespace {
std::vector<double> numbers(std::vector<InputProblem>& problems, const std::string& file, const toml::table& t,
                            const std::string& key, const std::string& where) {
  std::vector<double> out;
  const toml::array* a = t[key].as_array();
  if (!a) {
    problems.push_back({file, 0, where + "." + key, "missing; expected an array of numbers"});
    return out;
  }
  for (const auto& v : *a) {
    if (auto d = v.value<double>()) out.push_back(*d);
    else problems.push_back({file, static_cast<int>(v.source().begin.line), where + "." + key, "expected numbers only"});
  }
  return out;
}
}  // namespace

FourQuadrantLibrary parse_four_quadrant_library(std::string_view text, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError({{name, static_cast<int>(e.source().begin.line), "", std::string("not valid TOML: ") +
                                                                                std::string(e.description())}});
  }
  std::vector<InputProblem> problems;
  FourQuadrantLibrary lib;
  lib.citation = root["source"]["citation"].value_or(std::string{});
  if (lib.citation.empty()) problems.push_back({name, 0, "source.citation", "missing; a library must cite its source"});
  const toml::array* series = root["series"].as_array();
  if (!series || series->empty()) problems.push_back({name, 0, "series", "missing; expected [[series]] tables"});
  if (series) {
    for (std::size_t i = 0; i < series->size(); ++i) {
      const toml::table* t = (*series)[i].as_table();
      const std::string where = fmt::format("series[{}]", i);
      if (!t) {
        problems.push_back({name, 0, where, "expected a table"});
        continue;
      }
      FourQuadrantSeries s;
      s.name = (*t)["name"].value_or(std::string{});
      s.blades = (*t)["blades"].value_or(0);
      s.area_ratio = (*t)["area_ratio"].value_or(0.0);
      if (s.name.empty() || s.blades < 2 || !(s.area_ratio > 0))
        problems.push_back({name, static_cast<int>(t->source().begin.line), where,
                            "expected name, blades >= 2 and area_ratio > 0"});
      const toml::array* pitches = (*t)["pitch"].as_array();
      if (!pitches || pitches->empty()) {
        problems.push_back({name, static_cast<int>(t->source().begin.line), where + ".pitch", "missing [[series.pitch]]"});
        continue;
      }
      for (std::size_t k = 0; k < pitches->size(); ++k) {
        const toml::table* p = (*pitches)[k].as_table();
        const std::string at = fmt::format("{}.pitch[{}]", where, k);
        if (!p) continue;
        const double pd = (*p)["pitch_ratio"].value_or(0.0);
        FourQuadrantCoefficients c{numbers(problems, name, *p, "ct_a", at), numbers(problems, name, *p, "ct_b", at),
                                   numbers(problems, name, *p, "cq_a", at), numbers(problems, name, *p, "cq_b", at)};
        const std::size_t n = c.ct_a.size();
        if (n == 0 || c.ct_b.size() != n || c.cq_a.size() != n || c.cq_b.size() != n)
          problems.push_back({name, static_cast<int>(p->source().begin.line), at,
                              "ct_a, ct_b, cq_a and cq_b must be non-empty and of one length"});
        if (!(pd > 0) || (!s.pitch_ratios.empty() && !(pd > s.pitch_ratios.back())))
          problems.push_back({name, static_cast<int>(p->source().begin.line), at + ".pitch_ratio",
                              fmt::format("expected P/D > 0, increasing within the series; found {}", pd)});
        s.pitch_ratios.push_back(pd);
        s.coefficients.push_back(std::move(c));
      }
      lib.series.push_back(std::move(s));
    }
  }
  if (!problems.empty()) throw InputError(problems);
  return lib;
}

const FourQuadrantLibrary& bundled_four_quadrant_library() {
  static const FourQuadrantLibrary lib = parse_four_quadrant_library(kWageningenB4qToml, "data/propellers/wageningen-b-4q.toml");
  return lib;
}

double hoerner_cross_flow_drag(double ratio) {
  // [B/2T, C_D], digitised (Leite et al. 1998; MSS HYDRO/Hoerner.m).
  static constexpr std::array<std::pair<double, double>, 20> kCurve{{
      {0.0108623, 1.96608}, {0.176606, 1.96573}, {0.353025, 1.89756}, {0.451863, 1.78718}, {0.472838, 1.58374},
      {0.492877, 1.27862}, {0.493252, 1.21082}, {0.558473, 1.08356}, {0.646401, 0.998631}, {0.833589, 0.87959},
      {0.988002, 0.828415}, {1.30807, 0.759941}, {1.63918, 0.691442}, {1.85998, 0.657076}, {2.31288, 0.630693},
      {2.59998, 0.596186}, {3.00877, 0.586846}, {3.45075, 0.585909}, {3.7379, 0.559877}, {4.00309, 0.559315},
  }};
  if (ratio <= kCurve.front().first) return kCurve.front().second;
  if (ratio >= kCurve.back().first) return kCurve.back().second;
  std::size_t i = 0;
  while (ratio > kCurve[i + 1].first) ++i;
  const auto [x0, y0] = kCurve[i];
  const auto [x1, y1] = kCurve[i + 1];
  return y0 + (y1 - y0) * (ratio - x0) / (x1 - x0);
}

}  // namespace shipman
