// An output directory replaced as a whole (core/output_directory.hpp, docs/faults.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "../support/temp_dir.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/output_directory.hpp"

namespace fs = std::filesystem;
using namespace shipman;
using shipman::test::TempDir;

namespace {

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The names in `dir` (not recursive).
std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

/// The message of the OutputError that f() throws ("" if none).
template <class F>
std::string output_error(F f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OutputDirectory, CommitReplacesTheWholeSetAndLeavesOnlyTheLockBesideIt) {
  TempDir tmp;
  const fs::path dir = tmp.path / "out";
  {
    OutputDirectory out(dir, "test");
    write(out.staging() / "a.csv", "first a");
    write(out.staging() / "cases/0000_x/results.json", "{}");
    EXPECT_EQ(out.final_path(out.staging() / "a.csv"), dir / "a.csv");
    EXPECT_FALSE(fs::exists(dir));  // nothing in place before commit()
    out.commit();
  }
  EXPECT_EQ(read(dir / "a.csv"), "first a");
  const std::string manifest = read(dir / std::string(kOutputManifest));
  EXPECT_NE(manifest.find("\na.csv\n"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\ncases/0000_x/results.json\n"), std::string::npos) << manifest;
  {
    OutputDirectory out(dir, "test");  // a second set with other files: the first goes whole
    write(out.staging() / "b.csv", "second b");
    out.commit();
  }
  EXPECT_FALSE(fs::exists(dir / "a.csv"));
  EXPECT_FALSE(fs::exists(dir / "cases"));
  EXPECT_EQ(read(dir / "b.csv"), "second b");
  EXPECT_EQ(names(tmp.path), (std::set<std::string>{"out", ".out.lock"}));
}

TEST(OutputDirectory, WithoutCommitTheTargetIsUnchangedAndTheStagingRemoved) {
  TempDir tmp;
  const fs::path dir = tmp.path / "out";
  {
    OutputDirectory out(dir, "test");
    write(out.staging() / "a.csv", "old");
    out.commit();
  }
  {
    OutputDirectory out(dir, "test");
    write(out.staging() / "a.csv", "new, abandoned");
  }
  EXPECT_EQ(read(dir / "a.csv"), "old");
  EXPECT_EQ(names(tmp.path), (std::set<std::string>{"out", ".out.lock"}));
}

TEST(OutputDirectory, ASecondWriterOfTheSameDirectoryIsRefused) {
  TempDir tmp;
  OutputDirectory first(tmp.path / "out", "test");
  const std::string why = output_error([&] { OutputDirectory second(tmp.path / "out", "test"); });
  EXPECT_NE(why.find("another shipman run is writing it"), std::string::npos) << why;
  OutputDirectory other(tmp.path / "other", "test");  // a sibling is not locked
}

TEST(OutputDirectory, WhatAKilledRunLeftIsRemovedByTheNextRun) {
  TempDir tmp;
  write(tmp.path / ".out.staging-abc123/a.csv", "killed");
  write(tmp.path / ".out.old-def456/a.csv", "killed");
  write(tmp.path / ".other.staging-abc123/a.csv", "another directory's");
  {
    OutputDirectory out(tmp.path / "out", "test");
    out.commit();
  }
  EXPECT_EQ(names(tmp.path), (std::set<std::string>{"out", ".out.lock", ".other.staging-abc123"}));
}

TEST(OutputDirectory, AUsersFilesAreNeverReplaced) {
  TempDir tmp;
  write(tmp.path / "mine/notes.txt", "keep me");
  std::string why = output_error([&] { OutputDirectory out(tmp.path / "mine", "test"); });
  EXPECT_NE(why.find("holds notes.txt, which shipman did not write"), std::string::npos) << why;
  EXPECT_EQ(read(tmp.path / "mine/notes.txt"), "keep me");
  // Added to a set shipman wrote: refused as well.
  {
    OutputDirectory out(tmp.path / "set", "test");
    write(out.staging() / "a.csv", "a");
    out.commit();
  }
  write(tmp.path / "set/extra/file.txt", "mine");
  why = output_error([&] { OutputDirectory out(tmp.path / "set", "test"); });
  EXPECT_NE(why.find("holds extra/"), std::string::npos) << why;
  // A file where the directory goes, and the root.
  write(tmp.path / "afile", "x");
  why = output_error([&] { OutputDirectory out(tmp.path / "afile", "test"); });
  EXPECT_NE(why.find("not a directory"), std::string::npos) << why;
  EXPECT_NE(output_error([&] { OutputDirectory out("/", "test"); }), "");
  EXPECT_NE(output_error([&] { OutputDirectory out(fs::current_path(), "test"); }).find("current directory"),
            std::string::npos);
}

TEST(OutputDirectory, ASetWrittenBeforeTheManifestIsRecognizedByItsNames) {
  TempDir tmp;
  for (const char* f : {"report.txt", "results.json", "turning_+35.0.csv", "spiral.svg", "report.html",
                        ".spiral.csv.tmp-a1B2c3"})
    write(tmp.path / "old" / f, "x");
  std::string why;
  EXPECT_TRUE(replaceable_output_directory(tmp.path / "old", why)) << why;
  write(tmp.path / "old/data.csv", "a user's");
  EXPECT_FALSE(replaceable_output_directory(tmp.path / "old", why));
  EXPECT_NE(why.find("data.csv"), std::string::npos) << why;
  // Names alone, without results.json or study.json, are not a set.
  write(tmp.path / "plain/report.txt", "x");
  EXPECT_FALSE(replaceable_output_directory(tmp.path / "plain", why));
  // A study's set.
  write(tmp.path / "study/study.json", "{}");
  write(tmp.path / "study/cases/0000_a/results.json", "{}");
  write(tmp.path / "study/plots/overlay.svg", "x");
  EXPECT_TRUE(replaceable_output_directory(tmp.path / "study", why)) << why;
}
