// `--set KEY=VALUE` over a ship file (shipman/io/ship_overrides.hpp). The same steps as a
// study case (src/study/study_cases.cpp): the values set in the parsed table, the table
// printed and read by the loader, and each problem moved back to where its value came
// from: the option that set it, or the line of the file.

#include "shipman/io/ship_overrides.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "io/option_values.hpp"
#include "io/toml_path.hpp"
#include "shipman/core/provenance.hpp"
#include "io/toml_text.hpp"

namespace shipman {
namespace {

using namespace toml_path;

/// VALUE as TOML ("v = VALUE"), or the string VALUE when it is not one value.
toml::table value_holder(const std::string& value) {
  try {
    toml::table t = toml::parse("v = " + value);
    if (t.size() == 1 && t.get("v")) return t;
  } catch (const toml::parse_error&) {
  }
  return toml::table{{"v", value}};
}

bool is_option(const ShipSetting& s) { return s.key.compare(0, 8, "options.") == 0 || s.key == "options"; }

/// The key of a loader problem or warning ("KEY: message" -> "KEY").
std::string key_of(const std::string& bare) { return bare.substr(0, bare.find(": ")); }

}  // namespace

ShipSetting parse_setting(std::string_view text, const std::string& option) {
  const auto bad = [&](const std::string& why) {
    return InputError({{option, 0, "", fmt::format("expected KEY=VALUE with KEY a ship-file key, e.g. "
                                                   "coefficients.NRDOT=92.7 or steering.rate=\"2 deg/s\"; "
                                                   "found \"{}\" ({})", text, why)}});
  };
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) throw bad("no =");
  ShipSetting s{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
  s.key.erase(0, s.key.find_first_not_of(" \t"));
  s.key.erase(s.key.find_last_not_of(" \t") + 1);
  if (s.key.empty()) throw bad("no KEY before =");
  std::string why;
  if (!parse_path(s.key, why)) throw bad(why);
  return s;
}

ShipFile load_ship_file(const std::filesystem::path& path, const std::vector<ShipSetting>& settings,
                        const std::string& option) {
  if (std::none_of(settings.begin(), settings.end(), [](const ShipSetting& s) { return !is_option(s); }))
    return load_ship_file(path);
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{name, 0, "", "cannot open the ship file (does it exist and is it readable?)"}});
  std::ostringstream text;
  text << in.rdbuf();
  toml::table original;  // parsed, not copied: a copy of a node has no source lines
  try {
    original = toml::parse(text.str(), name);
  } catch (const toml::parse_error&) {
    return parse_ship_file(text.str(), name);  // the loader's own message
  }
  toml::table root = toml::parse(text.str(), name);

  // The values, each leaf of a table value its own key (a table sets the keys it names).
  std::vector<std::pair<std::string, std::string>> set_keys;
  std::vector<InputProblem> problems;
  for (const ShipSetting& s : settings) {
    if (is_option(s)) continue;
    const toml::table holder = value_holder(s.value);
    toml::table one;
    std::string why;
    const auto path_of = [&](const std::string& key) { return parse_path(key, why); };
    auto set_one = [&](const std::string& key, const toml::node& v) {
      auto p = path_of(key);
      if (!p || !set_path(root, *p, v, why)) {
        problems.push_back({option, 0, key, why});
        return;
      }
      set_keys.emplace_back(key, option);
    };
    if (const toml::table* t = holder.get("v")->as_table()) for_each_value(*t, s.key, set_one);
    else set_one(s.key, *holder.get("v"));
  }
  if (!problems.empty()) throw InputError(problems);

  // Where a key of the printed table came from.
  const auto covered = [&](const std::string& key) {
    return std::any_of(set_keys.begin(), set_keys.end(), [&](const auto& s) { return key_covers(s.first, key); });
  };
  const auto line_in_file = [&](const std::string& key) {
    std::string why;
    if (auto p = parse_path(key, why))
      for (std::size_t n = p->size(); n > 0; --n)
        if (const toml::node* node = get_path(original, Path(p->begin(), p->begin() + static_cast<std::ptrdiff_t>(n))))
          return toml_text::line_of(*node);
    return 0;
  };
  const auto relocate = [&](InputProblem p) {
    if (covered(p.key)) {
      p.file = option;
      p.line = 0;
    } else {
      p.file = name;
      p.line = p.key.empty() ? 0 : line_in_file(p.key);
    }
    return p;
  };

  std::ostringstream printed;
  printed << root;
  ShipFile f;
  try {
    f = parse_ship_file(printed.str(), name);
  } catch (const InputError& e) {
    std::vector<InputProblem> moved;
    for (const InputProblem& p : e.problems()) moved.push_back(relocate(p));
    throw InputError(moved);
  }
  for (std::string& w : f.warnings) {
    const std::string bare = toml_text::strip_location(w, name);
    const InputProblem at = relocate({name, 0, key_of(bare), ""});
    w = format_problem({at.file, at.line, "", bare});
  }
  std::map<std::string, int> lines;
  for (const auto& [key, line] : f.key_lines)
    if (!covered(key))
      if (const int l = line_in_file(key)) lines[key] = l;
  f.key_lines = std::move(lines);
  f.set_keys = std::move(set_keys);
  f.sha256 = sha256_hex(text.str());  // the file as read; the values set are in the command line
  return f;
}

void apply_option_settings(PredictionOptions& options, const std::vector<ShipSetting>& settings,
                           const std::string& option) {
  std::vector<InputProblem> problems;
  bool interpolation_set = false;
  std::vector<const ShipSetting*> order;  // options.classic first: it replaces all the others
  for (const ShipSetting& s : settings)
    if (s.key == "options.classic") order.push_back(&s);
  for (const ShipSetting& s : settings)
    if (is_option(s) && s.key != "options.classic") order.push_back(&s);
  for (const ShipSetting* s : order) {
    std::string why;
    const auto p = parse_path(s->key, why);
    if (!p || p->size() != 2 || (*p)[1].index) {
      problems.push_back({option, 0, s->key, "expected options.NAME with NAME one of a study's [options] keys"});
      continue;
    }
    const toml::table holder = value_holder(s->value);
    if (why = option_values::apply_option(options, interpolation_set, (*p)[1].name, *holder.get("v")); !why.empty())
      problems.push_back({option, 0, s->key, why});
  }
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace shipman
