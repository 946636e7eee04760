// The study file (docs/study.md): parsing, validation, and building every case.
//
// A case is made by applying its overrides to the parsed TOML table of the base ship file
// and reading the result with the ship-file loader itself (printed back as TOML and parsed
// by parse_ship_file), so each override key and value is checked exactly as in a ship
// file. The loader's problems are then relocated: a key a case overrides is reported at
// the line of the study file that sets it.

#include "shipman/study/study.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "io/toml_text.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/validate.hpp"
#include "study_text.hpp"

namespace shipman {

const char* case_role_name(CaseRole role) {
  switch (role) {
    case CaseRole::Named: return "case";
    case CaseRole::Grid: return "grid";
    case CaseRole::Nominal: return "nominal";
    case CaseRole::Sample: return "sample";
    case CaseRole::Base: return "base";
  }
  return "";
}

// ---------------------------------------------------------------------------------------
// Random numbers.

namespace {
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
}  // namespace

StudyRandom::StudyRandom(std::uint64_t seed, std::uint64_t index)
    : engine_(splitmix64(seed + splitmix64(index))) {}

double StudyRandom::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double StudyRandom::normal() {
  const double u1 = static_cast<double>((engine_() >> 11) + 1) * 0x1.0p-53;  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * units::kPi * u2);
}

namespace {

// ---------------------------------------------------------------------------------------
// Problems and small helpers.

class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void add(int line, std::string key, std::string message) {
    list_.push_back({file_, line, std::move(key), std::move(message)});
  }
  void add(InputProblem p) { list_.push_back(std::move(p)); }
  bool any() const { return !list_.empty(); }
  void throw_if_any() const {
    if (!list_.empty()) throw InputError(list_);
  }
  const std::string& file() const { return file_; }
  const std::vector<InputProblem>& list() const { return list_; }

 private:
  std::string file_;
  std::vector<InputProblem> list_;
};

using toml_text::line_of;
using toml_text::type_name;

/// Reports every key of `table` not in `known`, with the nearest known key.
void check_keys(Problems& P, const toml::table& table, const std::string& prefix,
                const std::vector<std::string>& known) {
  for (auto&& [k, n] : table) {
    if (std::find(known.begin(), known.end(), k.str()) != known.end()) continue;
    P.add(static_cast<int>(k.source().begin.line), prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str()),
          fmt::format("unknown key{}", toml_text::suggestion(k.str(), known)));
  }
}

std::optional<std::string> get_string(Problems& P, const toml::table& t, const std::string& prefix,
                                      std::string_view key, bool required, int table_line) {
  const toml::node* n = t.get(key);
  const std::string full = prefix + "." + std::string(key);
  if (!n) {
    if (required) P.add(table_line, full, "missing; expected a string");
    return std::nullopt;
  }
  if (!n->is_string()) {
    P.add(line_of(*n), full, fmt::format("expected a string, found {}", type_name(*n)));
    return std::nullopt;
  }
  return n->value<std::string>();
}

std::optional<double> get_number(Problems& P, const toml::table& t, const std::string& prefix,
                                 std::string_view key, bool required, int table_line) {
  const toml::node* n = t.get(key);
  const std::string full = prefix + "." + std::string(key);
  if (!n) {
    if (required) P.add(table_line, full, "missing; expected a number");
    return std::nullopt;
  }
  if (!n->is_number() || !std::isfinite(n->value<double>().value_or(NAN))) {
    P.add(line_of(*n), full, fmt::format("expected a finite number, found {}", type_name(*n)));
    return std::nullopt;
  }
  return n->value<double>();
}

// ---------------------------------------------------------------------------------------
// Key paths: "coefficients.NRDOT", "maneuvers.zigzag[0].rudder_deg".

struct Segment {
  std::string name;
  std::optional<std::size_t> index;
};
using Path = std::vector<Segment>;

/// Parses a dotted key; "" and a reason when it is not one.
std::optional<Path> parse_path(std::string_view key, std::string& why) {
  Path path;
  std::size_t pos = 0;
  while (true) {
    const std::size_t dot = key.find('.', pos);
    std::string_view part = key.substr(pos, dot == std::string_view::npos ? std::string_view::npos : dot - pos);
    Segment s;
    if (const auto br = part.find('['); br != std::string_view::npos) {
      if (part.back() != ']') {
        why = fmt::format("\"{}\" is not a key: an index is written NAME[I]", key);
        return std::nullopt;
      }
      const std::string digits(part.substr(br + 1, part.size() - br - 2));
      if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); })) {
        why = fmt::format("\"{}\" is not a key: the index [{}] is not a whole number", key, digits);
        return std::nullopt;
      }
      s.index = std::stoul(digits);
      part = part.substr(0, br);
    }
    s.name = std::string(part);
    if (s.name.empty()) {
      why = fmt::format("\"{}\" is not a key: empty part", key);
      return std::nullopt;
    }
    path.push_back(std::move(s));
    if (dot == std::string_view::npos) break;
    pos = dot + 1;
  }
  return path;
}

std::string path_text(const Path& p, std::size_t count = std::string::npos) {
  std::string out;
  for (std::size_t i = 0; i < p.size() && i < count; ++i) {
    if (i) out += '.';
    out += p[i].name;
    if (p[i].index) out += fmt::format("[{}]", *p[i].index);
  }
  return out;
}

const toml::node* get_path(const toml::table& root, const Path& path) {
  const toml::node* cur = &root;
  for (const Segment& s : path) {
    const toml::table* t = cur->as_table();
    if (!t) return nullptr;
    cur = t->get(s.name);
    if (!cur) return nullptr;
    if (s.index) {
      const toml::array* a = cur->as_array();
      if (!a || *s.index >= a->size()) return nullptr;
      cur = a->get(*s.index);
    }
  }
  return cur;
}

/// Sets the node at `path` to a copy of `value`, creating tables on the way. False and a
/// reason when the path goes through something that is not a table, or past an array's end.
bool set_path(toml::table& root, const Path& path, const toml::node& value, std::string& why) {
  toml::node* cur = &root;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Segment& s = path[i];
    const bool last = i + 1 == path.size();
    toml::table* t = cur->as_table();
    if (!t) {
      why = fmt::format("{} is not a table, so it has no key \"{}\"", path_text(path, i), s.name);
      return false;
    }
    if (s.index) {
      toml::array* a = t->get(s.name) ? t->get(s.name)->as_array() : nullptr;
      if (!a) {
        why = fmt::format("{} is not an array in the base ship file", path_text(path, i) + (i ? "." : "") + s.name);
        return false;
      }
      if (*s.index >= a->size()) {
        why = fmt::format("index {} is past the end of {} ({} element{})", *s.index, s.name, a->size(), a->size() == 1 ? "" : "s");
        return false;
      }
      if (last) {
        value.visit([&](const auto& v) { a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(*s.index), v); });
        return true;
      }
      cur = a->get(*s.index);
    } else {
      if (last) {
        value.visit([&](const auto& v) { t->insert_or_assign(s.name, v); });
        return true;
      }
      if (!t->get(s.name)) t->insert(s.name, toml::table{});
      cur = t->get(s.name);
    }
  }
  return true;
}

/// "15.0 kn" -> 15.0 and "kn"; nothing when not a quantity.
std::optional<std::pair<double, std::string>> split_quantity(const std::string& text) {
  std::istringstream in(text);
  double v = 0;
  std::string unit, rest;
  if (!(in >> v)) return std::nullopt;
  in >> unit >> rest;
  if (unit.empty() || !rest.empty() || !std::isfinite(v)) return std::nullopt;
  return std::pair{v, unit};
}

/// The dimension a unit belongs to (units are unique across dimensions).
std::optional<units::Dimension> dimension_of(std::string_view unit) {
  using units::Dimension;
  for (Dimension d : {Dimension::Length, Dimension::Speed, Dimension::Power, Dimension::Density, Dimension::Mass,
                      Dimension::Time, Dimension::Angle, Dimension::AngularRate})
    if (units::to_si(d, unit)) return d;
  return std::nullopt;
}

std::string number_text(double v) { return fmt::format("{}", v); }

/// The TOML text of a value, for the summary ("\"diesel\"", "92.7", "[5, 1, 5]").
std::string toml_text(const toml::node& n) {
  if (n.is_string()) return n.value<std::string>().value_or("");
  std::ostringstream os;
  n.visit([&](const auto& v) {
    if constexpr (toml::is_table<decltype(v)>) os << toml::toml_formatter(v, toml::format_flags::none);
    else os << v;
  });
  std::string s = os.str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

// ---------------------------------------------------------------------------------------
// Options (the CLI's prediction options) set by [options] and `options.*` keys.

const std::vector<std::string> kOptionKeys = {"classic", "integrator", "step_s", "rtol", "max_step_s",
                                              "initial_rudder", "interpolation", "events"};

/// Applies `options.NAME = value`; "" or the problem. Names come from shipman/io/names.hpp,
/// bounds from shipman/model/validate.hpp (the same as the CLI's `--step`, `--rtol` ...).
std::string apply_option(PredictionOptions& o, bool& interpolation_set, const std::string& name, const toml::node& v) {
  // One of E's names: "" and the value set, or the problem.
  auto named = [&]<class E>(E& target) -> std::string {
    const std::vector<std::string> c = names_of<E>();
    if (v.is_string())
      if (const auto e = parse_name<E>(*v.value<std::string>())) {
        target = *e;
        return "";
      }
    std::string e = "expected one of";
    for (const auto& n : c) e += " \"" + n + "\"";
    std::string found = type_name(v);
    if (v.is_string()) found += toml_text::suggestion(*v.value<std::string>(), c);
    return e + ", found " + found;
  };
  // A number within the library's bounds: "" and the value set, or the problem.
  auto bounded = [&](std::string (*problem)(double), double& target) -> std::string {
    if (!v.is_number()) {
      const std::string why = problem(NAN);
      return why.substr(0, why.rfind(", found ")) + ", found " + type_name(v);
    }
    const double x = *v.value<double>();
    if (std::string why = problem(x); !why.empty()) return why;
    target = x;
    return "";
  };
  if (name == "classic") {
    if (!v.is_boolean()) return fmt::format("expected true or false, found {}", type_name(v));
    if (*v.value<bool>()) o = classic_1965_options();
    return "";
  }
  if (name == "integrator") return named(o.integrator.kind);
  if (name == "step_s") return bounded(classic_step_problem, o.integrator.classic_step);
  if (name == "rtol") {
    const std::string why = bounded(tolerance_problem, o.integrator.rel_tol);
    o.integrator.abs_tol = o.integrator.rel_tol;
    return why;
  }
  if (name == "max_step_s") return bounded(max_step_problem, o.integrator.max_step);
  if (name == "initial_rudder") return named(o.initial_rudder);
  if (name == "interpolation") {
    const std::string why = named(o.interpolation);
    if (why.empty()) interpolation_set = true;
    return why;
  }
  if (name == "events") return named(o.events);
  return fmt::format("unknown option{}", toml_text::suggestion(name, kOptionKeys));
}

// ---------------------------------------------------------------------------------------
// Overrides.

/// One value a case sets.
struct Override {
  std::string key;  ///< as written ("coefficients.NRDOT")
  Path path;
  toml::table holder;  ///< holder["v"] is the value
  int line = 0;        ///< in the study file
  StudyInput input;
  const toml::node& value() const { return *holder.get("v"); }
};

Override make_override(const std::string& key, Path path, const toml::node& value, int line) {
  Override o;
  o.key = key;
  o.path = std::move(path);
  value.visit([&](const auto& v) { o.holder.insert_or_assign("v", v); });
  o.line = line;
  o.input.key = key;
  if (value.is_floating_point()) o.input.text = number_text(*value.value<double>());
  else if (value.is_integer()) o.input.text = fmt::format("{}", *value.value<int64_t>());
  else o.input.text = toml_text(value);
  if (value.is_number()) o.input.value = value.value<double>();
  if (value.is_string())
    if (auto q = split_quantity(*value.value<std::string>()); q && dimension_of(q->second)) {
      o.input.value = q->first;
      o.input.unit = q->second;
    }
  return o;
}

/// Leaves of a `set` table as overrides: nested tables (dotted keys) are walked, anything
/// else (numbers, strings, arrays, ...) is one value.
void flatten(Problems& P, const toml::table& t, const std::string& prefix, std::vector<Override>& out) {
  for (auto&& [k, n] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = n.as_table()) {
      flatten(P, *sub, key, out);
      continue;
    }
    std::string why;
    auto path = parse_path(key, why);
    if (!path) {
      P.add(line_of(n), key, why);
      continue;
    }
    out.push_back(make_override(key, std::move(*path), n, line_of(n)));
  }
}

// ---------------------------------------------------------------------------------------
// Variations.

struct NamedCase {
  std::string name;
  int line = 0;
  std::vector<Override> overrides;
};

struct GridAxis {
  std::string key;
  int line = 0;
  std::vector<Override> values;  ///< one override per grid value
};

struct Sampled {
  std::string key;
  Path path;
  int line = 0;
  bool normal = true;
  double mean = 0;
  double spread = 0;      ///< normal: sd; uniform: unused
  double lo = 0, hi = 0;  ///< uniform bounds
  std::string unit;       ///< "" for plain numbers
};

// ---------------------------------------------------------------------------------------
// The loader's problems, relocated to where a case set the value.

bool key_covers(const std::string& override_key, const std::string& problem_key) {
  auto starts = [](const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; };
  if (problem_key == override_key) return true;
  if (starts(problem_key, override_key) && (problem_key[override_key.size()] == '.' || problem_key[override_key.size()] == '['))
    return true;
  // A problem on a section or array the override goes through ("steerin" for "steerin.rate").
  return starts(override_key, problem_key) &&
         (override_key[problem_key.size()] == '.' || override_key[problem_key.size()] == '[');
}

std::string strip_indices(std::string key) {
  for (std::size_t b; (b = key.find('[')) != std::string::npos;) {
    const std::size_t e = key.find(']', b);
    key.erase(b, e == std::string::npos ? std::string::npos : e - b + 1);
  }
  return key;
}

struct Context {
  std::string study_name;
  std::string base_name;
  const toml::table* study_root = nullptr;
  const toml::table* base_table = nullptr;  ///< with the study's [maneuvers] in place
  const ShipFile* base = nullptr;
  bool study_maneuvers = false;
  std::vector<std::string> base_warnings;  ///< without their locations
  PredictionOptions options;
  bool interpolation_set = false;
  std::map<std::string, const toml::node*> option_nodes;  ///< [options] entries
};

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

/// "FILE:LINE: KEY: message" -> "KEY: message" (the location of a loader warning in the
/// printed table means nothing).
std::string strip_location(const std::string& w, const std::string& file) {
  if (w.compare(0, file.size(), file) != 0) return w;
  std::size_t pos = file.size();
  if (pos < w.size() && w[pos] == ':') {
    ++pos;
    while (pos < w.size() && std::isdigit(static_cast<unsigned char>(w[pos]))) ++pos;
    if (pos < w.size() && w[pos] == ':') ++pos;
    if (pos < w.size() && w[pos] == ' ') ++pos;
  }
  return w.substr(pos);
}

std::string case_label(CaseRole role, const std::string& name) {
  switch (role) {
    case CaseRole::Base: return "";
    case CaseRole::Nominal: return " (in the Monte-Carlo nominal case)";
    default: return fmt::format(" (in case \"{}\")", name);
  }
}

/// Builds one case; its problems go to `problems` (relocated, labelled with the case).
StudyCase build_case(const Context& c, std::size_t index, const std::string& name, CaseRole role,
                     const std::vector<Override>& overrides, std::vector<InputProblem>& problems) {
  StudyCase sc;
  sc.index = index;
  sc.name = name;
  sc.role = role;
  toml::table t = *c.base_table;
  std::map<std::string, std::pair<const toml::node*, int>> options;  // name -> value, line (0: [options])
  for (const auto& [k, n] : c.option_nodes) options[k] = {n, 0};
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
  sc.options = c.options;
  bool interpolation_set = c.interpolation_set;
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

std::string fingerprint(std::string_view a, std::string_view b) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&](std::string_view s) {
    for (unsigned char ch : s) {
      h ^= ch;
      h *= 0x100000001b3ull;
    }
    h ^= 0xff;
    h *= 0x100000001b3ull;
  };
  mix("shipman study 1");
  mix(a);
  mix(b);
  return fmt::format("{:016x}", h);
}

/// "*" matches any run of characters.
bool glob_match(std::string_view pattern, std::string_view s) {
  if (pattern.empty()) return s.empty();
  if (pattern[0] == '*') {
    for (std::size_t i = 0; i <= s.size(); ++i)
      if (glob_match(pattern.substr(1), s.substr(i))) return true;
    return false;
  }
  return !s.empty() && pattern[0] == s[0] && glob_match(pattern.substr(1), s.substr(1));
}

/// Dotted keys of the numeric and quantity leaves of `t` (arrays are not entered).
void leaf_keys(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (auto&& [k, n] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = n.as_table()) leaf_keys(*sub, key, out);
    else if (n.is_number() || (n.is_string() && split_quantity(*n.value<std::string>()))) out.push_back(key);
  }
}


/// [options]: the prediction options of every case (the CLI's `predict` options).
void read_options(Problems& P, const toml::table& root, Context& c) {
  if (const toml::node* on = root.get("options")) {
    if (const toml::table* ot = on->as_table()) {
      if (const toml::node* cl = ot->get("classic")) {
        if (const std::string why = apply_option(c.options, c.interpolation_set, "classic", *cl); !why.empty())
          P.add(line_of(*cl), "options.classic", why);
      }
      for (auto&& [k, n] : *ot) {
        c.option_nodes[std::string(k.str())] = &n;
        if (k.str() == "classic") continue;
        if (const std::string why = apply_option(c.options, c.interpolation_set, std::string(k.str()), n); !why.empty())
          P.add(line_of(n), "options." + std::string(k.str()), why);
      }
    } else {
      P.add(line_of(*on), "options", "expected a table [options]");
    }
  }
}

/// [output]
StudyOutputSettings read_output(Problems& P, const toml::table& root) {
  StudyOutputSettings output;
  if (const toml::node* on = root.get("output")) {
    if (const toml::table* ot = on->as_table()) {
      check_keys(P, *ot, "output", {"histories", "plots", "histograms", "overlay_limit"});
      if (const toml::node* h = ot->get("histories")) {
        if (!h->is_boolean()) P.add(line_of(*h), "output.histories", fmt::format("expected true or false, found {}", type_name(*h)));
        else output.histories = *h->value<bool>();
      }
      auto strings = [&](const char* key, std::vector<std::string>& out, const std::vector<std::string>& allowed) {
        const toml::node* n = ot->get(key);
        if (!n) return;
        const toml::array* a = n->as_array();
        if (!a) {
          P.add(line_of(*n), fmt::format("output.{}", key), fmt::format("expected an array of strings, found {}", type_name(*n)));
          return;
        }
        out.clear();
        for (std::size_t i = 0; i < a->size(); ++i) {
          const toml::node& e = *a->get(i);
          if (!e.is_string()) {
            P.add(line_of(e), fmt::format("output.{}[{}]", key, i), fmt::format("expected a string, found {}", type_name(e)));
            continue;
          }
          const std::string s = *e.value<std::string>();
          if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end())
            P.add(line_of(e), fmt::format("output.{}[{}]", key, i),
                  fmt::format("expected one of \"svg\" \"png\" \"pdf\", found \"{}\"{}", s, toml_text::suggestion(s, allowed)));
          out.push_back(s);
        }
      };
      strings("plots", output.plots, {"svg", "png", "pdf"});
      strings("histograms", output.histograms, {});
      if (auto n = get_number(P, *ot, "output", "overlay_limit", false, line_of(*on))) {
        if (*n < 0 || std::floor(*n) != *n) P.add(line_of(*ot->get("overlay_limit")), "output.overlay_limit", fmt::format("expected a whole number >= 0, found {}", *n));
        else output.overlay_limit = static_cast<std::size_t>(*n);
      }
    } else {
      P.add(line_of(*on), "output", "expected a table [output]");
    }
  }
  return output;
}

/// [[case]]: named cases, each a table of ship-file keys and values.
std::vector<NamedCase> read_cases(Problems& P, const toml::table& root) {
  std::vector<NamedCase> named;
  if (const toml::node* cn = root.get("case")) {
    const toml::array* arr = cn->as_array();
    if (!arr || !arr->is_array_of_tables()) {
      P.add(line_of(*cn), "case", "expected [[case]] tables (an array of tables, with double brackets)");
    } else {
      std::set<std::string> names;
      for (std::size_t i = 0; i < arr->size(); ++i) {
        const toml::table& ct = *arr->get(i)->as_table();
        const std::string prefix = fmt::format("case[{}]", i);
        check_keys(P, ct, prefix, {"name", "set", "description"});
        NamedCase nc;
        nc.line = line_of(ct);
        nc.name = get_string(P, ct, prefix, "name", true, nc.line).value_or(fmt::format("case {}", i + 1));
        if (nc.name.empty()) P.add(nc.line, prefix + ".name", "must not be empty");
        if (!names.insert(nc.name).second)
          P.add(ct.get("name") ? line_of(*ct.get("name")) : nc.line, prefix + ".name", fmt::format("the case name \"{}\" is used twice", nc.name));
        get_string(P, ct, prefix, "description", false, nc.line);
        if (const toml::node* sn = ct.get("set")) {
          if (const toml::table* s = sn->as_table()) flatten(P, *s, "", nc.overrides);
          else P.add(line_of(*sn), prefix + ".set", fmt::format("expected a table of ship-file keys and values, found {}", type_name(*sn)));
        }
        named.push_back(std::move(nc));
      }
    }
  }
  return named;
}

/// [[grid]]: one table per axis, values or start/stop/step.
std::vector<GridAxis> read_grid(Problems& P, const toml::table& root, const toml::table& base_table) {
  std::vector<GridAxis> axes;
  if (const toml::node* gn = root.get("grid")) {
    const toml::array* arr = gn->as_array();
    if (!arr || !arr->is_array_of_tables()) {
      P.add(line_of(*gn), "grid", "expected [[grid]] tables, one per axis (double brackets)");
    } else {
      for (std::size_t i = 0; i < arr->size(); ++i) {
        const toml::table& gt = *arr->get(i)->as_table();
        const std::string prefix = fmt::format("grid[{}]", i);
        check_keys(P, gt, prefix, {"key", "values", "start", "stop", "step", "unit"});
        GridAxis ax;
        ax.line = line_of(gt);
        const auto key = get_string(P, gt, prefix, "key", true, ax.line);
        if (!key) continue;
        ax.key = *key;
        std::string why;
        const auto path = parse_path(ax.key, why);
        const int key_line = line_of(*gt.get("key"));
        if (!path) {
          P.add(key_line, prefix + ".key", why);
          continue;
        }
        const auto unit = get_string(P, gt, prefix, "unit", false, ax.line);
        if (unit && !dimension_of(*unit))
          P.add(line_of(*gt.get("unit")), prefix + ".unit", fmt::format("unknown unit \"{}\"", *unit));
        // The base value's unit when the key is a quantity there.
        std::string value_unit = unit.value_or("");
        if (value_unit.empty())
          if (const toml::node* b = get_path(base_table, *path); b && b->is_string())
            if (auto q = split_quantity(*b->value<std::string>())) value_unit = q->second;
        auto add_number = [&](double v, int line) {
          const double rounded = std::stod(fmt::format("{:.12g}", v));
          if (value_unit.empty()) ax.values.push_back(make_override(ax.key, *path, toml::value<double>(rounded), line));
          else ax.values.push_back(make_override(ax.key, *path, toml::value<std::string>(fmt::format("{} {}", rounded, value_unit)), line));
        };
        const toml::node* values = gt.get("values");
        const bool range = gt.get("start") || gt.get("stop") || gt.get("step");
        if (values && range) {
          P.add(line_of(*values), prefix + ".values", "give either values or start, stop and step, not both");
        } else if (values) {
          const toml::array* va = values->as_array();
          if (!va) {
            P.add(line_of(*values), prefix + ".values", fmt::format("expected an array of values, found {}", type_name(*values)));
          } else if (va->empty()) {
            P.add(line_of(*values), prefix + ".values", fmt::format("empty grid: {} has no values, so the study would have no cases", ax.key));
          } else {
            for (std::size_t k = 0; k < va->size(); ++k) {
              const toml::node& e = *va->get(k);
              if (e.is_number() && !value_unit.empty()) add_number(*e.value<double>(), line_of(e));
              else ax.values.push_back(make_override(ax.key, *path, e, line_of(e)));
            }
          }
        } else if (range) {
          const auto start = get_number(P, gt, prefix, "start", true, ax.line);
          const auto stop = get_number(P, gt, prefix, "stop", true, ax.line);
          const auto step = get_number(P, gt, prefix, "step", true, ax.line);
          if (start && stop && step) {
            const int step_line = line_of(*gt.get("step"));
            if (*step == 0) {
              P.add(step_line, prefix + ".step", "must not be 0");
            } else if ((*stop - *start) / *step < -1e-9) {
              P.add(step_line, prefix + ".step",
                    fmt::format("empty grid: from {} a step of {} never reaches {}", *start, *step, *stop));
            } else {
              const double n = std::floor((*stop - *start) / *step + 1e-9);
              if (n >= 100000) P.add(step_line, prefix + ".step", fmt::format("{} values; at most 100000 per axis", n + 1));
              else
                for (int k = 0; k <= static_cast<int>(n); ++k) add_number(*start + k * *step, step_line);
            }
          }
        } else {
          P.add(ax.line, prefix + ".values", "missing; give values = [...] or start, stop and step");
        }
        axes.push_back(std::move(ax));
      }
    }
  }
  return axes;
}

/// The same problem in many cases (a grid over a bad key) once, with the number of
/// other cases that have it.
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
      if ((sd_percent || hwp) && !mean && b && b->is_number() && *b->value<double>() == 0) continue;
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
      if (b->is_number()) base_value = b->value<double>();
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

/// [monte_carlo]: count, seed and the sampled inputs (patterns expanded against the base
/// table). False when the study has no [monte_carlo].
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
        const auto v = cn->value<double>();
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

}  // namespace

// ---------------------------------------------------------------------------------------

Study parse_study(std::string_view text, const std::string& name, const std::filesystem::path& directory) {
  Problems P(name);
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    P.add(static_cast<int>(e.source().begin.line), "", std::string("not valid TOML: ") + std::string(e.description()));
    P.throw_if_any();
  }
  Study study;
  study.file = name;
  check_keys(P, root, "", {"study", "options", "maneuvers", "case", "grid", "monte_carlo", "output"});

  // [study]
  const toml::table* st = root["study"].as_table();
  if (!st) {
    if (root.get("study")) P.add(line_of(*root.get("study")), "study", "expected a table [study]");
    else P.add(0, "study", "missing section [study] (title and base ship file)");
    P.throw_if_any();
  }
  const int st_line = line_of(*st);
  check_keys(P, *st, "study", {"title", "base", "description"});
  study.title = get_string(P, *st, "study", "title", true, st_line).value_or("");
  study.description = get_string(P, *st, "study", "description", false, st_line).value_or("");
  const auto base = get_string(P, *st, "study", "base", true, st_line);
  if (!base) P.throw_if_any();

  // The base ship file, read by the loader as it is.
  study.base_file = *base;
  std::filesystem::path base_path(*base);
  if (base_path.is_relative()) base_path = directory / base_path;
  study.base_path = base_path;
  const std::string base_name = base_path.lexically_normal().string();
  std::ifstream in(base_path, std::ios::binary);
  if (!in) {
    P.add(st->get("base") ? line_of(*st->get("base")) : st_line, "study.base",
          fmt::format("cannot open the base ship file {} (does it exist and is it readable?)", base_name));
    P.throw_if_any();
  }
  std::ostringstream base_text_stream;
  base_text_stream << in.rdbuf();
  const std::string base_text = base_text_stream.str();
  const ShipFile base_file = [&] {
    try {
      return parse_ship_file(base_text, base_name);
    } catch (const InputError& e) {  // the base file's problems, as they are, after the study's
      for (const auto& p : e.problems()) P.add(p);
      P.throw_if_any();
      throw;
    }
  }();
  study.warnings = base_file.warnings;
  study.ship_title = base_file.ship.title;
  study.display = base_file.ship.display;
  study.length = base_file.ship.particulars.length_between_perpendiculars;
  study.approach_speed = base_file.ship.approach_speed;
  study.fingerprint = fingerprint(text, base_text);
  toml::table base_table = toml::parse(base_text, base_name);

  Context c;
  c.study_name = name;
  c.base_name = base_name;
  c.study_root = &root;
  c.base = &base_file;
  for (const auto& w : base_file.warnings) c.base_warnings.push_back(strip_location(w, base_name));

  // [maneuvers]: replaces the base file's.
  if (const toml::node* m = root.get("maneuvers")) {
    if (!m->is_table()) P.add(line_of(*m), "maneuvers", "expected a table [maneuvers] (as in a ship file)");
    else {
      base_table.insert_or_assign("maneuvers", *m->as_table());
      c.study_maneuvers = true;
    }
  }
  c.base_table = &base_table;

  read_options(P, root, c);
  study.output = read_output(P, root);
  const std::vector<NamedCase> named = read_cases(P, root);
  const std::vector<GridAxis> axes = read_grid(P, root, base_table);
  std::vector<Sampled> sampled;
  const bool monte_carlo = read_monte_carlo(P, root, base_table, study, sampled);
  if (monte_carlo && (!named.empty() || !axes.empty()))
    P.add(line_of(*root.get("monte_carlo")), "monte_carlo",
          "a Monte-Carlo study cannot also have [[case]] or [[grid]] (run them as separate studies)");
  // A Monte-Carlo study with problems above is not sampled; named cases and grid points
  // are still built, so that their problems are reported together with those above.
  if (monte_carlo) P.throw_if_any();

  // Every case, validated before any runs.
  std::vector<InputProblem> problems;
  auto add_case = [&](const std::string& cname, CaseRole role, const std::vector<Override>& ov) {
    study.cases.push_back(build_case(c, study.cases.size(), cname, role, ov, problems));
  };
  if (monte_carlo) {
    study.kind = "monte_carlo";
    auto sampled_override = [&](const Sampled& s, double v) {
      if (s.unit.empty()) return make_override(s.key, s.path, toml::value<double>(v), s.line);
      return make_override(s.key, s.path, toml::value<std::string>(fmt::format("{} {}", v, s.unit)), s.line);
    };
    for (const Sampled& s : sampled) {
      const std::string u = s.unit.empty() ? "" : " " + s.unit;
      study.sampling.push_back(s.normal ? fmt::format("{}: normal, mean {}{}, sd {}{}", s.key, s.mean, u, s.spread, u)
                                        : fmt::format("{}: uniform, {}{} to {}{}", s.key, s.lo, u, s.hi, u));
    }
    std::vector<Override> nominal;
    for (const Sampled& s : sampled) nominal.push_back(sampled_override(s, s.mean));
    add_case("nominal", CaseRole::Nominal, nominal);
    if (!problems.empty()) throw InputError(problems);
    for (std::size_t k = 1; k <= study.sample_count; ++k) {
      StudyRandom rng(*study.seed, k);
      std::vector<Override> ov;
      for (const Sampled& s : sampled) {
        const double v = s.normal ? s.mean + s.spread * rng.normal() : s.lo + (s.hi - s.lo) * rng.uniform();
        ov.push_back(sampled_override(s, v));
      }
      std::vector<InputProblem> sample_problems;
      study.cases.push_back(build_case(c, k, fmt::format("sample {}", k), CaseRole::Sample, ov, sample_problems));
      if (!sample_problems.empty()) {
        std::string why = "inputs rejected by the ship-file loader:";
        for (const auto& p : sample_problems) why += " " + p.key + ": " + p.message + ";";
        why.pop_back();
        study.cases.back().invalid = why;
      }
    }
  } else {
    // Grid points (row-major: the first axis varies slowest), crossed with the named cases.
    double total = std::max<std::size_t>(named.size(), 1);
    for (const GridAxis& ax : axes) total *= static_cast<double>(ax.values.size());
    if (total > 1e6) {
      P.add(axes.empty() ? 0 : axes.front().line, "grid", fmt::format("{:.0f} cases; at most 1000000", total));
      P.throw_if_any();
    }
    std::vector<std::vector<const Override*>> points{{}};
    for (const GridAxis& ax : axes) {
      std::vector<std::vector<const Override*>> next;
      for (const auto& p : points)
        for (const Override& v : ax.values) {
          next.push_back(p);
          next.back().push_back(&v);
        }
      points = std::move(next);
    }
    auto point_name = [](const std::vector<const Override*>& p) {
      std::string s;
      for (const Override* o : p) {
        if (!s.empty()) s += ", ";
        s += o->path.back().name + "=" + o->input.text;
      }
      return s;
    };
    if (named.empty() && axes.empty()) {
      study.kind = "base";
      add_case("base", CaseRole::Base, {});
    } else if (axes.empty()) {
      study.kind = "cases";
      for (const NamedCase& nc : named) add_case(nc.name, CaseRole::Named, nc.overrides);
    } else if (named.empty()) {
      study.kind = "grid";
      for (const auto& p : points) {
        std::vector<Override> ov;
        for (const Override* o : p) ov.push_back(make_override(o->key, o->path, o->value(), o->line));
        add_case(point_name(p), CaseRole::Grid, ov);
      }
    } else {
      study.kind = "cases x grid";
      for (const NamedCase& nc : named)
        for (const auto& p : points) {
          std::vector<Override> ov;
          for (const Override& o : nc.overrides) ov.push_back(make_override(o.key, o.path, o.value(), o.line));
          for (const Override* o : p) ov.push_back(make_override(o->key, o->path, o->value(), o->line));
          add_case(nc.name + ": " + point_name(p), CaseRole::Named, ov);
        }
    }
  }
  if (P.any() || !problems.empty()) {
    std::vector<InputProblem> all = P.list();
    for (auto& p : once_each(problems)) all.push_back(std::move(p));
    throw InputError(all);
  }
  return study;
}

Study load_study_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{path.string(), 0, "", "cannot open the study file (does it exist and is it readable?)"}});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_study(text.str(), path.string(), path.parent_path());
}

}  // namespace shipman
