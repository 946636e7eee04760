// A shard's files read as untrusted input (docs/bad-input.md, "Shards and merge", D11 and
// N11): `shipman merge` opens only regular files inside the shard directories it was given,
// of bounded size, and writes its output set outside all of them.

#include "study_shards.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "shipman/core/errors.hpp"
#include "shipman/study/results.hpp"

namespace shipman {
namespace fs = std::filesystem;

namespace {

/// True when `path` is `root` or below it (both absolute and resolved).
bool inside(const fs::path& root, const fs::path& path) {
  auto r = root.begin(), p = path.begin();
  for (; r != root.end(); ++r, ++p)
    if (p == path.end() || *r != *p) return r->empty() && std::next(r) == root.end();  // a trailing "/"
  return true;
}

fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path out = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : out;
}

/// The common case, cheaply (three lstat for a case's results.json, not a resolution of
/// every component of the path): no component of `relative` is ".", ".." or a symlink,
/// and the file is a regular file, so dir / relative lies inside dir.
bool plainly_inside(const fs::path& dir, const fs::path& relative) {
  fs::path at = dir;
  fs::file_status st;
  for (const auto& part : relative) {
    if (part.empty() || part == "." || part == "..") return false;
    at /= part;
    std::error_code ec;
    st = fs::symlink_status(at, ec);
    if (ec || !fs::exists(st) || fs::is_symlink(st)) return false;
  }
  return fs::is_regular_file(st);
}

}  // namespace

namespace study_shards {

fs::path resolved_directory(const fs::path& dir) { return resolved(dir); }

fs::path checked_file(const fs::path& dir, const fs::path& relative, const std::string& named_by,
                      const fs::path* root_given) {
  const fs::path path = dir / relative;
  auto bad = [&](const std::string& why) { return InputError({{path.string(), 0, "", why}}); };
  if (relative.is_absolute() || relative.empty())
    throw bad(fmt::format("{}: an absolute or empty path; merge reads only files inside the shard directory {}", named_by,
                          dir.string()));
  if (plainly_inside(dir, relative)) return path;
  const fs::path root = root_given ? *root_given : resolved(dir), target = resolved(path);
  if (!inside(root, target))
    throw bad(fmt::format("{} names a file outside the shard directory {} (it resolves to {}); merge reads only files "
                          "inside the shard directories",
                          named_by, dir.string(), target.string()));
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (ec || !fs::exists(st))
    throw bad(fmt::format("cannot open: no such file ({} names it: the shard's cases/ must stay beside its study.json)", named_by));
  if (!fs::is_regular_file(st)) throw bad(fmt::format("not a regular file ({} names it)", named_by));
  return path;
}

std::string read_bounded(const fs::path& path, std::uintmax_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{path.string(), 0, "", "cannot open"}});
  std::string text;
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > limit)
    throw InputError({{path.string(), 0, "",
                       fmt::format("{} bytes; at most {} MiB are read (split the study into more shards)", size, limit >> 20)}});
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {  // bounded even when the size changes while read
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit)
      throw InputError({{path.string(), 0, "", fmt::format("more than {} MiB; at most that is read", limit >> 20)}});
  }
  if (in.bad()) throw InputError({{path.string(), 0, "", "read error"}});
  return text;
}

void check_json_depth(const std::string& text, const std::string& source) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError({{source, 0, "",
                           fmt::format("arrays and objects nested more than {} deep (at byte {}); shipman writes at most 5",
                                       kMaxJsonDepth, i)}});
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace study_shards

StudyResults parse_study_json(const std::string& text, const std::string& source) {
  study_shards::check_json_depth(text, source);
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError({{source, 0, "", std::string("not valid JSON: ") + e.what()}});
  }
  return study_results_from_json(j, source);
}

StudyResults read_study_shard(const fs::path& dir) {
  const fs::path path = study_shards::checked_file(dir, "study.json", "the shard directory (is it the output of `shipman study`?)");
  StudyResults shard = parse_study_json(study_shards::read_bounded(path, study_shards::kMaxStudyJsonBytes), path.string());
  // Every file the merged study.json will name is there, inside the shard.
  const fs::path root = study_shards::resolved_directory(dir);
  for (const CaseResult& c : shard.cases)
    if (!c.results_file.empty())
      (void)study_shards::checked_file(dir, c.results_file, fmt::format("{} (case {} \"{}\")", path.string(), c.index, c.name),
                                       &root);
  return shard;
}

void check_merge_output(const std::vector<std::string>& dirs, const fs::path& out) {
  const fs::path o = resolved(out);
  for (const auto& dir : dirs) {
    const fs::path d = resolved(dir);
    if (inside(d, o))
      throw OutputError(fmt::format("cannot write {}: it is {} being merged; the merged set replaces its output directory "
                                    "whole, so give one outside every shard",
                                    out.string(), o == d ? "one of the shard directories (" + dir + ")"
                                                         : "inside the shard directory " + dir));
    if (inside(o, d))
      throw OutputError(fmt::format("cannot write {}: it holds the shard directory {} being merged, and the merged set "
                                    "replaces its output directory whole; give one outside every shard",
                                    out.string(), dir));
  }
}

}  // namespace shipman
