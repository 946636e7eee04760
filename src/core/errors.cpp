#include "shipman/core/errors.hpp"

namespace shipman {
namespace {

std::string join_problems(const std::vector<InputProblem>& problems) {
  std::string out;
  for (const auto& p : problems) {
    if (!out.empty()) out += '\n';
    out += format_problem(p);
  }
  return out;
}

}  // namespace

std::string format_problem(const InputProblem& p) {
  std::string out = p.file.empty() ? std::string("<input>") : p.file;
  if (p.line > 0) out.append(":").append(std::to_string(p.line));
  out.append(": ");
  if (!p.key.empty()) out.append(p.key).append(": ");
  out.append(p.message);
  return out;
}

InputError::InputError(std::vector<InputProblem> problems)
    : std::runtime_error(join_problems(problems)), problems_(std::move(problems)) {}

}  // namespace shipman
