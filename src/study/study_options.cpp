#include "study/study_options.hpp"

#include <string>

#include "io/toml_text.hpp"

namespace shipman::study_detail {

using toml_text::line_of;

void read_options(Problems& P, const toml::table& root, StudyOptions& c) {
  if (const toml::node* on = root.get("options")) {
    if (const toml::table* ot = on->as_table()) {
      if (const toml::node* cl = ot->get("classic")) {
        if (const std::string why = apply_option(c.options, c.interpolation_set, "classic", *cl); !why.empty())
          P.add(line_of(*cl), "options.classic", why);
      }
      for (auto&& [k, n] : *ot) {
        c.nodes[std::string(k.str())] = &n;
        if (k.str() == "classic") continue;
        if (const std::string why = apply_option(c.options, c.interpolation_set, std::string(k.str()), n); !why.empty())
          P.add(line_of(n), "options." + std::string(k.str()), why);
      }
    } else {
      P.add(line_of(*on), "options", "expected a table [options]");
    }
  }
}

}  // namespace shipman::study_detail
