#pragma once
#include <filesystem>
#include <string_view>

namespace shipman {

/// Writes `content` to `path` atomically: to a temporary file in the same directory,
/// flushed, then renamed over `path`. On any failure the temporary is removed, `path`
/// is left as it was, and OutputError is thrown naming the path and the reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace shipman
