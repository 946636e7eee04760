#include "standard_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

namespace shipman::cli {
namespace {
int first_error = 0;  // errno of the first failed write, 0 if none (or none known)
bool failed = false;
}  // namespace

void print(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), stdout) == text.size()) return;
  if (!failed) first_error = errno;
  failed = true;
}

int finish_standard_output(int code) {
  errno = 0;
  std::cout.flush();  // with stdio sync, this flushes stdout: a buffered failure shows here
  const bool stream_ok = std::cout && !std::ferror(stdout);
  const int stream_error = errno;
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int flush_error = errno;
  if (!failed) first_error = !stream_ok ? stream_error : !flushed ? flush_error : 0;
  if (stream_ok && flushed && !failed) return code;
  std::cerr << "shipman: cannot write standard output"
            << (first_error ? std::string(": ") + std::strerror(first_error) : std::string())
            << "; what was printed is incomplete\n";
  return 3;  // cannot write output
}

}  // namespace shipman::cli
