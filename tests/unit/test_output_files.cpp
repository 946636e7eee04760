// Output files (core/atomic_file.hpp) and the history CSV's pieces (io/history_csv.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <vector>

#include "../support/temp_dir.hpp"
#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/io/history_csv.hpp"

namespace fs = std::filesystem;
using namespace shipman;
using shipman::test::TempDir;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr fs::perms kMode644 =
    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read;

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// A content of `pieces` pieces, piece k being "<name>:k\n".
PiecewiseContent numbered(const std::string& name, std::size_t pieces) {
  return {pieces, [name](std::size_t k, std::string& text) { text += name + ":" + std::to_string(k) + "\n"; }};
}

std::string numbered_text(const std::string& name, std::size_t pieces) {
  std::string text;
  for (std::size_t k = 0; k < pieces; ++k) text += name + ":" + std::to_string(k) + "\n";
  return text;
}

Trajectory sample_trajectory(std::size_t n) {
  Trajectory t;
  for (std::size_t i = 0; i < n; ++i) {
    Sample s;
    s.t = 0.5 * static_cast<double>(i);
    s.x.u = 7.7 - 1e-4 * static_cast<double>(i);
    s.x.v = 0.01 * std::sin(0.01 * static_cast<double>(i));
    s.x.r = 1e-3 * std::cos(0.02 * static_cast<double>(i));
    s.x.psi = 1e-3 * static_cast<double>(i);
    s.x.x0 = 3.9 * static_cast<double>(i);
    s.x.y0 = -0.2 * static_cast<double>(i);
    s.rudder = 0.61;
    t.push(s);
  }
  return t;
}

}  // namespace

TEST(OutputFiles, PiecesAreWrittenInOrder) {
  TempDir dir;
  OutputFiles out;
  std::vector<std::pair<fs::path, PiecewiseContent>> files{
      {dir.path / "a.txt", numbered("a", 1)},
      {dir.path / "b.txt", numbered("b", 257)},
      {dir.path / "empty.txt", numbered("e", 0)},
      {dir.path / "c.txt", numbered("c", 3)}};
  out.add(files);
  EXPECT_EQ(entries(dir.path).size(), 4u) << "the temporaries, before commit";
  out.commit();
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"a.txt", "b.txt", "c.txt", "empty.txt"}));
  EXPECT_EQ(read(dir.path / "a.txt"), numbered_text("a", 1));
  EXPECT_EQ(read(dir.path / "b.txt"), numbered_text("b", 257));
  EXPECT_EQ(read(dir.path / "c.txt"), numbered_text("c", 3));
  EXPECT_EQ(read(dir.path / "empty.txt"), "");
  EXPECT_EQ(fs::status(dir.path / "b.txt").permissions() & fs::perms::all, kMode644);
}

TEST(OutputFiles, EachPieceIsRenderedOnceInOrderOnTheCallingThread) {
  TempDir dir;
  std::vector<std::size_t> rendered;
  const std::thread::id caller = std::this_thread::get_id();
  PiecewiseContent recorded{50, [&](std::size_t k, std::string& text) {
                              EXPECT_EQ(std::this_thread::get_id(), caller);
                              EXPECT_TRUE(text.empty()) << "each piece starts from an empty buffer";
                              rendered.push_back(k);
                              text += std::string(10000, static_cast<char>('a' + k % 26));
                            }};
  OutputFiles out;
  out.add({{dir.path / "big.txt", recorded}});
  out.commit();
  std::vector<std::size_t> expected(50);
  for (std::size_t k = 0; k < expected.size(); ++k) expected[k] = k;
  EXPECT_EQ(rendered, expected);
  const std::string text = read(dir.path / "big.txt");
  ASSERT_EQ(text.size(), 500000u);
  for (std::size_t k = 0; k < 50; ++k) EXPECT_EQ(text[10000 * k + 9999], static_cast<char>('a' + k % 26)) << k;
}

TEST(OutputFiles, NothingIsReplacedBeforeCommitAndAnUncommittedSetLeavesNoTrace) {
  TempDir dir;
  write_file_atomically(dir.path / "report.txt", "previous\n");
  write_file_atomically(dir.path / "plot.png", "previous plot\n");
  {
    OutputFiles out;
    out.add(dir.path / "report.txt", "new\n");
    out.add({{dir.path / "spiral.csv", numbered("s", 10)}});
    std::ofstream(out.reserve(dir.path / "plot.png")) << "new plot\n";
    EXPECT_EQ(read(dir.path / "report.txt"), "previous\n");
    EXPECT_EQ(read(dir.path / "plot.png"), "previous plot\n");
  }  // destroyed uncommitted: a failed run
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"plot.png", "report.txt"}));
  EXPECT_EQ(read(dir.path / "report.txt"), "previous\n");
  EXPECT_EQ(read(dir.path / "plot.png"), "previous plot\n");
}

TEST(OutputFiles, ARendererThatThrowsFailsTheWholeSet) {
  TempDir dir;
  write_file_atomically(dir.path / "a.txt", "previous a\n");
  write_file_atomically(dir.path / "b.txt", "previous b\n");
  OutputFiles out;
  out.add(dir.path / "first.txt", "1\n");
  PiecewiseContent failing{100, [](std::size_t k, std::string& text) {
                             if (k == 37) throw std::runtime_error("piece 37 failed");
                             text += "x";
                           }};
  std::vector<std::pair<fs::path, PiecewiseContent>> files{{dir.path / "a.txt", numbered("a", 5)},
                                                           {dir.path / "b.txt", failing},
                                                           {dir.path / "c.txt", numbered("c", 5)}};
  try {
    out.add(files);
    FAIL() << "expected the renderer's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "piece 37 failed");
  }
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"a.txt", "b.txt"})) << "no temporary left";
  EXPECT_EQ(read(dir.path / "a.txt"), "previous a\n");
  EXPECT_EQ(read(dir.path / "b.txt"), "previous b\n");
  out.commit();  // the failed set was emptied: nothing to rename
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(OutputFiles, AWriteThatFailsIsNamedAndReplacesNothing) {
  TempDir dir;
  write_file_atomically(dir.path / "a.txt", "previous a\n");
  write_file_atomically(dir.path / "big.txt", "previous big\n");
  OutputFiles out;
  out.add(dir.path / "a.txt", "new a\n");
  // A file-size limit makes write() fail with EFBIG (its signal ignored), as a full disk would.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 64 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  std::string message;
  try {
    out.add({{dir.path / "big.txt", {20, [](std::size_t, std::string& text) { text += std::string(10000, 'x'); }}}});
  } catch (const OutputError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous_handler);
  EXPECT_NE(message.find("cannot write " + (dir.path / "big.txt").string() + ": write: File too large"),
            std::string::npos)
      << message;
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"a.txt", "big.txt"})) << "no temporary left";
  EXPECT_EQ(read(dir.path / "a.txt"), "previous a\n");
  EXPECT_EQ(read(dir.path / "big.txt"), "previous big\n");
}

TEST(OutputFiles, AFileThatCannotBeCreatedIsNamedAndTheOthersAreRemoved) {
  TempDir dir;
  OutputFiles out;
  out.add(dir.path / "first.txt", "1\n");
  const fs::path second = dir.path / "missing" / "second.txt";  // (root writes into read-only ones)
  try {
    out.add(second, "2\n");
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + second.string() + ": create: No such file or directory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(entries(dir.path).empty()) << "first.txt's temporary is removed";
}

TEST(OutputFiles, ACommitThatCannotRenameSaysSoAndReplacesNothing) {
  TempDir dir;
  write_file_atomically(dir.path / "a.txt", "previous a\n");
  write_file_atomically(dir.path / "plot.png", "previous plot\n");
  fs::create_directory(dir.path / "report.txt");  // a directory where the file should go
  fs::create_directory(dir.path / "report.txt" / "inside");
  OutputFiles out;
  out.add(dir.path / "a.txt", "new a\n");
  std::ofstream(out.reserve(dir.path / "plot.png")) << "new plot\n";
  out.add(dir.path / "report.txt", "text\n");
  try {
    out.commit();
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("report.txt: rename: "), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"a.txt", "plot.png", "report.txt"})) << "no temporary left";
  EXPECT_EQ(read(dir.path / "a.txt"), "previous a\n");
  EXPECT_EQ(read(dir.path / "plot.png"), "previous plot\n");
  EXPECT_TRUE(fs::is_directory(dir.path / "report.txt"));
}

TEST(OutputFiles, AReservedFileWrittenBySomeoneElseJoinsTheSet) {
  TempDir dir;
  write_file_atomically(dir.path / "plot.png", "previous plot\n");
  OutputFiles out;
  out.add(dir.path / "report.txt", "report\n");
  const fs::path temporary = out.reserve(dir.path / "plot.png");
  EXPECT_EQ(temporary.parent_path(), dir.path) << "beside its target, so the rename stays in one directory";
  EXPECT_NE(temporary.filename(), "plot.png");
  EXPECT_TRUE(fs::is_regular_file(temporary));
  EXPECT_EQ(read(temporary), "") << "created empty";
  EXPECT_EQ(fs::status(temporary).permissions() & fs::perms::all, kMode644);
  {
    std::ofstream writer(temporary, std::ios::binary | std::ios::trunc);  // as a PLplot driver opens it
    writer << "\x89PNG new plot\n";
  }
  EXPECT_EQ(read(dir.path / "plot.png"), "previous plot\n") << "nothing replaced before commit";
  out.commit();
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"plot.png", "report.txt"}));
  EXPECT_EQ(read(dir.path / "plot.png"), "\x89PNG new plot\n");
  EXPECT_EQ(read(dir.path / "report.txt"), "report\n");
  EXPECT_EQ(fs::status(dir.path / "plot.png").permissions() & fs::perms::all, kMode644);
}

TEST(OutputFiles, AReservedFileLeftUnwrittenReplacesItsTargetWithAnEmptyFile) {
  TempDir dir;
  write_file_atomically(dir.path / "plot.pdf", "previous\n");
  OutputFiles out;
  out.reserve(dir.path / "plot.pdf");
  out.commit();
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"plot.pdf"});
  EXPECT_EQ(read(dir.path / "plot.pdf"), "");
}

TEST(OutputFiles, AReservedFileThatIsGoneAtCommitFailsTheSetBeforeAnyRename) {
  TempDir dir;
  write_file_atomically(dir.path / "a.txt", "previous a\n");
  write_file_atomically(dir.path / "plot.svg", "previous plot\n");
  OutputFiles out;
  out.add(dir.path / "a.txt", "new a\n");
  fs::remove(out.reserve(dir.path / "plot.svg"));  // its writer removed it, say after failing
  try {
    out.commit();
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + (dir.path / "plot.svg").string() +
                                         ": rename: No such file or directory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(entries(dir.path), (std::vector<std::string>{"a.txt", "plot.svg"})) << "no temporary left";
  EXPECT_EQ(read(dir.path / "a.txt"), "previous a\n");
  EXPECT_EQ(read(dir.path / "plot.svg"), "previous plot\n");
}

TEST(OutputFiles, AReservationThatCannotBeCreatedIsNamedAndEmptiesTheSet) {
  TempDir dir;
  OutputFiles out;
  out.add(dir.path / "first.txt", "1\n");
  const fs::path target = dir.path / "missing" / "plot.png";
  try {
    out.reserve(target);
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + target.string() + ": create: No such file or directory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(entries(dir.path).empty()) << "first.txt's temporary is removed";
}

TEST(HistoryCsv, ThePiecesMakeTheWholeText) {
  for (std::size_t rows : {std::size_t{0}, std::size_t{1}, std::size_t{1023}, std::size_t{1024}, std::size_t{1025},
                           std::size_t{5000}}) {
    const Trajectory t = sample_trajectory(rows);
    const std::string whole = history_csv(t);
    const PiecewiseContent content = history_csv_pieces(t);
    std::string joined;
    for (std::size_t k = 0; k < content.pieces; ++k) content.render(k, joined);
    EXPECT_EQ(joined, whole) << rows << " rows";
    EXPECT_EQ(static_cast<std::size_t>(std::count(whole.begin(), whole.end(), '\n')), rows + 1) << "header + rows";
  }
  EXPECT_EQ(history_csv(sample_trajectory(1)).substr(0, 6), "t [s],");
}
