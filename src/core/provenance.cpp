#include "shipman/core/provenance.hpp"

#include <nettle/sha2.h>

#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <utility>
#include <fmt/format.h>

#ifndef SHIPMAN_VERSION
#error "SHIPMAN_VERSION must be defined by the build (the CMake project version)"
#endif

namespace shipman {

std::string_view shipman_version() { return SHIPMAN_VERSION; }

std::string sha256_hex(std::string_view bytes) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  std::uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, SHA256_DIGEST_SIZE, digest);
  std::string hex;
  hex.reserve(2 * SHA256_DIGEST_SIZE);
  for (const std::uint8_t b : digest) hex += fmt::format("{:02x}", b);
  return hex;
}

std::string provenance_date_utc() {
  std::int64_t seconds = std::chrono::duration_cast<std::chrono::seconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count();
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
    std::int64_t value = 0;
    const char* end = epoch + std::char_traits<char>::length(epoch);
    const auto [ptr, ec] = std::from_chars(epoch, end, value);
    if (ec == std::errc() && ptr == end && value >= 0) seconds = value;
  }
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm utc{};
  gmtime_r(&t, &utc);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday,
                     utc.tm_hour, utc.tm_min, utc.tm_sec);
}

namespace {
std::string& recorded_command_line() {
  static std::string line;
  return line;
}
}  // namespace

void record_command_line(std::string line) { recorded_command_line() = std::move(line); }

Provenance current_provenance() {
  Provenance p;
  p.command_line = recorded_command_line();
  p.shipman_version = std::string(shipman_version());
  p.date_utc = provenance_date_utc();
  return p;
}

std::string command_line_of(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    const std::string_view arg = argv[i];
    bool plain = !arg.empty();
    for (const char c : arg)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || std::string_view("-_./=:,+@%").find(c) != std::string_view::npos))
        plain = false;
    if (i) line += ' ';
    if (plain) {
      line += arg;
    } else {
      line += '\'';
      for (const char c : arg) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
      line += '\'';
    }
  }
  return line;
}

}  // namespace shipman
