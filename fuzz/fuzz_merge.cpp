// libFuzzer target: the reader of a shard's study.json (docs/bad-input.md, "Shards and
// merge"), which `shipman merge` treats as untrusted input, then the merge of what it
// read with itself and with a copy of its other half. Bad input must end in
// shipman::InputError; what reads must write back and read again the same, and merge.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "shipman/core/errors.hpp"
#include "shipman/study/results.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  shipman::StudyResults shard;
  try {
    shard = shipman::parse_study_json(text, "fuzz/study.json");
  } catch (const shipman::InputError&) {
    return 0;  // the expected answer to bad input
  }
  // What was read writes back as study.json and reads again the same.
  const std::string again = shipman::study_json(shard).dump(1);
  if (shipman::study_json(shipman::parse_study_json(again, "again/study.json")).dump(1) != again) __builtin_trap();
  // Merged: alone (complete or cases missing), and twice (every case twice).
  for (std::size_t copies : {1, 2}) {
    std::vector<std::pair<std::string, shipman::StudyResults>> shards(copies, {"fuzz/study.json", shard});
    try {
      const shipman::StudyResults merged = shipman::merge_study_results(shards);
      if (!merged.complete()) __builtin_trap();
      (void)shipman::summary_csv(merged);
      (void)shipman::study_report(merged);
    } catch (const shipman::InputError&) {
    }
  }
  return 0;
}
