// Provenance (issue 11 item 11): version, date, ship file and its SHA-256, command line,
// integrator, in results.json and the reports (docs/results.md section 3.0).

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <regex>
#include <string>

#include "../support/reference.hpp"
#include "shipman/core/provenance.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"
#include "shipman/report/text_report.hpp"

using namespace shipman;

namespace {

/// Sets SOURCE_DATE_EPOCH for one scope and restores what was there.
class SourceDateEpoch {
 public:
  explicit SourceDateEpoch(const char* value) {
    if (const char* old = std::getenv("SOURCE_DATE_EPOCH")) old_ = old;
    if (value) setenv("SOURCE_DATE_EPOCH", value, 1);
    else unsetenv("SOURCE_DATE_EPOCH");
  }
  ~SourceDateEpoch() {
    if (old_) setenv("SOURCE_DATE_EPOCH", old_->c_str(), 1);
    else unsetenv("SOURCE_DATE_EPOCH");
  }

 private:
  std::optional<std::string> old_;
};

}  // namespace

TEST(Provenance, Sha256MatchesTheFipsVectors) {
  // FIPS 180-2, appendix B.1 and the empty message.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Provenance, DateHonoursSourceDateEpoch) {
  {
    SourceDateEpoch e("0");
    EXPECT_EQ(provenance_date_utc(), "1970-01-01T00:00:00Z");
  }
  {
    SourceDateEpoch e("1700000000");
    EXPECT_EQ(provenance_date_utc(), "2023-11-14T22:13:20Z");
  }
  const std::regex iso(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)");
  for (const char* ignored : {static_cast<const char*>(nullptr), "", "yesterday", "-5", "12abc"}) {
    SourceDateEpoch e(ignored);
    const std::string now = provenance_date_utc();
    EXPECT_TRUE(std::regex_match(now, iso)) << now;
    EXPECT_GT(now, std::string("2024")) << "SOURCE_DATE_EPOCH=" << (ignored ? ignored : "(unset)");
  }
}

TEST(Provenance, CommandLineQuotesWhatAShellWouldSplit) {
  const char* argv[] = {"shipman", "predict", "my ship.toml", "-o", "out/dir", "--set", "ship.title=it's"};
  EXPECT_EQ(command_line_of(7, argv),
            "shipman predict 'my ship.toml' -o out/dir --set 'ship.title=it'\\''s'");
}

TEST(Provenance, PredictionRecordsVersionDateFileAndIntegrator) {
  SourceDateEpoch e("1700000000");
  const ShipFile f = load_ship_file(test::mariner_path());
  EXPECT_EQ(f.sha256.size(), 64u);
  PredictionSpec spec;
  spec.turning_parameter_rudders = {0.35};
  Prediction p = predict(f.ship, spec, PredictionOptions{}, test::mariner_path());
  EXPECT_EQ(p.provenance.shipman_version, std::string(shipman_version()));
  EXPECT_FALSE(p.provenance.shipman_version.empty());
  EXPECT_EQ(p.provenance.date_utc, "2023-11-14T22:13:20Z");
  EXPECT_EQ(p.provenance.input_file, test::mariner_path());
  EXPECT_TRUE(p.provenance.input_sha256.empty());  // the caller's to give
  p.provenance.input_sha256 = f.sha256;

  const auto j = results_json(p);
  const auto& v = j.at("provenance");
  EXPECT_EQ(j.begin().key(), "shipman_results_version");
  EXPECT_EQ(std::next(j.begin()).key(), "provenance");
  EXPECT_EQ(v.at("shipman_version"), std::string(shipman_version()));
  EXPECT_EQ(v.at("date_utc"), "2023-11-14T22:13:20Z");
  EXPECT_EQ(v.at("ship_file"), test::mariner_path());
  EXPECT_EQ(v.at("ship_file_sha256"), f.sha256);
  EXPECT_TRUE(v.at("command_line").is_null());  // a library user's prediction
  EXPECT_EQ(v.at("integrator"), "adaptive");
  EXPECT_EQ(v.at("rel_tol"), p.options.integrator.rel_tol);
  EXPECT_EQ(v.at("abs_tol"), p.options.integrator.abs_tol);

  const std::string report = text_report(p);
  const std::size_t block = report.find("\nPROVENANCE\n");
  ASSERT_NE(block, std::string::npos);
  EXPECT_LT(block, report.find('\f'));  // on the contents sheet, before the 1965 pages
  EXPECT_NE(report.find("SHA-256         " + f.sha256), std::string::npos);
  EXPECT_NE(report.find("DATE (UTC)      2023-11-14T22:13:20Z"), std::string::npos);
  EXPECT_NE(report.find("INTEGRATOR      adaptive Dormand-Prince 5(4), rel_tol 1e-09"), std::string::npos);
  EXPECT_EQ(report.find("COMMAND "), std::string::npos);  // none recorded

  PredictionOptions classic = classic_1965_options();
  const Prediction q = predict(f.ship, spec, classic);
  EXPECT_EQ(results_json(q).at("provenance").at("step_s"), 1.0);
  EXPECT_TRUE(results_json(q).at("provenance").at("ship_file").is_null());
}
