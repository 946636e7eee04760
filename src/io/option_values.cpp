#include "io/option_values.hpp"

#include <cmath>
#include <fmt/format.h>
#include <vector>

#include "io/toml_text.hpp"
#include "shipman/io/names.hpp"
#include "shipman/prediction/validate.hpp"

namespace shipman::option_values {
namespace {

using toml_text::type_name;

const std::vector<std::string> kOptionKeys = {"classic", "integrator", "step_s", "rtol", "max_step_s",
                                              "initial_rudder", "interpolation", "events", "printed_distances"};

}  // namespace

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
    const double x = *toml_text::number_of(v);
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
  if (name == "printed_distances") return named(o.printed_distances);
  return fmt::format("unknown option{}", toml_text::suggestion(name, kOptionKeys));
}

}  // namespace shipman::option_values
