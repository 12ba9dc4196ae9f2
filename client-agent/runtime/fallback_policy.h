// FallbackPolicy: the proxy's own safe command for a decision point the
// brain did not answer in time (late, unreachable, stream broken).
//
// Contract: Observe() every parsed server message; Decide() returns exactly
// one body command, never more:
// - when the play mode allows (move) (before_kick_off, after a goal, at half
//   time): (move x y) to a fixed formation spot for our unum in our half;
// - otherwise, when the ball was seen recently: turn toward its last seen
//   direction (relative to the body), or dash toward it when it is roughly
//   ahead and was seen close;
// - otherwise (turn 60) to search.
// Counts its decisions. Not thread-safe: owned by the UDP loop.
#ifndef SS2D_CLIENT_AGENT_RUNTIME_FALLBACK_POLICY_H_
#define SS2D_CLIENT_AGENT_RUNTIME_FALLBACK_POLICY_H_

#include <cstdint>
#include <string>

#include "ss2d/brain/v1/commands.pb.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d::agent {

struct FormationSpot {
  double x;
  double y;
};

// The spot for `unum` (1..11, goalie 1 in goal) in our own frame: x < 0.
FormationSpot FormationSpotFor(int unum);

// True when the referee message or play mode name allows (move).
bool PlayModeAllowsMove(const std::string& play_mode);

class FallbackPolicy {
 public:
  void SetInit(const brain::v1::InitReply& init);
  void Observe(const brain::v1::ServerMessage& message);
  // What the proxy actually sent for the last decision (brain's or ours):
  // keeps the remembered ball direction in step with our own turns.
  void NoteSent(const brain::v1::PlayerCommands& sent);
  brain::v1::PlayerCommands Decide();

  int64_t count() const { return count_; }
  bool move_allowed() const { return move_allowed_; }

 private:
  int unum_ = 0;
  bool move_allowed_ = true;
  double head_angle_ = 0;
  bool ball_known_ = false;
  double ball_direction_body_ = 0;  // degrees, relative to the body
  double ball_distance_ = 0;
  int64_t decisions_since_ball_ = 0;
  int64_t count_ = 0;
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_FALLBACK_POLICY_H_
