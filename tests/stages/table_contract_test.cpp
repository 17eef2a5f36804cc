// The stage tables' contracts (stages/table_contract.h): a table is filled by
// column name, so a writer cannot put one column's values under another's
// name, and the written table is checked against the contract's names and
// their positions, so a swapped header fails; each contract's folder is its
// writer's name.
#include "stages/table_contract.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "stages/all_stages.h"
#include "stages/stage_descriptor.h"

namespace simchair::table_contract_test {
namespace {

Eigen::VectorXd Values(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (const double d : v) x(i++) = d;
  return x;
}

TEST(TableContract, ATableFilledByNameHasTheContractsOrder) {
  const TableContract& c = HoldDownInsertContract();  // depth_m, force_N, contact_width_m
  const SpringTable t = c.TableOf({{"contact_width_m", Values({0.01, 0.02})},
                                   {"depth_m", Values({0.001, 0.002})},
                                   {"force_N", Values({100.0, 250.0})}});
  EXPECT_EQ(t.columns, c.columns);
  EXPECT_EQ(t.values(1, 0), 0.002);
  EXPECT_EQ(t.values(1, 1), 250.0);
  EXPECT_EQ(t.values(1, 2), 0.02);
  EXPECT_EQ(t.Column("force_N"), Values({100.0, 250.0}));
  EXPECT_NO_THROW(c.CheckWritten(t));
}

TEST(TableContract, AColumnUnknownGivenTwiceMissingOrOfAnotherLengthIsRefused) {
  const TableContract& c = HoldDownInsertContract();
  EXPECT_THROW(c.TableOf({{"depth_m", Values({1, 2})}, {"force_N", Values({1, 2})}}), std::logic_error);
  EXPECT_THROW(c.TableOf({{"depth_m", Values({1, 2})}, {"force_N", Values({1, 2})}, {"F_N", Values({1, 2})}}),
               std::logic_error);
  EXPECT_THROW(c.TableOf({{"depth_m", Values({1, 2})}, {"depth_m", Values({1, 2})}, {"force_N", Values({1, 2})}}),
               std::logic_error);
  EXPECT_THROW(c.TableOf({{"depth_m", Values({1, 2})}, {"force_N", Values({1})}, {"contact_width_m", Values({1, 2})}}),
               std::logic_error);
}

TEST(TableContract, ASwappedColumnFailsTheWrittenCheck) {
  const TableContract& c = HoldDownInsertContract();
  SpringTable t = c.TableOf({{"depth_m", Values({1, 2})}, {"force_N", Values({3, 4})},
                             {"contact_width_m", Values({5, 6})}});
  std::swap(t.columns[0], t.columns[1]);
  EXPECT_THROW(c.CheckWritten(t), std::logic_error);
}

TEST(TableContract, MoreColumnsFollowTheContractsOnlyWhereItHasMore) {
  const TableContract& c = PassageDamageContract();  // load_case_id, speed_m_per_s, damage_per_passage, damage_<point>...
  ASSERT_TRUE(c.more_columns);
  const SpringTable t = c.TableOf({{"damage_per_passage", Values({3e-9})}, {"load_case_id", Values({7})},
                                   {"speed_m_per_s", Values({5.0})}},
                                  {{"damage_inner", Values({3e-9})}, {"damage_outer", Values({1e-9})}});
  EXPECT_EQ(t.columns, (std::vector<std::string>{"load_case_id", "speed_m_per_s", "damage_per_passage",
                                                 "damage_inner", "damage_outer"}));
  EXPECT_EQ(t.values(0, 0), 7.0);
  EXPECT_EQ(t.values(0, 2), 3e-9);
  EXPECT_EQ(t.values(0, 4), 1e-9);
  EXPECT_NO_THROW(c.CheckWritten(t));
  const TableContract::NamedColumns three = {
      {"load_case_id", Values({7})}, {"speed_m_per_s", Values({5.0})}, {"damage_per_passage", Values({3e-9})}};
  EXPECT_THROW(c.TableOf(three, {{"speed_m_per_s", Values({5.0})}}), std::logic_error);  // a contract column again
  EXPECT_THROW(c.TableOf(three, {{"damage_a", Values({1, 2})}}), std::logic_error);     // another length
  EXPECT_THROW(HoldDownInsertContract().TableOf({{"depth_m", Values({1})}, {"force_N", Values({2})},
                                                 {"contact_width_m", Values({3})}},
                                                {{"extra", Values({4})}}),
               std::logic_error);  // a contract without more columns
}

TEST(TableContract, EachTablesFolderIsTheNameOfTheStageThatWritesIt) {
  for (const StageDescriptor* stage : AllStages())
    for (const TableContract* table : stage->writes) {
      EXPECT_EQ(table->stage(), stage->name) << table->file;
      EXPECT_EQ(table->InRun("/run"), StageFolder(*stage, "/run") / table->file);
    }
}

}  // namespace
}  // namespace simchair::table_contract_test
