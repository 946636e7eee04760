#include "study/study_cases.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <map>
#include <sstream>

#include "io/toml_text.hpp"

namespace shipman::study_detail {

using toml_text::line_of;

Override make_override(const std::string& key, Path path, const toml::node& value, int line) {
  Override o;
  o.key = key;
  o.path = std::move(path);
  value.visit([&](const auto& v) { o.holder.insert_or_assign("v", v); });
  o.line = line;
  o.input.key = key;
  if (value.is_floating_point()) o.input.text = number_text(*toml_text::number_of(value));
  else if (value.is_integer()) o.input.text = fmt::format("{}", *value.value<int64_t>());
  else o.input.text = value_text(value);
  if (value.is_number()) o.input.value = toml_text::number_of(value);
  if (value.is_string())
    if (auto q = split_quantity(*value.value<std::string>()); q && dimension_of(q->second)) {
      o.input.value = q->first;
      o.input.unit = q->second;
    }
  return o;
}

void flatten(Problems& P, const toml::table& t, const std::string& prefix, std::vector<Override>& out) {
  for_each_value(t, prefix, [&](const std::string& key, const toml::node& n) {
    std::string why;
    if (auto path = parse_path(key, why)) out.push_back(make_override(key, std::move(*path), n, line_of(n)));
    else P.add(line_of(n), key, why);
  });
}

namespace {

// The loader's problems, relocated to where a case set the value.

std::string strip_indices(std::string key) {
  for (std::size_t b; (b = key.find('[')) != std::string::npos;) {
    const std::size_t e = key.find(']', b);
    key.erase(b, e == std::string::npos ? std::string::npos : e - b + 1);
  }
  return key;
}

}  // namespace

InputProblem relocate(const Context& c, const InputProblem& p, const std::vector<Override>& overrides) {
  InputProblem out = p;
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it)
    if (key_covers(it->key, p.key)) {
      out.file = c.study_name;
      out.line = it->line;
      return out;
    }
  if (c.study_maneuvers && p.key.compare(0, 9, "maneuvers") == 0) {
    out.file = c.study_name;
    std::string why;
    if (auto path = parse_path(p.key, why))
      for (std::size_t n = path->size(); n > 0; --n) {
        Path prefix(path->begin(), path->begin() + static_cast<std::ptrdiff_t>(n));
        if (const toml::node* node = get_path(*c.study_root, prefix)) {
          out.line = line_of(*node);
          return out;
        }
      }
    out.line = 0;
    return out;
  }
  out.file = c.base_name;
  auto it = c.base->key_lines.find(p.key);
  if (it == c.base->key_lines.end()) it = c.base->key_lines.find(strip_indices(p.key));
  out.line = it == c.base->key_lines.end() ? 0 : it->second;
  return out;
}

namespace {

std::string case_label(CaseRole role, const std::string& name) {
  switch (role) {
    case CaseRole::Base: return "";
    case CaseRole::Nominal: return " (in the Monte-Carlo nominal case)";
    default: return fmt::format(" (in case \"{}\")", name);
  }
}

}  // namespace

StudyCase build_case(const Context& c, std::size_t index, const std::string& name, CaseRole role,
                     const std::vector<Override>& overrides, std::vector<InputProblem>& problems) {
  StudyCase sc;
  sc.index = index;
  sc.name = name;
  sc.role = role;
  toml::table t = *c.base_table;
  std::map<std::string, std::pair<const toml::node*, int>> options;  // name -> value, line (0: [options])
  for (const auto& [k, n] : c.options.nodes) options[k] = {n, 0};
  const std::string label = case_label(role, name);
  for (const Override& o : overrides) {
    sc.inputs.push_back(o.input);
    if (o.path.front().name == "options") {
      if (o.path.size() != 2 || o.path[1].index) {
        problems.push_back({c.study_name, o.line, o.key, "expected options.NAME with NAME one of the [options] keys" + label});
        continue;
      }
      options[o.path[1].name] = {&o.value(), o.line};
      continue;
    }
    std::string why;
    if (!set_path(t, o.path, o.value(), why)) problems.push_back({c.study_name, o.line, o.key, why + label});
  }
  // Options: the 1965 set first (it replaces all), then the others.
  sc.options = c.options.options;
  bool interpolation_set = c.options.interpolation_set;
  if (options.count("classic") && options["classic"].second != 0) {
    sc.options = PredictionOptions{};
    interpolation_set = false;
  }
  std::vector<std::string> order{"classic"};
  for (const auto& [k, v] : options)
    if (k != "classic") order.push_back(k);
  for (const auto& k : order) {
    auto it = options.find(k);
    if (it == options.end() || it->second.second == 0) continue;  // [options] entries are in c.options
    if (const std::string why = apply_option(sc.options, interpolation_set, k, *it->second.first); !why.empty())
      problems.push_back({c.study_name, it->second.second, "options." + k, why + label});
  }
  // The loader reads the case's ship file.
  std::ostringstream text;
  text << t;
  try {
    ShipFile f = parse_ship_file(text.str(), c.base_name);
    sc.ship = std::move(f.ship);
    sc.spec = std::move(f.maneuvers);
    if (f.interpolation && !interpolation_set) sc.options.interpolation = *f.interpolation;
    // What only the data show (the X fit, the straight-course equilibrium), as `check` does.
    PredictionSpec nothing;
    nothing.imo = false;
    (void)predict(sc.ship, nothing, sc.options, c.base_name);
    for (const auto& w : f.warnings) {
      const std::string bare = strip_location(w, c.base_name);
      if (std::find(c.base_warnings.begin(), c.base_warnings.end(), bare) == c.base_warnings.end())
        sc.warnings.push_back(fmt::format("{}: {}{}", c.study_name, bare, label));
    }
  } catch (const InputError& e) {
    for (const auto& p : e.problems()) {
      InputProblem q = relocate(c, p, overrides);
      q.message += label;
      problems.push_back(std::move(q));
    }
  }
  return sc;
}

std::vector<InputProblem> once_each(const std::vector<InputProblem>& problems) {
  std::vector<InputProblem> unique;
  std::vector<std::size_t> count;
  auto bare = [](const std::string& m) { return m.substr(0, m.rfind(" (in ")); };
  for (const auto& p : problems) {
    auto it = std::find_if(unique.begin(), unique.end(), [&](const InputProblem& u) {
      return u.file == p.file && u.line == p.line && u.key == p.key && bare(u.message) == bare(p.message);
    });
    if (it == unique.end()) {
      unique.push_back(p);
      count.push_back(1);
    } else {
      ++count[static_cast<std::size_t>(it - unique.begin())];
    }
  }
  for (std::size_t i = 0; i < unique.size(); ++i)
    if (count[i] > 1) {
      std::string& m = unique[i].message;
      if (m.back() == ')') m.insert(m.size() - 1, fmt::format(" and {} other{}", count[i] - 1, count[i] == 2 ? "" : "s"));
    }
  return unique;
}

}  // namespace shipman::study_detail
