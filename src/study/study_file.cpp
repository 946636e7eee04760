// The study file (docs/study.md): the reader. It reads [study], the base ship file,
// [maneuvers], [options], [output], the variations ([[case]], [[grid]], [monte_carlo]) and
// builds every case before anything runs.
//
// A case is made by applying its overrides to the parsed TOML table of the base ship file
// and reading the result with the ship-file loader itself (study_cases.cpp), so each
// override key and value is checked exactly as in a ship file. Key paths: io/toml_path.cpp;
// options: study_options.cpp; Monte-Carlo: monte_carlo.cpp; random numbers:
// study_random.cpp; the TOML reading helpers shared with ship files: io/toml_reader.hpp.

#include "shipman/core/provenance.hpp"
#include "shipman/study/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "io/toml_reader.hpp"
#include "io/toml_text.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/io/ship_file.hpp"
#include "study/monte_carlo.hpp"
#include "study/study_cases.hpp"
#include "study/study_options.hpp"
#include "io/toml_path.hpp"

namespace shipman {

const char* case_role_name(CaseRole role) { return name_of(role).data(); }  // a literal: NUL-terminated

namespace {

using namespace study_detail;
using toml_reader::check_keys;
using toml_reader::get_number;
using toml_reader::get_string;
using toml_text::line_of;
using toml_text::type_name;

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
          const double rounded = std::strtod(fmt::format("{:.12g}", v).c_str(), nullptr);  // no throw below DBL_MIN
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
              if (e.is_number() && !value_unit.empty()) add_number(*toml_text::number_of(e), line_of(e));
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

/// [study]: title, description and the base ship file (as written). Throws when there is
/// no [study] or no base.
std::string read_study_table(Problems& P, const toml::table& root, Study& study) {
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
  return *base;
}

/// The base ship file: its name in messages, its text, and the loader's reading of it.
struct BaseFile {
  std::string name;
  std::string text;
  ShipFile file;
};

/// The base ship file, read by the loader as it is (relative to `directory`); its
/// problems, after the study's, are thrown.
BaseFile read_base_file(Problems& P, const toml::table& root, Study& study, const std::filesystem::path& directory) {
  const toml::table& st = *root["study"].as_table();
  std::filesystem::path base_path(study.base_file);
  if (base_path.is_relative()) base_path = directory / base_path;
  study.base_path = base_path;
  BaseFile base;
  base.name = base_path.lexically_normal().string();
  std::ifstream in(base_path, std::ios::binary);
  if (!in) {
    P.add(st.get("base") ? line_of(*st.get("base")) : line_of(st), "study.base",
          fmt::format("cannot open the base ship file {} (does it exist and is it readable?)", base.name));
    P.throw_if_any();
  }
  std::ostringstream text;
  text << in.rdbuf();
  base.text = text.str();
  try {
    base.file = parse_ship_file(base.text, base.name);
  } catch (const InputError& e) {  // the base file's problems, as they are, after the study's
    for (const auto& p : e.problems()) P.add(p);
    P.throw_if_any();
    throw;
  }
  return base;
}

/// What the study has of its base ship: title, units, L, u0, the fingerprint and digests.
void describe_base(Study& study, std::string_view text, const BaseFile& base) {
  study.warnings = base.file.warnings;
  study.ship_title = base.file.ship.title;
  study.display = base.file.ship.display;
  study.length = base.file.ship.particulars.length_between_perpendiculars;
  study.approach_speed = base.file.ship.approach_speed;
  study.fingerprint = fingerprint(text, base.text);
  study.file_sha256 = sha256_hex(text);
  study.base_sha256 = sha256_hex(base.text);
}

/// A point of the study: a named case, a grid point, or a named case at a grid point.
struct Point {
  std::string name;
  CaseRole role;
  std::vector<Override> overrides;
};

/// The grid's points as overrides, row-major (the first axis varies slowest).
std::vector<std::vector<const Override*>> grid_points(const std::vector<GridAxis>& axes) {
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
  return points;
}

/// The points: named cases, grid points, or both crossed; sets the study's kind. Throws
/// when they would be more than a million.
std::vector<Point> study_points(Problems& P, Study& study, const std::vector<NamedCase>& named,
                                const std::vector<GridAxis>& axes) {
  double total = std::max<std::size_t>(named.size(), 1);
  for (const GridAxis& ax : axes) total *= static_cast<double>(ax.values.size());
  if (total > 1e6) {
    P.add(axes.empty() ? 0 : axes.front().line, "grid", fmt::format("{:.0f} cases; at most 1000000", total));
    P.throw_if_any();
  }
  const auto points = grid_points(axes);
  auto point_name = [](const std::vector<const Override*>& p) {
    std::string s;
    for (const Override* o : p) {
      if (!s.empty()) s += ", ";
      s += o->path.back().name + "=" + o->input.text;
    }
    return s;
  };
  auto copies = [](std::vector<Override>& ov, const auto& from) {
    for (const auto& o : from) ov.push_back(make_override(o.key, o.path, o.value(), o.line));
  };
  std::vector<Point> out;
  study.kind = named.empty() && axes.empty() ? "base" : axes.empty() ? "cases" : named.empty() ? "grid" : "cases x grid";
  if (axes.empty()) {
    for (const NamedCase& nc : named) out.push_back({nc.name, CaseRole::Named, nc.overrides});
    return out;
  }
  const std::vector<NamedCase> alone{{"", 0, {}}};  // the grid without named cases
  for (const NamedCase& nc : named.empty() ? alone : named)
    for (const auto& p : points) {
      std::vector<Override> ov;
      copies(ov, nc.overrides);
      for (const Override* o : p) ov.push_back(make_override(o->key, o->path, o->value(), o->line));
      if (named.empty()) out.push_back({point_name(p), CaseRole::Grid, std::move(ov)});
      else out.push_back({nc.name + ": " + point_name(p), CaseRole::Named, std::move(ov)});
    }
  return out;
}

/// Builds the cases in order, each validated, and tells the observer after each.
struct CaseBuilder {
  const Context& c;
  Study& study;
  const Problems& P;
  const StudyLoadObserver& observer;
  std::vector<InputProblem> problems;
  std::size_t total_cases = 0;  // known before the cases are built

  void built() {
    if (study.cases.size() == 1 && observer.first_case && problems.empty() && !P.any() &&
        study.cases.front().invalid.empty())
      observer.first_case(study, total_cases);
    if (observer.progress) observer.progress(study.cases.size(), total_cases);
  }
  void add(const std::string& name, CaseRole role, const std::vector<Override>& ov) {
    study.cases.push_back(build_case(c, study.cases.size(), name, role, ov, problems));
    built();
  }
  /// A Monte-Carlo sample: a case whose inputs the loader rejects is kept as invalid.
  void add_sample(const std::string& name, const std::vector<Override>& ov) {
    std::vector<InputProblem> sample_problems;
    study.cases.push_back(build_case(c, study.cases.size(), name, CaseRole::Sample, ov, sample_problems));
    if (!sample_problems.empty()) {
      std::string why = "inputs rejected by the ship-file loader:";
      for (const auto& p : sample_problems) why += " " + p.key + ": " + p.message + ";";
      why.pop_back();
      study.cases.back().invalid = why;
    }
    built();
  }
};

/// Monte-Carlo around each point (docs/study.md section 3.4): the kind, the bounds, no key
/// both set by a point and sampled, the sampling lines of the report; the number of cases.
std::size_t check_monte_carlo(Problems& P, const toml::table& root, Study& study, std::vector<Point>& points,
                              const std::vector<Sampled>& sampled) {
  const bool combined = !points.empty();
  if (!combined) points.push_back({"", CaseRole::Base, {}});
  study.kind = combined ? "monte_carlo x " + study.kind : "monte_carlo";
  const double total = static_cast<double>(points.size()) * (static_cast<double>(study.sample_count) + 1);
  if (total > 1e6)
    P.add(line_of(*root.get("monte_carlo")), "monte_carlo.count",
          fmt::format("{} points x ({} samples + the nominal case) = {:.0f} cases; at most 1000000", points.size(),
                      study.sample_count, total));
  for (const Sampled& s : sampled)
    for (const Point& pt : points)
      if (std::any_of(pt.overrides.begin(), pt.overrides.end(), [&](const Override& o) { return o.key == s.key; })) {
        P.add(s.line, s.key,
              fmt::format("sampled by [monte_carlo] and set by {} \"{}\": a key is either set by the cases and grid or "
                          "sampled around them, not both",
                          pt.role == CaseRole::Grid ? "the grid point" : "the case", pt.name));
        break;
      }
  P.throw_if_any();
  for (const Sampled& s : sampled) {
    const std::string u = s.unit.empty() ? "" : " " + s.unit;
    study.sampling.push_back(s.normal ? fmt::format("{}: normal, mean {}{}, sd {}{}", s.key, s.mean, u, s.spread, u)
                                      : fmt::format("{}: uniform, {}{} to {}{}", s.key, s.lo, u, s.hi, u));
  }
  return static_cast<std::size_t>(total);
}

/// The nominal case and `count` samples per point, sample k drawing from
/// StudyRandom(seed, k) at every point (common random numbers).
void build_monte_carlo(CaseBuilder& b, const std::vector<Point>& points, const std::vector<Sampled>& sampled) {
  auto sampled_override = [&](const Sampled& s, double v) {
    if (s.unit.empty()) return make_override(s.key, s.path, toml::value<double>(v), s.line);
    return make_override(s.key, s.path, toml::value<std::string>(fmt::format("{} {}", v, s.unit)), s.line);
  };
  for (const Point& pt : points) {
    const std::string prefix = pt.name.empty() ? "" : pt.name + ": ";
    auto with_point = [&](std::vector<Override> drawn) {
      std::vector<Override> ov;
      for (const Override& o : pt.overrides) ov.push_back(make_override(o.key, o.path, o.value(), o.line));
      for (Override& o : drawn) ov.push_back(std::move(o));
      return ov;
    };
    std::vector<Override> nominal;
    for (const Sampled& s : sampled) nominal.push_back(sampled_override(s, s.mean));
    b.add(prefix + "nominal", CaseRole::Nominal, with_point(std::move(nominal)));
    if (!b.problems.empty()) break;
    for (std::size_t k = 1; k <= b.study.sample_count; ++k) {
      StudyRandom rng(*b.study.seed, k);
      std::vector<Override> ov;
      for (const Sampled& s : sampled) {
        const double v = s.normal ? s.mean + s.spread * rng.normal() : s.lo + (s.hi - s.lo) * rng.uniform();
        ov.push_back(sampled_override(s, v));
      }
      b.add_sample(fmt::format("{}sample {}", prefix, k), with_point(std::move(ov)));
    }
  }
}

}  // namespace

Study parse_study(std::string_view text, const std::string& name, const std::filesystem::path& directory,
                  const StudyLoadObserver& observer) {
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
  study.base_file = read_study_table(P, root, study);
  const BaseFile base = read_base_file(P, root, study, directory);
  describe_base(study, text, base);
  toml::table base_table = toml::parse(base.text, base.name);
  study.coefficient_scale = base_table["model"]["coefficient_scale"].value<double>().value_or(1.0);

  Context c;
  c.study_name = name;
  c.base_name = base.name;
  c.study_root = &root;
  c.base = &base.file;
  for (const auto& w : base.file.warnings) c.base_warnings.push_back(strip_location(w, base.name));
  // [maneuvers]: replaces the base file's.
  if (const toml::node* m = root.get("maneuvers")) {
    if (!m->is_table()) P.add(line_of(*m), "maneuvers", "expected a table [maneuvers] (as in a ship file)");
    else {
      base_table.insert_or_assign("maneuvers", *m->as_table());
      c.study_maneuvers = true;
    }
  }
  c.base_table = &base_table;

  read_options(P, root, c.options);
  study.output = read_output(P, root);
  const std::vector<NamedCase> named = read_cases(P, root);
  const std::vector<GridAxis> axes = read_grid(P, root, base_table);
  std::vector<Sampled> sampled;
  const bool monte_carlo = read_monte_carlo(P, root, base_table, study, sampled);
  // A Monte-Carlo study with problems above is not sampled; named cases and grid points
  // are still built, so that their problems are reported together with those above.
  if (monte_carlo) P.throw_if_any();

  // Every case, validated before any runs.
  std::vector<Point> points = study_points(P, study, named, axes);
  CaseBuilder b{c, study, P, observer, {}, 0};
  if (monte_carlo) {
    b.total_cases = check_monte_carlo(P, root, study, points, sampled);
    build_monte_carlo(b, points, sampled);
  } else if (points.empty()) {
    b.total_cases = 1;
    b.add("base", CaseRole::Base, {});
  } else {
    b.total_cases = points.size();
    for (const Point& pt : points) b.add(pt.name, pt.role, pt.overrides);
  }
  if (P.any() || !b.problems.empty()) {
    std::vector<InputProblem> all = P.list();
    for (auto& p : once_each(b.problems)) all.push_back(std::move(p));
    throw InputError(all);
  }
  return study;
}

Study load_study_file(const std::filesystem::path& path, const StudyLoadObserver& observer) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{path.string(), 0, "", "cannot open the study file (does it exist and is it readable?)"}});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_study(text.str(), path.string(), path.parent_path(), observer);
}

}  // namespace shipman
