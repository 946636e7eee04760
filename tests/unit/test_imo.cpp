// The IMO limit formulas of MSC.137(76) 5.4 at the breakpoints of L/V, and the bookkeeping
// of a criterion (margin, verdict, not assessed).

#include <gtest/gtest.h>

#include "shipman/analysis/imo.hpp"

using namespace shipman::imo;

TEST(ImoLimits, FirstOvershoot10_10) {
  EXPECT_DOUBLE_EQ(first_overshoot_limit_10_10(5.0), 10.0);
  EXPECT_DOUBLE_EQ(first_overshoot_limit_10_10(9.999), 10.0);
  EXPECT_DOUBLE_EQ(first_overshoot_limit_10_10(10.0), 10.0);  // 5 + 0.5 * 10: continuous
  EXPECT_DOUBLE_EQ(first_overshoot_limit_10_10(20.0), 15.0);
  EXPECT_NEAR(first_overshoot_limit_10_10(29.999), 20.0, 1e-3);
  EXPECT_DOUBLE_EQ(first_overshoot_limit_10_10(30.0), 20.0);
  EXPECT_DOUBLE_EQ(first_overshoot_limit_10_10(60.0), 20.0);
}

TEST(ImoLimits, SecondOvershoot10_10) {
  EXPECT_DOUBLE_EQ(second_overshoot_limit_10_10(5.0), 25.0);
  EXPECT_DOUBLE_EQ(second_overshoot_limit_10_10(10.0), 25.0);  // 17.5 + 0.75 * 10
  EXPECT_DOUBLE_EQ(second_overshoot_limit_10_10(20.0), 32.5);
  EXPECT_NEAR(second_overshoot_limit_10_10(29.999), 40.0, 1e-3);
  EXPECT_DOUBLE_EQ(second_overshoot_limit_10_10(30.0), 40.0);
  EXPECT_DOUBLE_EQ(second_overshoot_limit_10_10(100.0), 40.0);
}

TEST(ImoLimits, FixedLimits) {
  EXPECT_EQ(kAdvanceLimit, 4.5);
  EXPECT_EQ(kTacticalDiameterLimit, 5.0);
  EXPECT_EQ(kInitialTurningLimit, 2.5);
  EXPECT_EQ(kFirstOvershootLimit20_20, 25.0);
  EXPECT_EQ(kTrackReachLimit, 15.0);
}

TEST(ImoCriterion, MarginAndVerdict) {
  Criterion pass{"a", "5.2.1", "L", 3.5, 4.5, ""};
  EXPECT_TRUE(pass.passes());
  EXPECT_DOUBLE_EQ(pass.margin(), 1.0);
  Criterion at_limit{"b", "5.2.2", "L", 5.0, 5.0, ""};
  EXPECT_TRUE(at_limit.passes());  // "<=" in the resolution
  Criterion fail{"c", "5.2.2", "L", 5.3, 5.0, ""};
  EXPECT_FALSE(fail.passes());
  EXPECT_NEAR(fail.margin(), -0.3, 1e-12);
  Criterion none{"d", "5.5", "L", std::nullopt, 15.0, "not assessed", false};
  EXPECT_FALSE(none.assessed());
  EXPECT_FALSE(none.passes());

  Assessment a;
  a.criteria = {pass, none};
  EXPECT_TRUE(a.passes()) << "a criterion outside the model's scope does not withhold the verdict";
  EXPECT_EQ(a.verdict(), Verdict::Passes);
  EXPECT_NE(a.summary().find("outside the model's scope, not assessed: 5.5"), std::string::npos) << a.summary();
  a.criteria.push_back(fail);
  EXPECT_FALSE(a.passes());
  EXPECT_EQ(a.verdict(), Verdict::Fails);
}

TEST(ImoAssessment, AVerdictNeedsEveryCriterionWithinScope) {
  Criterion pass{"a", "5.2.1", "L", 3.5, 4.5, ""};
  Criterion missing{"b", "5.2.2", "L", std::nullopt, 5.0, "not assessed: the heading did not change 180 deg"};
  Criterion fail{"c", "5.3", "L", 3.0, 2.5, ""};
  Assessment a;
  EXPECT_EQ(a.verdict(), Verdict::Incomplete) << "no criteria is no verdict";
  a.criteria = {pass, missing};
  EXPECT_EQ(a.verdict(), Verdict::Incomplete);
  EXPECT_FALSE(a.passes());
  EXPECT_NE(a.summary().find("no verdict: 1 of 2"), std::string::npos) << a.summary();
  a.criteria = {missing, missing};
  EXPECT_EQ(a.verdict(), Verdict::Incomplete);
  a.criteria = {pass, missing, fail};
  EXPECT_EQ(a.verdict(), Verdict::Fails) << "a failing criterion fails the ship whatever the others";
  EXPECT_EQ(a.within_scope(), 3u);
  EXPECT_EQ(a.assessed(), 2u);
  EXPECT_EQ(a.failed(), 1u);
  EXPECT_EQ(std::string(verdict_name(Verdict::Incomplete)), "incomplete");
}
