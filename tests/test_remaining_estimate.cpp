// The campaign's estimate of the time left (host/protocol/remaining_estimate.hpp): built from the
// wall times measured, the same state of another sample first, then states alike.
#include <gtest/gtest.h>

#include <cmath>

#include "host/protocol/remaining_estimate.hpp"

namespace cohdem {
namespace {

Stage stage(Stage::Kind kind, Branch branch) {
  Stage s;
  s.kind = kind;
  s.branch = branch;
  return s;
}

// fluid, aggregation, P* = 0, three compression states, two decompression states.
std::vector<Stage> type2_plan() {
  return {stage(Stage::Kind::fluid, Branch::preparation),   stage(Stage::Kind::aggregate, Branch::preparation),
          stage(Stage::Kind::relax, Branch::preparation),   stage(Stage::Kind::relax, Branch::compression),
          stage(Stage::Kind::relax, Branch::compression),   stage(Stage::Kind::relax, Branch::compression),
          stage(Stage::Kind::relax, Branch::decompression), stage(Stage::Kind::relax, Branch::decompression)};
}

TEST(RemainingEstimate, NoEstimateBeforeAnythingAlikeWasMeasured) {
  RemainingEstimate e({{SampleType::type2, type2_plan(), 0}}, 1);
  EXPECT_EQ(e.state_seconds(0, 0), 0.0);  // the fluid is drawn, not stepped
  EXPECT_TRUE(std::isnan(e.state_seconds(0, 1)));
  EXPECT_TRUE(std::isnan(e.campaign_seconds()));
  e.finished(0, 0, 0.0);
  e.finished(0, 1, 400.0);  // the aggregation says nothing of the relaxations
  EXPECT_TRUE(std::isnan(e.state_seconds(0, 2)));
  EXPECT_TRUE(std::isnan(e.campaign_seconds()));
}

TEST(RemainingEstimate, OneSampleCarriesItsStatesAlikeOver) {
  RemainingEstimate e({{SampleType::type2, type2_plan(), 0}}, 1);
  e.finished(0, 0, 0.0);
  e.finished(0, 1, 400.0);
  e.finished(0, 2, 50.0);  // P* = 0: the only relaxation measured stands for all of them
  EXPECT_EQ(e.state_seconds(0, 3), 50.0);
  EXPECT_EQ(e.campaign_seconds(), 5 * 50.0);
  e.finished(0, 3, 30.0);
  e.finished(0, 4, 10.0);  // compressions: their mean, 20 s; the decompression has none: all relaxations'
  EXPECT_EQ(e.state_seconds(0, 5), 20.0);
  EXPECT_EQ(e.state_seconds(0, 6), 30.0);
  EXPECT_EQ(e.campaign_seconds(), 20.0 + 2 * 30.0);
  // A state running for 5 s has 15 s left; one past its estimate has none.
  e.running(0, 5, 5.0);
  EXPECT_EQ(e.campaign_seconds(), 15.0 + 2 * 30.0);
  e.running(0, 5, 25.0);
  EXPECT_EQ(e.campaign_seconds(), 0.0 + 2 * 30.0);
  e.finished(0, 5, 25.0);
  e.finished(0, 6, 2.0);
  EXPECT_EQ(e.state_seconds(0, 7), 2.0);
  e.abandon(0);
  EXPECT_EQ(e.campaign_seconds(), 0.0);
}

// A compression step costs less as the packing stiffens: the last three steps, not all, say what
// the next one costs.
TEST(RemainingEstimate, StatesAlikeAreRememberedByTheirLastThree) {
  std::vector<Stage> plan(6, stage(Stage::Kind::relax, Branch::compression));
  RemainingEstimate e({{SampleType::type1, plan, 0}}, 1);
  e.finished(0, 0, 40.0);
  e.finished(0, 1, 30.0);
  e.finished(0, 2, 20.0);
  e.finished(0, 3, 10.0);
  EXPECT_EQ(e.state_seconds(0, 4), 20.0);
  EXPECT_EQ(e.campaign_seconds(), 2 * 20.0);
}

TEST(RemainingEstimate, TheSameStateOfAnotherSampleComesFirst) {
  RemainingEstimate e({{SampleType::type2, type2_plan(), 0}, {SampleType::type2, type2_plan(), 0}}, 1);
  e.finished(0, 1, 400.0);
  e.finished(0, 2, 50.0);
  e.finished(0, 3, 90.0);
  e.finished(0, 4, 10.0);
  EXPECT_EQ(e.state_seconds(1, 3), 90.0);  // not the compressions' mean, 50 s
  EXPECT_EQ(e.state_seconds(1, 1), 400.0);
  // A resumed sample counts only the states it has not saved.
  RemainingEstimate resumed({{SampleType::type2, type2_plan(), 6}}, 1);
  resumed.finished(0, 6, 4.0);
  EXPECT_EQ(resumed.campaign_seconds(), 4.0);
}

TEST(RemainingEstimate, SamplesSteppedTogetherShareTheWallTime) {
  RemainingEstimate e({{SampleType::type2, type2_plan(), 7}, {SampleType::type2, type2_plan(), 7}}, 2);
  e.finished(0, 6, 10.0);
  EXPECT_EQ(e.campaign_seconds(), (10.0 + 10.0) / 2);
  e.abandon(1);  // one sample left: it runs alone
  EXPECT_EQ(e.campaign_seconds(), 10.0);
}

}  // namespace
}  // namespace cohdem
