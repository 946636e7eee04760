#include "study/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "io/toml_text.hpp"

namespace shipman::study_detail {
namespace {

using toml_reader::check_keys;
using toml_reader::get_number;
using toml_reader::get_string;
using toml_text::line_of;
using toml_text::type_name;

/// One [[monte_carlo.parameter]]: its keys (exact, or patterns with * matched against the
/// base table's numeric leaves), distribution and spread, as Sampled inputs.
void read_parameter(Problems& P, const toml::table& t, const std::string& prefix, const std::vector<std::string>& leaves,
                    const toml::table& base_table, std::map<std::string, int>& taken, std::vector<Sampled>& sampled) {
  const int pline = line_of(t);
  check_keys(P, t, prefix, {"key", "keys", "exclude", "distribution", "mean", "sd", "sd_percent", "min", "max",
                            "half_width", "half_width_percent", "unit"});
  // Keys: `key` or `keys`, each exact or a pattern with *.
  std::vector<std::pair<std::string, int>> patterns;
  if (const toml::node* k = t.get("key")) {
    if (k->is_string()) patterns.emplace_back(*k->value<std::string>(), line_of(*k));
    else P.add(line_of(*k), prefix + ".key", fmt::format("expected a string, found {}", type_name(*k)));
  }
  auto string_list = [&](const char* name, std::vector<std::pair<std::string, int>>& out) {
    const toml::node* k = t.get(name);
    if (!k) return;
    const toml::array* a = k->as_array();
    if (!a) {
      P.add(line_of(*k), fmt::format("{}.{}", prefix, name), fmt::format("expected an array of keys, found {}", type_name(*k)));
      return;
    }
    for (std::size_t j = 0; j < a->size(); ++j) {
      if (a->get(j)->is_string()) out.emplace_back(*a->get(j)->value<std::string>(), line_of(*a->get(j)));
      else P.add(line_of(*a->get(j)), fmt::format("{}.{}[{}]", prefix, name, j), fmt::format("expected a string, found {}", type_name(*a->get(j))));
    }
  };
  string_list("keys", patterns);
  std::vector<std::pair<std::string, int>> excludes;
  string_list("exclude", excludes);
  if (t.get("key") && t.get("keys")) P.add(pline, prefix + ".keys", "give key or keys, not both");
  if (!t.get("key") && !t.get("keys")) P.add(pline, prefix + ".key", "missing; expected the ship-file key to vary");
  // Distribution.
  const std::vector<std::string> dists{"normal", "uniform"};
  const auto dist = get_string(P, t, prefix, "distribution", true, pline);
  if (dist && std::find(dists.begin(), dists.end(), *dist) == dists.end())
    P.add(line_of(*t.get("distribution")), prefix + ".distribution",
          fmt::format("unknown distribution \"{}\"{}; expected \"normal\" or \"uniform\"", *dist, toml_text::suggestion(*dist, dists)));
  const auto mean = get_number(P, t, prefix, "mean", false, pline);
  const auto sd = get_number(P, t, prefix, "sd", false, pline);
  const auto sd_percent = get_number(P, t, prefix, "sd_percent", false, pline);
  const auto lo = get_number(P, t, prefix, "min", false, pline);
  const auto hi = get_number(P, t, prefix, "max", false, pline);
  const auto hw = get_number(P, t, prefix, "half_width", false, pline);
  const auto hwp = get_number(P, t, prefix, "half_width_percent", false, pline);
  const auto unit = get_string(P, t, prefix, "unit", false, pline);
  if (unit && !dimension_of(*unit)) P.add(line_of(*t.get("unit")), prefix + ".unit", fmt::format("unknown unit \"{}\"", *unit));
  auto forbid = [&](const char* key, const char* why) {
    if (t.get(key)) P.add(line_of(*t.get(key)), fmt::format("{}.{}", prefix, key), why);
  };
  const bool normal = dist.value_or("normal") == "normal";
  if (dist == "normal") {
    if (!!sd == !!sd_percent) P.add(pline, prefix + ".sd", "a normal distribution needs one of sd (absolute) or sd_percent");
    if (sd && *sd < 0) P.add(line_of(*t.get("sd")), prefix + ".sd", fmt::format("must be >= 0, found {}", *sd));
    if (sd_percent && *sd_percent < 0) P.add(line_of(*t.get("sd_percent")), prefix + ".sd_percent", fmt::format("must be >= 0, found {}", *sd_percent));
    for (const char* k : {"min", "max", "half_width", "half_width_percent"}) forbid(k, "only for distribution = \"uniform\"");
  } else if (dist == "uniform") {
    const int ways = (lo || hi ? 1 : 0) + (hw ? 1 : 0) + (hwp ? 1 : 0);
    if (ways != 1) P.add(pline, prefix + ".min", "a uniform distribution needs min and max, or half_width, or half_width_percent");
    if ((lo || hi) && !(lo && hi)) P.add(pline, prefix + (lo ? ".max" : ".min"), "min and max go together");
    if (lo && hi && !(*lo < *hi)) P.add(line_of(*t.get("max")), prefix + ".max", fmt::format("must be above min = {}, found {}", *lo, *hi));
    if (hw && *hw < 0) P.add(line_of(*t.get("half_width")), prefix + ".half_width", fmt::format("must be >= 0, found {}", *hw));
    if (hwp && *hwp < 0) P.add(line_of(*t.get("half_width_percent")), prefix + ".half_width_percent", fmt::format("must be >= 0, found {}", *hwp));
    if ((lo || hi) && mean) forbid("mean", "not with min and max (the mean is their midpoint)");
    for (const char* k : {"sd", "sd_percent"}) forbid(k, "only for distribution = \"normal\"");
  }
  // Expand the keys.
  std::vector<std::pair<std::string, int>> keys;
  for (const auto& [pattern, line] : patterns) {
    if (pattern.find('*') == std::string::npos) {
      keys.emplace_back(pattern, line);
      continue;
    }
    std::size_t matched = 0;
    for (const auto& leaf : leaves) {
      if (!glob_match(pattern, leaf)) continue;
      if (std::any_of(excludes.begin(), excludes.end(), [&](const auto& e) { return glob_match(e.first, leaf); })) continue;
      // A value that is 0 in the base file has no spread in percent: left out.
      std::string unused;
      const toml::node* b = get_path(base_table, *parse_path(leaf, unused));
      if ((sd_percent || hwp) && !mean && b && b->is_number() && *toml_text::number_of(*b) == 0) continue;
      keys.emplace_back(leaf, line);
      ++matched;
    }
    if (!matched)
      P.add(line, prefix + ".keys", fmt::format("the pattern \"{}\" matches no numeric key of the base ship file", pattern));
  }
  for (const auto& [key, line] : keys) {
    std::string why;
    auto path = parse_path(key, why);
    if (!path) {
      P.add(line, prefix + ".key", why);
      continue;
    }
    if (auto [it, fresh] = taken.emplace(key, line); !fresh) {
      P.add(line, prefix + ".key", fmt::format("{} is already varied by the parameter at line {}", key, it->second));
      continue;
    }
    Sampled s;
    s.key = key;
    s.path = *path;
    s.line = line;
    s.normal = normal;
    // The base value, in its own unit (or in `unit`).
    std::optional<double> base_value;
    std::string base_unit;
    if (const toml::node* b = get_path(base_table, s.path)) {
      if (b->is_number()) base_value = toml_text::number_of(*b);
      else if (b->is_string()) {
        if (auto q = split_quantity(*b->value<std::string>())) {
          base_value = q->first;
          base_unit = q->second;
        }
      }
      if (!base_value) {
        P.add(line, prefix + ".key", fmt::format("{} is {} in the base ship file; only numbers and quantities can be sampled", key, type_name(*b)));
        continue;
      }
    }
    s.unit = unit.value_or(base_unit);
    if (base_value && !base_unit.empty() && s.unit != base_unit) {
      const auto d = dimension_of(base_unit);
      const auto from = d ? units::to_si(*d, base_unit) : std::nullopt;
      const auto to = d ? units::to_si(*d, s.unit) : std::nullopt;
      if (!from || !to) {
        P.add(line, prefix + ".unit", fmt::format("\"{}\" is not a unit of the same kind as the base value's \"{}\"", s.unit, base_unit));
        continue;
      }
      *base_value *= *from / *to;
    }
    if (base_value && base_unit.empty() && unit)
      P.add(line_of(*t.get("unit")), prefix + ".unit", fmt::format("{} is a plain number in the base ship file; it has no unit", key));
    if (!mean && !base_value && !(lo && hi)) {
      P.add(line, prefix + ".mean", fmt::format("{} is not in the base ship file, so the mean must be given", key));
      continue;
    }
    if (lo && hi) {
      s.lo = *lo;
      s.hi = *hi;
      s.mean = (*lo + *hi) / 2;
    } else {
      s.mean = mean ? *mean : *base_value;
      if (sd) s.spread = *sd;
      if (sd_percent) s.spread = std::abs(s.mean) * *sd_percent / 100;
      const double half = hw ? *hw : hwp ? std::abs(s.mean) * *hwp / 100 : 0;
      s.lo = s.mean - half;
      s.hi = s.mean + half;
    }
    sampled.push_back(std::move(s));
  }
}

}  // namespace

bool read_monte_carlo(Problems& P, const toml::table& root, const toml::table& base_table, Study& study,
                      std::vector<Sampled>& sampled) {
  const toml::node* mn = root.get("monte_carlo");
  if (!mn) return false;
  {
    const toml::table* mt = mn->as_table();
    if (!mt) {
      P.add(line_of(*mn), "monte_carlo", "expected a table [monte_carlo]");
    } else {
      const int mline = line_of(*mt);
      check_keys(P, *mt, "monte_carlo", {"count", "seed", "parameter"});
      if (const toml::node* cn = mt->get("count")) {
        const auto v = toml_text::number_of(*cn);
        if (!cn->is_number() || !v || *v < 1 || std::floor(*v) != *v || *v > 1e6)
          P.add(line_of(*cn), "monte_carlo.count",
                fmt::format("expected a positive whole number of samples (1 to 1000000), found {}", type_name(*cn)));
        else study.sample_count = static_cast<std::size_t>(*v);
      } else {
        P.add(mline, "monte_carlo.count", "missing; expected the number of samples");
      }
      study.seed = 1;
      if (const toml::node* sn = mt->get("seed")) {
        if (!sn->is_integer() || *sn->value<int64_t>() < 0)
          P.add(line_of(*sn), "monte_carlo.seed", fmt::format("expected a whole number >= 0, found {}", type_name(*sn)));
        else study.seed = static_cast<std::uint64_t>(*sn->value<int64_t>());
      }
      const toml::node* pn = mt->get("parameter");
      const toml::array* pa = pn ? pn->as_array() : nullptr;
      if (!pn) P.add(mline, "monte_carlo.parameter", "missing; expected [[monte_carlo.parameter]] tables naming what to vary");
      else if (!pa || !pa->is_array_of_tables())
        P.add(line_of(*pn), "monte_carlo.parameter", "expected [[monte_carlo.parameter]] tables (double brackets)");
      std::vector<std::string> leaves;
      leaf_keys(base_table, "", leaves);
      std::map<std::string, int> taken;  // key -> line of the parameter that took it
      for (std::size_t i = 0; pa && pa->is_array_of_tables() && i < pa->size(); ++i)
        read_parameter(P, *pa->get(i)->as_table(), fmt::format("monte_carlo.parameter[{}]", i), leaves, base_table, taken, sampled);
    }
  }
  return true;
}

}  // namespace shipman::study_detail
