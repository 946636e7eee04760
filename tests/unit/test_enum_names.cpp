// Each enum's names sit beside it (issue 22 item 5): every table reads both ways, names each
// value once, and agrees with the name functions kept for their callers. The names are the
// ones written in files, messages and reports, so they are spelled out here.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <string_view>

#include "shipman/io/names.hpp"
#include "shipman/study/study.hpp"

namespace shipman {
namespace {

template <class E>
void expect_reads_both_ways() {
  std::set<std::string_view> names;
  for (const auto& e : EnumNames<E>::table) {
    EXPECT_FALSE(e.name.empty());
    EXPECT_TRUE(names.insert(e.name).second) << "two values named " << e.name;
    EXPECT_EQ(name_of(e.value), e.name);
    EXPECT_EQ(parse_name<E>(e.name), e.value) << e.name;
  }
}

TEST(EnumNames, EveryTableReadsBothWays) {
  expect_reads_both_ways<IntegratorKind>();
  expect_reads_both_ways<Outcome>();
  expect_reads_both_ways<imo::Verdict>();
  expect_reads_both_ways<units::Dimension>();
  expect_reads_both_ways<EnginePhase>();
  expect_reads_both_ways<MmgParameterGroup>();
  expect_reads_both_ways<RevolutionsLawKind>();
  expect_reads_both_ways<CaseRole>();
}

TEST(EnumNames, IntegratorKindNamesTheOptionsOnly) {
  EXPECT_EQ(names_of<IntegratorKind>(), (std::vector<std::string>{"adaptive", "classic"}));
  EXPECT_EQ(name_of(IntegratorKind::FixedRk4), "");  // chosen by the crash stop, never named
}

TEST(EnumNames, TheNameFunctionsReadTheTables) {
  EXPECT_STREQ(outcome_name(Outcome::Completed), "completed");
  EXPECT_STREQ(outcome_name(Outcome::TimeLimited), "time_limit");
  EXPECT_STREQ(outcome_name(Outcome::Failed), "failed");
  EXPECT_STREQ(imo::verdict_name(imo::Verdict::Passes), "pass");
  EXPECT_STREQ(imo::verdict_name(imo::Verdict::Fails), "fail");
  EXPECT_STREQ(imo::verdict_name(imo::Verdict::Incomplete), "incomplete");
  EXPECT_EQ(units::dimension_name(units::Dimension::AngularRate), "angular rate");
  EXPECT_EQ(units::dimension_name(units::Dimension::MomentOfInertia), "moment of inertia");
  EXPECT_EQ(engine_phase_name(EnginePhase::Reversing), "reversing");
  EXPECT_EQ(engine_phase_name(EnginePhase::Astern), "astern");
  EXPECT_EQ(mmg_group_name(MmgParameterGroup::AddedMass), "ADDED MASS");
  EXPECT_EQ(name_of(RevolutionsLawKind::TorqueExponent), "torque_exponent");
  EXPECT_STREQ(case_role_name(CaseRole::Named), "case");
  EXPECT_STREQ(case_role_name(CaseRole::Base), "base");
}

}  // namespace
}  // namespace shipman
