// AssignPlayerTypes on constructed type sets.
#include "service/behavior/team/player_type_assigner.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace ss2d {
namespace {

// A type whose real speed is `speed` (accel / (1 - decay) = speed, decay
// `decay`) and whose catch area is stretched by `stretch`.
PlayerType MakeType(int id, double speed, double decay = 0.4, double stretch = 1.0) {
  PlayerType t;
  t.id = id;
  t.player_decay = decay;
  t.effort_max = 1.0;
  t.dash_power_rate = speed * (1.0 - decay) / 100.0;
  t.catchable_area_l_stretch = stretch;
  return t.Derive(ServerParam{});
}

TEST(PlayerTypeAssignerTest, PriorityPicksTheFastestFirstAndEachTypeOnce) {
  std::vector<PlayerType> types;
  for (int id = 0; id < 18; ++id) types.push_back(MakeType(id, 0.70 + 0.015 * id));
  PlayerTypeAssignerOptions options;
  options.priority = {2, 3, 10};
  const std::array<int, 12> got = AssignPlayerTypes(types, options);
  EXPECT_EQ(got[2], 17);
  EXPECT_EQ(got[3], 16);
  EXPECT_EQ(got[10], 15);
  // The rest by unum: 4, 5, 6, 7, 8, 9, 11 take 14 down to 8.
  EXPECT_EQ(got[4], 14);
  EXPECT_EQ(got[11], 8);
  std::set<int> used;
  for (int unum = 1; unum <= 11; ++unum) {
    ASSERT_GE(got[unum], 0);
    used.insert(got[unum]);
  }
  EXPECT_EQ(used.size(), 11u);
  EXPECT_EQ(got[0], -1);
}

TEST(PlayerTypeAssignerTest, GoalieTakesTheLongestCatchReachLeft) {
  std::vector<PlayerType> types;
  for (int id = 0; id < 14; ++id) types.push_back(MakeType(id, 0.80 + 0.01 * id));
  types[0] = MakeType(0, 0.60, 0.4, 1.3);    // slow, long arms
  types[13] = MakeType(13, 1.00, 0.4, 1.2);  // the fastest also reaches far
  const std::array<int, 12> got = AssignPlayerTypes(types);
  EXPECT_EQ(got[2], 13);  // field players first
  EXPECT_EQ(got[1], 0);
}

TEST(PlayerTypeAssignerTest, EquallyFastTypesRankByAcceleration) {
  // Both reach 0.9; the low-decay one gets there in fewer dashes.
  std::vector<PlayerType> types = {MakeType(0, 0.9, 0.50), MakeType(1, 0.9, 0.30),
                                   MakeType(2, 0.5)};
  ASSERT_LT(types[1].cycles_to_reach_max_speed, types[0].cycles_to_reach_max_speed);
  PlayerTypeAssignerOptions options;
  options.priority = {9};
  options.pt_max = 1;
  const std::array<int, 12> got = AssignPlayerTypes(types, options);
  EXPECT_EQ(got[9], 1);
  EXPECT_EQ(got[2], 0);
  EXPECT_EQ(got[3], 2);
  EXPECT_EQ(got[4], -1);  // nothing left
}

TEST(PlayerTypeAssignerTest, PtMaxAllowsRepeats) {
  std::vector<PlayerType> types = {MakeType(0, 0.8), MakeType(1, 1.0)};
  PlayerTypeAssignerOptions options;
  options.priority = {2, 3, 4};
  options.pt_max = 2;
  const std::array<int, 12> got = AssignPlayerTypes(types, options);
  EXPECT_EQ(got[2], 1);
  EXPECT_EQ(got[3], 1);
  EXPECT_EQ(got[4], 0);
  EXPECT_EQ(got[5], 0);
  EXPECT_EQ(got[6], -1);
}

}  // namespace
}  // namespace ss2d
