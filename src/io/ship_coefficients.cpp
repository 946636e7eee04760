// [coefficients] of a ship file (docs/ship-file.md section 3): the identifiers of the
// monomials in any letter order, the scale, and the warnings of plausible but suspicious
// values (docs/bad-input.md). Part of the ship-file loader (io/ship_reader.hpp).

#include <fmt/format.h>
#include <set>
#include <string>
#include <vector>

#include "io/ship_reader.hpp"
#include "io/toml_text.hpp"
#include "shipman/model/published_ranges.hpp"

namespace shipman::ship_reader {
namespace {

using toml_reader::section;
using toml_text::line_of;
using units::Dimension;

std::vector<std::string> coefficient_names() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < kCoefficientCount; ++i)
    names.emplace_back(coefficient_name(static_cast<Coef>(i)));
  return names;
}

/// Plausible-but-suspicious coefficients: warnings, not errors (docs/bad-input.md).
void plausibility_warnings(Problems& dg, const Section& s, const Coefficients& c, const std::set<Monomial>& given,
                           const RigidBody& rigid_body, double scale) {
  auto present = [&](Coef k) { return given.count(monomial_of(k)) > 0; };
  for (const ImplausibleMagnitude& w : implausible_magnitudes(c, rigid_body))
    dg.warn(s.key_line(monomial_name(w.monomial)), s.key(monomial_name(w.monomial)),
            magnitude_warning(w, scale));
  // Signs every conventional hull with a stern rudder has, in docs/conventions.md's axes.
  struct Sign {
    Coef k;
    int sign;
    const char* why;
  };
  for (const Sign& g : {Sign{Coef::YV, -1, "sway damping: a drifting hull is pushed back"},
                        Sign{Coef::NR, -1, "yaw damping: a turning hull is slowed"},
                        Sign{Coef::YD, 1, "a port rudder angle (+) pushes the stern to starboard (+Y)"},
                        Sign{Coef::ND, -1, "a port rudder angle (+) turns the bow to port (-N)"},
                        Sign{Coef::XU, -1, "surge damping: the resistance grows with speed"}}) {
    if (!present(g.k) || c[g.k] == 0 || (c[g.k] > 0) == (g.sign > 0)) continue;
    dg.warn(s.key_line(coefficient_name(g.k)), s.key(coefficient_name(g.k)),
            fmt::format("{} {} 0 is unusual ({}); in published sets it is {}; a sign typed wrong makes "
                        "the prediction nonsense",
                        coefficient_name(g.k), g.sign < 0 ? ">" : "<", g.why, g.sign < 0 ? "negative" : "positive"));
  }
}

/// The hint for an identifier that names no monomial: the same letters as a valid
/// identifier first (another case, another order), else the nearest 1965 identifier.
std::string identifier_hint(const std::string& key) {
  std::string upper = key;
  for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (upper != key && parse_identifier(upper).monomial) return fmt::format(" (did you mean \"{}\"?)", upper);
  // A stray letter among the variables ("YVVRQ"): the term its variables name, in the
  // order written, before any other spelling (YVVV is nearer "YVVRQ" but another term).
  // Letters of DOT point to the mass terms instead.
  const bool dot_like = upper.find_first_of("OT") != std::string::npos;
  if (!dot_like && upper.size() > 1 && (upper[0] == 'X' || upper[0] == 'Y' || upper[0] == 'N')) {
    std::string kept(1, upper[0]);
    for (std::size_t i = 1; i < upper.size(); ++i)
      if (std::string_view("UVRD0").find(upper[i]) != std::string_view::npos) kept += upper[i];
    if (kept.size() > 1 && parse_identifier(kept).monomial) return fmt::format(" (did you mean \"{}\"?)", kept);
  }
  return toml_text::suggestion(key, coefficient_names());
}

}  // namespace

void read_coefficients(Reader& r) {
  Section s = section(r.d, r.top, r.root, "coefficients", true);
  Coefficients& c = abkowitz_data(r).coefficients;
  const toml::table* table = s.present() ? r.root["coefficients"].as_table() : nullptr;
  // In file order, so that the problems are too.
  std::vector<std::pair<int, std::string>> keys;
  if (table)
    for (auto&& [k, n] : *table) keys.emplace_back(static_cast<int>(k.source().begin.line), std::string(k.str()));
  std::sort(keys.begin(), keys.end());
  std::map<Monomial, std::pair<std::string, int>> first_written;
  for (const auto& [line, key] : keys) {
    s.allow(key);
    const ParsedIdentifier id = parse_identifier(key);
    if (!id.monomial) {
      // A known kind of mistake is explained; a misspelling gets the nearest identifier.
      const std::string hint = id.problem.starts_with("degree") ? "" : identifier_hint(key);
      r.d.add(line, s.key(key), hint.empty() ? fmt::format("unknown key: {}", id.problem) : "unknown key" + hint);
      continue;
    }
    const Monomial& m = *id.monomial;
    if (const auto seen = first_written.find(m); seen != first_written.end()) {
      r.d.add(line, s.key(key),
              fmt::format("{} (line {}) and {} (line {}) are the same term, {} times {}; give it once",
                          seen->second.first, seen->second.second, key, line, m.equation, monomial_text(m)));
      continue;
    }
    first_written[m] = {key, line};
    if (auto v = s.number(key, false)) {
      c.at(m) = *v * r.scale;
      r.given.insert(m);
      r.written_as[m] = key;
      const std::string canonical = "coefficients." + monomial_name(m);
      if (canonical != s.key(key)) r.d.key_lines[canonical] = line;
    }
  }
  s.finish();
  if (!s.present()) return;
  for (const Coef k : {Coef::XUDOT, Coef::YVDOT, Coef::NRDOT})
    if (!r.given.count(monomial_of(k)))
      r.d.add(s.line(), s.key(coefficient_name(k)), "missing; the mass matrix needs it (a positive number)");
  plausibility_warnings(r.d, s, c, r.given, abkowitz_data(r).rigid_body, r.scale);
}

}  // namespace shipman::ship_reader
