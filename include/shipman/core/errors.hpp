#pragma once
/// The error kinds of shipman (docs/conventions.md, "Errors"):
/// - InputError: bad input data. Carries every problem found in one file, each naming
///   the file, line, key, what was expected and what was found.
/// - numerical failures are not exceptions: they are a maneuver's status
///   (shipman/maneuver/simulator.hpp, `RunStatus`), so the rest of a run completes.
/// - bugs are assertions.

#include <stdexcept>
#include <string>
#include <vector>

namespace shipman {

/// One problem in an input: where it is and what is wrong.
struct InputProblem {
  std::string file;     ///< path as given by the user ("" when not from a file)
  int line = 0;         ///< 1-based line, 0 when unknown
  std::string key;      ///< dotted key, e.g. "steering.rate"
  std::string message;  ///< "expected ..., found ..."
};

/// Formats a problem as "FILE:LINE: KEY: MESSAGE".
std::string format_problem(const InputProblem& p);

/// Bad input. what() lists every problem, one per line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputProblem> problems);
  const std::vector<InputProblem>& problems() const { return problems_; }

 private:
  std::vector<InputProblem> problems_;
};

/// Failure to write an output file (directory missing, disk full...).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shipman
