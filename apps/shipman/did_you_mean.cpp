#include "did_you_mean.hpp"

#include <cctype>
#include <fmt/format.h>
#include <string_view>
#include <vector>

#include "shipman/core/nearest_name.hpp"

namespace shipman::cli {
namespace {

/// Every name of the options of `app` ("-o", "--output", ...), help included.
std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options()) {
    for (const auto& s : o->get_snames()) names.push_back("-" + s);
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
  }
  return names;
}

/// "-0.6,0.6,0.05", "-20": a value, not an option.
bool is_negative_number(std::string_view t) {
  return t.size() > 1 && (std::isdigit(static_cast<unsigned char>(t[1])) || t[1] == '.');
}

}  // namespace

std::string usage_suggestions(const CLI::App& app, int argc, const char* const* argv) {
  std::string out;
  const CLI::App* current = &app;
  std::string where = "shipman";
  bool in_subcommand = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view token = argv[i];
    if (token == "--") break;  // the rest are positionals
    if (token.size() > 1 && token[0] == '-' && !is_negative_number(token)) {
      const std::string name(token.substr(0, token.find('=')));
      const std::vector<std::string> known = option_names(*current);
      if (std::find(known.begin(), known.end(), name) == known.end())
        out += fmt::format("shipman: unknown option \"{}\" for {}{}\n", name, where,
                           did_you_mean(name, known, short_name_distance(name)));
      continue;
    }
    if (in_subcommand) continue;  // a positional or an option's value
    std::vector<std::string> subcommands;
    for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; })) {
      subcommands.push_back(s->get_name());
      if (s->get_name() == token) current = s;
    }
    if (current == &app) {
      const std::string hint = did_you_mean(token, subcommands, short_name_distance(token));
      out += fmt::format("shipman: unknown subcommand \"{}\"{}\n", token,
                         hint.empty() ? fmt::format("; the subcommands are {}", fmt::join(subcommands, ", ")) : hint);
      break;
    }
    where = current->get_name();
    in_subcommand = true;
  }
  return out;
}

}  // namespace shipman::cli
