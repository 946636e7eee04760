#pragma once
/// Where an output came from (docs/results.md "provenance"): the shipman version, the
/// date, the input file with its SHA-256, and the command line. Every output records it:
/// report.txt, report.html, results.json and study.json.

#include <string>
#include <string_view>

namespace shipman {

struct Provenance {
  std::string shipman_version;   ///< shipman_version()
  std::string date_utc;          ///< ISO 8601, "2026-12-15T02:40:00Z" (provenance_date_utc())
  std::string input_file;        ///< the ship (or study) file as given; empty: none
  std::string input_sha256;      ///< its SHA-256 in hex, of the bytes read; empty: not known
  std::string command_line;      ///< the command that made the output; empty: the library
};

/// The version of this shipman: the CMake project version, its one source.
std::string_view shipman_version();

/// SHA-256 of `bytes`, 64 lower-case hex digits (Nettle).
std::string sha256_hex(std::string_view bytes);

/// The date outputs carry: SOURCE_DATE_EPOCH (seconds since 1970, UTC) when the
/// environment sets it to a whole number, so that outputs can be reproduced byte for
/// byte; otherwise now. ISO 8601 in UTC, to the second.
std::string provenance_date_utc();

/// Records the command line of this process (the CLI calls it once, first thing), for
/// current_provenance(). A library that never calls it records none.
void record_command_line(std::string line);

/// The version, the date and the recorded command line; the input is the caller's to fill.
Provenance current_provenance();

/// argv as one line a shell reads back: each argument with characters other than
/// letters, digits and -_./=:,+@% quoted in single quotes.
std::string command_line_of(int argc, const char* const* argv);

}  // namespace shipman
