// `shipman merge` reads shards as untrusted input (issue 24 item 4: D11, N11;
// docs/bad-input.md, "Shards and merge"): case indices the study has, names and roles of
// the study's case, results files inside the shard, bounded counts, strings and depth.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#include "shipman/core/errors.hpp"
#include "shipman/study/results.hpp"

namespace shipman {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

/// Shard `index` of 2 of a Monte-Carlo study of 3 samples (cases 0 "nominal", 1 to 3
/// "sample K"), as `shipman study --shard index/2` writes its study.json.
StudyResults shard(unsigned index) {
  StudyResults r;
  r.title = "test";
  r.kind = "monte_carlo";
  r.fingerprint = "0123456789abcdef";
  r.length = 160.93;
  r.approach_speed = 7.7;
  r.seed = 42;
  r.sample_count = 3;
  r.total_cases = 4;
  r.shard_index = index;
  r.shard_count = 2;
  for (std::size_t i = index; i < 4; i += 2) {
    CaseResult c;
    c.index = i;
    c.name = i == 0 ? "nominal" : "sample " + std::to_string(i);
    c.role = i == 0 ? CaseRole::Nominal : CaseRole::Sample;
    c.status = "ok";
    c.inputs.push_back({"coefficients.YV", "-1160", -1160.0, ""});
    c.metrics.emplace_back("turn_+35_tactical_diameter_m", 600.0 + static_cast<double>(i));
    c.results_file = "cases/000" + std::to_string(i) + "_" + (i == 0 ? "nominal" : "sample_" + std::to_string(i)) + "/results.json";
    r.cases.push_back(std::move(c));
  }
  return r;
}

/// The message of the InputError that reading `j` throws ("" when it reads).
std::string read_problem(const ordered_json& j) {
  try {
    (void)study_results_from_json(j, "s1/study.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Shard 1's study.json with case 0 of it (case 1) changed by `edit`.
template <class Edit>
std::string forged(Edit edit) {
  ordered_json j = study_json(shard(1));
  edit(j["cases"][0]);
  return read_problem(j);
}

TEST(MergeShards, AGenuineShardReadsBack) {
  for (unsigned i : {0u, 1u}) EXPECT_EQ(read_problem(study_json(shard(i))), "");
  const StudyResults back = study_results_from_json(study_json(shard(1)), "s1/study.json");
  EXPECT_EQ(back.cases.at(1).results_file, "cases/0003_sample_3/results.json");
}

TEST(MergeShards, AResultsFileOtherThanTheCasesOwnIsRefused) {
  for (const char* path : {"../../../../../../etc/passwd", "/etc/passwd", "cases/0001_sample_1/../../../x/results.json",
                           "cases/0003_sample_3/results.json", "study.json"}) {
    const std::string m = forged([&](ordered_json& c) { c["results_file"] = path; });
    EXPECT_NE(m.find("s1/study.json: cases[0].results_file: not a shipman study.json: expected "
                     "\"cases/0001_sample_1/results.json\""),
              std::string::npos)
        << path << ": " << m;
  }
  EXPECT_EQ(forged([](ordered_json& c) { c["results_file"] = ""; }), "");  // a case that wrote none
}

TEST(MergeShards, CaseIndicesTheStudyDoesNotHaveAreRefused) {
  // D11: 10^12, -1 and 1.5 were accepted (1.5 read as 1, -1 as 2^64 - 1).
  for (const ordered_json& index : {ordered_json(1000000000000ull), ordered_json(-1), ordered_json(1.5), ordered_json(4),
                                    ordered_json("1"), ordered_json(nullptr)}) {
    const std::string m = forged([&](ordered_json& c) { c["index"] = index; });
    EXPECT_NE(m.find("cases[0].index: not a shipman study.json: expected a whole number from 0 to 3, found"),
              std::string::npos)
        << index.dump() << ": " << m;
  }
  // Case 2 is the other shard's (index % 2 == 0).
  const std::string m = forged([](ordered_json& c) {
    c["index"] = 2;
    c["name"] = "sample 2";
    c["results_file"] = "";
  });
  EXPECT_NE(m.find("case 2 is not in shard 1/2"), std::string::npos) << m;
}

TEST(MergeShards, NamesAndRolesOtherThanTheStudysCaseAreRefused) {
  std::string m = forged([](ordered_json& c) { c["name"] = "sample 2"; });
  EXPECT_NE(m.find("case 1 of this Monte-Carlo study (3 samples per point) is the sample \"sample 1\" of role sample; "
                   "found \"sample 2\""),
            std::string::npos)
      << m;
  m = forged([](ordered_json& c) { c["role"] = "nominal"; });
  EXPECT_NE(m.find("found \"sample 1\" of role nominal"), std::string::npos) << m;
  ordered_json j = study_json(shard(1));
  j["kind"] = "grid";
  for (auto& c : j["cases"]) c["role"] = "case";
  EXPECT_NE(read_problem(j).find("cases[0]: not a shipman study.json: a study of kind \"grid\" has no case of role case named "
                                 "\"sample 1\""),
            std::string::npos)
      << read_problem(j);
  for (auto& c : j["cases"]) c["role"] = "grid";
  EXPECT_EQ(read_problem(j), "");
  j["kind"] = "base";
  EXPECT_NE(read_problem(j).find("a study of kind \"base\" has no case of role grid"), std::string::npos) << read_problem(j);
  m = forged([](ordered_json& c) { c["role"] = "admin"; });
  EXPECT_NE(m.find("unknown case role \"admin\""), std::string::npos) << m;
  m = forged([](ordered_json& c) { c["status"] = "pwned"; });
  EXPECT_NE(m.find("cases[0].status: not a shipman study.json: expected \"ok\", \"failed\" or \"invalid\""), std::string::npos) << m;
}

TEST(MergeShards, CountsStringsAndNumbersAreBounded) {
  ordered_json j = study_json(shard(1));
  j["total_cases"] = 1000001;
  EXPECT_NE(read_problem(j).find("total_cases: not a shipman study.json: expected a whole number from 0 to 1000000"),
            std::string::npos);
  j = study_json(shard(1));
  j["total_cases"] = 6;  // not 1 point x (3 samples + nominal)
  EXPECT_NE(read_problem(j).find("6 cases are not a whole number of points"), std::string::npos) << read_problem(j);
  j = study_json(shard(1));
  j["cases"].push_back(j["cases"][0]);
  j["cases"].push_back(j["cases"][0]);
  j["cases"].push_back(j["cases"][0]);  // 5 cases of a study of 4
  EXPECT_NE(read_problem(j).find("cases: not a shipman study.json: 5 entries; at most 4"), std::string::npos) << read_problem(j);
  j = study_json(shard(1));
  j["shard"]["index"] = 2;
  EXPECT_NE(read_problem(j).find("shard.index: not a shipman study.json: expected a whole number from 0 to 1"), std::string::npos);
  j = study_json(shard(1));
  j["title"] = std::string(70000, 'x');
  EXPECT_NE(read_problem(j).find("title: not a shipman study.json: a string of 70000 bytes; at most 65536"), std::string::npos);
  EXPECT_NE(forged([](ordered_json& c) { c["metrics"]["turn_+35_tactical_diameter_m"] = "600"; })
                .find("expected a finite number or null, found \"600\""),
            std::string::npos);
  EXPECT_NE(forged([](ordered_json& c) { c["inputs"] = ordered_json::object(); }).find("cases[0].inputs: not a shipman study.json: expected an array"),
            std::string::npos);
  j = study_json(shard(1));
  j["kind"] = "grid; rm -rf";
  EXPECT_NE(read_problem(j).find("unknown study kind"), std::string::npos);
  // Nesting: the text is refused before it is parsed.
  std::string deep = R"({"shipman_study_version": 1, "title": )";
  for (int i = 0; i < 100000; ++i) deep += '[';
  try {
    (void)parse_study_json(deep, "deep/study.json");
    ADD_FAILURE() << "a 100000-deep study.json was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep/study.json: arrays and objects nested more than 64 deep"), std::string::npos)
        << e.what();
  }
}

TEST(MergeShards, MergeRefusesTwoCasesOfOneNameAndPointNamesThatDisagree) {
  std::vector<std::pair<std::string, StudyResults>> shards{{"s0", shard(0)}, {"s1", shard(1)}};
  EXPECT_EQ(merge_study_results(shards).cases.size(), 4u);
  auto message = [&] {
    try {
      merge_study_results(shards);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Around points: "P: nominal" and "Q: sample 1" are of one point, so one name.
  for (auto& [source, s] : shards) {
    s.kind = "monte_carlo x cases";
    for (auto& c : s.cases) c.name = (c.index == 1 ? "Q: " : "P: ") + c.name;
  }
  EXPECT_NE(message().find("case 1 \"Q: sample 1\" is of the point of case 0, whose name starts \"P: \""), std::string::npos)
      << message();
  shards = {{"s0", shard(0)}, {"s1", shard(1)}};
  for (auto& [source, s] : shards) {
    s.kind = "cases";
    for (auto& c : s.cases) c.name = "same";
  }
  EXPECT_NE(message().find("s0: cases[2]: case 2 is named \"same\" as case 0: a study's case names are unique"),
            std::string::npos)
      << message();
  // A forged shard of many duplicates: the message lists 20 problems and counts the rest.
  shards = {{"s0", shard(0)}, {"s1", shard(1)}};
  for (int i = 0; i < 1000; ++i) shards.push_back({"s0 again", shard(0)});
  const std::string m = message();
  EXPECT_NE(m.find("and 1980 more problems"), std::string::npos) << m.substr(0, 400);
  EXPECT_LT(m.size(), 5000u);
}

// ---------------------------------------------------------------------------------------
// The files of a shard directory.

struct ShardDir : ::testing::Test {
  fs::path root;
  void SetUp() override {
    root = fs::temp_directory_path() / ("shipman_merge_test_" + std::to_string(::getpid()));
    fs::remove_all(root);
    for (unsigned i : {0u, 1u}) {
      const fs::path d = root / ("s" + std::to_string(i));
      for (const auto& c : shard(i).cases) {
        fs::create_directories(d / fs::path(c.results_file).parent_path());
        std::ofstream(d / c.results_file) << "{}";
      }
      std::ofstream(d / "study.json") << study_json(shard(i)).dump(1);
    }
    std::ofstream(root / "outside.json") << "{}";
  }
  void TearDown() override { fs::remove_all(root); }
  std::string read_problem(const fs::path& dir) const {
    try {
      (void)read_study_shard(dir);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string output_problem(const fs::path& out) const {
    try {
      check_merge_output({(root / "s0").string(), (root / "s1").string()}, out);
    } catch (const OutputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ShardDir, AGenuineShardIsRead) {
  EXPECT_EQ(read_problem(root / "s1"), "");
  EXPECT_EQ(read_study_shard(root / "s1").cases.size(), 2u);
}

TEST_F(ShardDir, ASymlinkOutOfTheShardIsRefused) {
  const fs::path file = root / "s1" / "cases" / "0001_sample_1" / "results.json";
  fs::remove(file);
  fs::create_symlink(root / "outside.json", file);
  EXPECT_NE(read_problem(root / "s1").find("names a file outside the shard directory"), std::string::npos)
      << read_problem(root / "s1");
  // A symlinked case directory, and study.json itself.
  fs::remove_all(root / "s1" / "cases" / "0001_sample_1");
  fs::create_symlink(root, root / "s1" / "cases" / "0001_sample_1");
  EXPECT_NE(read_problem(root / "s1").find("outside the shard directory"), std::string::npos);
  fs::remove(root / "s0" / "study.json");
  fs::create_symlink(root / "s1" / "study.json", root / "s0" / "study.json");
  EXPECT_NE(read_problem(root / "s0").find("s0/study.json: the shard directory (is it the output of `shipman study`?) names a "
                                           "file outside the shard directory"),
            std::string::npos)
      << read_problem(root / "s0");
}

TEST_F(ShardDir, ASymlinkInsideTheShardIsFollowed) {
  const fs::path cases = root / "s1" / "cases";
  fs::rename(cases / "0001_sample_1", cases / "kept");
  fs::create_symlink("kept", cases / "0001_sample_1");
  EXPECT_EQ(read_problem(root / "s1"), "");
}

TEST_F(ShardDir, MissingCaseFilesAndSpecialFilesAreRefused) {
  fs::remove_all(root / "s1" / "cases");  // D11: merged with --no-plots, exit 0
  EXPECT_NE(read_problem(root / "s1").find("cases/0001_sample_1/results.json: cannot open: no such file"), std::string::npos)
      << read_problem(root / "s1");
  fs::create_directories(root / "s1" / "cases" / "0001_sample_1" / "results.json");
  EXPECT_NE(read_problem(root / "s1").find("not a regular file"), std::string::npos) << read_problem(root / "s1");
  EXPECT_NE(read_problem(root / "nothing").find("cannot open"), std::string::npos) << read_problem(root / "nothing");
}

TEST_F(ShardDir, TheOutputMustLieOutsideEveryShard) {
  EXPECT_EQ(output_problem(root / "merged"), "");
  EXPECT_NE(output_problem(root / "s0").find("it is one of the shard directories"), std::string::npos);
  EXPECT_NE(output_problem(root / "s0" / "." ).find("it is one of the shard directories"), std::string::npos);
  // N11: below a shard, also through "..", and through a symlink.
  EXPECT_NE(output_problem(root / "s0" / "cases" / "x").find("it is inside the shard directory"), std::string::npos)
      << output_problem(root / "s0" / "cases" / "x");
  EXPECT_NE(output_problem(root / "s1" / ".." / "s0" / "cases").find("inside the shard directory"), std::string::npos);
  fs::create_directory_symlink(root / "s0" / "cases", root / "link");
  EXPECT_NE(output_problem(root / "link" / "x").find("inside the shard directory"), std::string::npos);
  // OUT holding a shard would delete it.
  EXPECT_NE(output_problem(root).find("it holds the shard directory"), std::string::npos) << output_problem(root);
  EXPECT_EQ(output_problem(root / "s0x"), "");  // a name that only starts like a shard's
}

}  // namespace
}  // namespace shipman
