#include "service/chain/action_chain_search.h"

#include <gtest/gtest.h>

#include "service/chain/chain_planner.h"
#include "tests/chain/chain_test_util.h"

namespace ss2d::chain {
namespace {

using namespace std::chrono_literals;
using testing::AddOpponent;
using testing::AddTeammate;
using testing::KickerWorld;
using testing::Midfield22;
using testing::SteppingClock;

class ActionChainSearchTest : public ::testing::Test {
 protected:
  ActionChainSearchTest() : models_(testing::DefaultParams()) {}

  static SearchLimits Limits(int nodes, int depth = 4) {
    SearchLimits l;
    l.max_nodes = nodes;
    l.max_depth = depth;
    return l;
  }
  static void ExpectValidChain(const ChainResult& r) {
    ASSERT_FALSE(r.actions.empty());
    EXPECT_LE(static_cast<int>(r.actions.size()), 4);
    // Only the last action may be final; each action starts where the
    // previous one ended.
    for (size_t i = 0; i + 1 < r.actions.size(); ++i) {
      EXPECT_FALSE(r.actions[i].final_action);
      EXPECT_EQ(r.actions[i + 1].ball_start, r.actions[i].target);
    }
  }

  ChainModels models_;
};

TEST_F(ActionChainSearchTest, FindsAChainInMidfield) {
  ChainPlanner planner(models_, ChainConfig());
  const PredictState root = PredictState::FromWorld(Midfield22(), models_);
  const ChainResult r = planner.Plan(root, Limits(500));
  ExpectValidChain(r);
  EXPECT_EQ(r.nodes_evaluated, 500);
  EXPECT_EQ(r.stop, ChainResult::Stop::kNodeBudget);
  EXPECT_GE(r.depth_reached, 2);
  EXPECT_GT(r.nodes_expanded, 1);
  EXPECT_NE(r.actions.front().kind, ActionKind::kHold);
  // The first action carries its first command.
  EXPECT_EQ(r.actions.front().first_step.type, FirstStep::Type::kKick);
  // The chain makes progress.
  EXPECT_GT(r.final_state.ball_pos.x, root.ball_pos.x);
}

TEST_F(ActionChainSearchTest, BudgetOfOneStillReturnsAValidChain) {
  SteppingClock clock(1us);
  ChainPlanner planner(models_, ChainConfig(), &clock);
  const PredictState root = PredictState::FromWorld(Midfield22(), models_);
  SearchLimits limits = Limits(1);
  limits.deadline = clock.Peek() + 1s;
  const ChainResult r = planner.Plan(root, limits);
  ExpectValidChain(r);
  EXPECT_EQ(r.actions.size(), 1u);
  EXPECT_LE(r.nodes_evaluated, 1);
  EXPECT_EQ(r.stop, ChainResult::Stop::kNodeBudget);
  EXPECT_LT(clock.Peek(), limits.deadline);
  // Zero nodes: the fallback hold.
  const ChainResult zero = planner.Plan(root, Limits(0));
  ASSERT_EQ(zero.actions.size(), 1u);
  EXPECT_EQ(zero.actions[0].kind, ActionKind::kHold);
  EXPECT_EQ(zero.nodes_evaluated, 0);
}

TEST_F(ActionChainSearchTest, ReturnsWithinItsDeadline) {
  SteppingClock clock(10us);  // every clock read is 10 us later
  ChainPlanner planner(models_, ChainConfig(), &clock);
  const PredictState root = PredictState::FromWorld(Midfield22(), models_);
  SearchLimits limits = Limits(100000);
  const SearchClock::TimePoint start = clock.Peek();
  limits.deadline = start + 500us;
  const ChainResult r = planner.Plan(root, limits);
  ExpectValidChain(r);
  EXPECT_EQ(r.stop, ChainResult::Stop::kDeadline);
  EXPECT_GT(r.nodes_evaluated, 0);
  EXPECT_LT(r.nodes_evaluated, 100000);
  // The search stops at the first clock read at or past the deadline
  // (plus the final read for `elapsed`).
  EXPECT_LE(clock.Peek(), limits.deadline + 20us);
}

TEST_F(ActionChainSearchTest, AnytimeTinyDeadlineStillReturnsAChain) {
  SteppingClock clock(1ms);
  ChainPlanner planner(models_, ChainConfig(), &clock);
  const PredictState root = PredictState::FromWorld(Midfield22(), models_);
  SearchLimits limits = Limits(500);
  limits.deadline = clock.Peek() + 1ms;  // passed at the first read
  const ChainResult r = planner.Plan(root, limits);
  ExpectValidChain(r);
  EXPECT_EQ(r.stop, ChainResult::Stop::kDeadline);
  EXPECT_EQ(r.nodes_evaluated, 0);
  EXPECT_EQ(r.actions[0].kind, ActionKind::kHold);

  // A slightly larger deadline: some of the root's children, then stop.
  SteppingClock clock2(1us);
  ChainPlanner planner2(models_, ChainConfig(), &clock2);
  limits.deadline = clock2.Peek() + 4us;
  const ChainResult r2 = planner2.Plan(root, limits);
  ExpectValidChain(r2);
  EXPECT_EQ(r2.stop, ChainResult::Stop::kDeadline);
  EXPECT_GT(r2.nodes_evaluated, 0);
  EXPECT_LT(r2.nodes_evaluated, 500);
}

TEST_F(ActionChainSearchTest, DeterministicForSameInputAndBudget) {
  const PredictState root = PredictState::FromWorld(Midfield22(), models_);
  ChainPlanner a(models_, ChainConfig());
  ChainPlanner b(models_, ChainConfig());
  for (int budget : {1, 37, 500, 2000}) {
    const ChainResult ra = a.Plan(root, Limits(budget));
    const ChainResult ra2 = a.Plan(root, Limits(budget));  // reused scratch
    const ChainResult rb = b.Plan(root, Limits(budget));
    for (const ChainResult* other : {&ra2, &rb}) {
      EXPECT_EQ(other->value, ra.value) << budget;
      EXPECT_EQ(other->nodes_evaluated, ra.nodes_evaluated);
      EXPECT_EQ(other->nodes_expanded, ra.nodes_expanded);
      ASSERT_EQ(other->actions.size(), ra.actions.size());
      for (size_t i = 0; i < ra.actions.size(); ++i) {
        EXPECT_EQ(other->actions[i].kind, ra.actions[i].kind);
        EXPECT_EQ(other->actions[i].target, ra.actions[i].target);
        EXPECT_EQ(other->actions[i].receiver_unum, ra.actions[i].receiver_unum);
      }
    }
  }
}

TEST_F(ActionChainSearchTest, MoreNodesNeverGiveAWorseChain) {
  const PredictState root = PredictState::FromWorld(Midfield22(), models_);
  ChainPlanner planner(models_, ChainConfig());
  double last = -1e18;
  for (int budget : {1, 10, 100, 500, 2000}) {
    const ChainResult r = planner.Plan(root, Limits(budget));
    EXPECT_GE(r.value, last) << budget;
    last = r.value;
  }
}

TEST_F(ActionChainSearchTest, DepthOneOnlyGivesSingleActions) {
  const PredictState root = PredictState::FromWorld(Midfield22(), models_);
  ChainPlanner planner(models_, ChainConfig());
  const ChainResult r = planner.Plan(root, Limits(2000, 1));
  EXPECT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.depth_reached, 1);
  EXPECT_EQ(r.stop, ChainResult::Stop::kExhausted);
  EXPECT_EQ(r.nodes_expanded, 1);
}

TEST_F(ActionChainSearchTest, PassThenShootChain) {
  // Self wide and far out, a teammate free in front of goal: pass + shoot.
  WorldState w = KickerWorld(Vector2D(20, -20), 45.0);
  AddTeammate(&w, 9, Vector2D(38, -4));
  AddOpponent(&w, 1, Vector2D(50, 6), 180.0, true);
  AddOpponent(&w, 2, Vector2D(30, 10));
  AddOpponent(&w, 3, Vector2D(15, -25));
  ChainPlanner planner(models_, ChainConfig());
  const ChainResult r = planner.Plan(PredictState::FromWorld(w, models_), Limits(500));
  ExpectValidChain(r);
  ASSERT_GE(r.actions.size(), 2u);
  EXPECT_EQ(r.actions.back().kind, ActionKind::kShoot);
  EXPECT_TRUE(r.final_state.goal_scored);
}

}  // namespace
}  // namespace ss2d::chain
