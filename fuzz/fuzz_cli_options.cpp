// libFuzzer target: the command line of `shipman predict`, `imo` and `check` (CLI11
// parsing, the option checks, validate() and the work bounds), through the program's own
// main() (apps/shipman/main.cpp compiled with main renamed). The input is the arguments
// after the ship file, one per line. Nothing is written: -o/--output and `study`/`merge`
// are not given, standard output goes to /dev/null. The maneuvers are bounded: with
// SHIPMAN_MEMORY_LIMIT_GB=0.0005 (500 kB of histories) anything longer than a few
// thousand samples is refused before it runs. Exit 70 (internal error) is a bug: abort.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int shipman_main(int argc, char** argv);

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("SHIPMAN_MEMORY_LIMIT_GB", "0.0005", 1);
  if (!std::freopen("/dev/null", "w", stdout)) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0') return -1;
    if (c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(c);
    }
  }
  args.push_back(current);
  if (args.size() > 24) return -1;
  static const char* const kCommands[] = {"predict", "imo", "check"};
  const std::string command = kCommands[size % 3];
  for (const auto& a : args)  // nothing written, nothing but these commands
    if (a.rfind("-o", 0) == 0 || a.rfind("--o", 0) == 0 || a == "study" || a == "merge" || a.rfind("--ou", 0) == 0)
      return -1;
  std::vector<std::string> argv_text = {"shipman", command, SHIPMAN_SOURCE_DIR "/data/ships/mariner.toml"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int code = shipman_main(static_cast<int>(argv_text.size()), argv.data());
  if (code == 70) std::abort();  // "internal error, please report" reached from input
  return 0;
}
