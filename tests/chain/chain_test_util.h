// Helpers for the chain tests: default match params and constructed
// world states (our frame, self kicking the ball).
#ifndef SS2D_TESTS_CHAIN_CHAIN_TEST_UTIL_H_
#define SS2D_TESTS_CHAIN_CHAIN_TEST_UTIL_H_

#include <chrono>

#include "service/chain/chain_models.h"
#include "service/chain/predict_state.h"
#include "service/chain/search_clock.h"
#include "service/world/world_state.h"

namespace ss2d::chain::testing {

inline MatchParams DefaultParams() {
  MatchParams p;
  p.types.push_back(PlayerType{}.Derive(p.server));
  return p;
}

// Self (unum 10) at `self_pos` facing `body`, the ball 0.6 m in front.
inline WorldState KickerWorld(const Vector2D& self_pos, double body = 0.0) {
  WorldState w;
  w.self.unum = 10;
  w.self.pos = self_pos;
  w.self.body = body;
  w.self.pos_count = 0;
  w.ball.pos = self_pos + Vector2D::Polar(0.6, body);
  w.ball.pos_count = 0;
  w.ball.vel_count = 0;
  return w;
}

inline PlayerState Player(bool ours, int unum, const Vector2D& pos, double body = 0.0,
                          bool goalie = false) {
  PlayerState p;
  p.ours = ours;
  p.unum = unum;
  p.pos = pos;
  p.body = body;
  p.goalie = goalie;
  p.pos_count = 0;
  p.vel_count = 0;
  p.body_count = 0;
  return p;
}

inline void AddTeammate(WorldState* w, int unum, const Vector2D& pos, double body = 0.0) {
  w->teammates.push_back(Player(true, unum, pos, body));
}
inline void AddOpponent(WorldState* w, int unum, const Vector2D& pos, double body = 180.0,
                        bool goalie = false) {
  w->opponents.push_back(Player(false, unum, pos, body, goalie));
}

// A realistic 22-player midfield attack: self (10) with the ball at
// (5, -3), 10 teammates in a 4-3-3, 11 opponents defending.
inline WorldState Midfield22() {
  WorldState w = KickerWorld(Vector2D(5, -3), 20.0);
  const Vector2D ours[10] = {{-48, 0}, {-20, -18}, {-22, -6}, {-22, 6}, {-20, 18},
                             {-5, 0},  {8, 12},    {22, -22}, {25, 2},  {20, 20}};
  for (int i = 0; i < 10; ++i) {
    const int unum = i < 9 ? i + 1 : 11;
    w.teammates.push_back(testing::Player(true, unum, ours[i], 0.0, i == 0));
  }
  const Vector2D theirs[11] = {{49, 0}, {30, -15}, {32, -5},  {32, 5}, {30, 15}, {18, -8},
                               {16, 4}, {15, 14},  {10, -12}, {2, 6},  {0, -10}};
  for (int i = 0; i < 11; ++i) {
    w.opponents.push_back(testing::Player(false, i + 1, theirs[i], 180.0, i == 0));
  }
  return w;
}

// A clock that advances by `step` on every read.
class SteppingClock : public SearchClock {
 public:
  explicit SteppingClock(std::chrono::nanoseconds step) : step_(step) {}
  TimePoint Now() const override {
    now_ += step_;
    ++reads_;
    return now_;
  }
  TimePoint Peek() const { return now_; }
  int reads() const { return reads_; }

 private:
  std::chrono::nanoseconds step_;
  mutable TimePoint now_{};
  mutable int reads_ = 0;
};

}  // namespace ss2d::chain::testing

#endif  // SS2D_TESTS_CHAIN_CHAIN_TEST_UTIL_H_
