// FullStateWorldModel: a WorldModel built from the server's `fullstate`
// messages (ground truth), for training runs and as the reference the
// perception model is measured against.
//
// Contract:
//  - Init takes side, unum and goalie from the hello (falling back to its
//    init reply), the match parameters (MatchParamsFromProto; a bad
//    parameter is returned as the error) and the substitutions so far. A
//    second Init for the same player keeps what the model knew.
//  - Update feeds every message in order. `fullstate` sets the cycle, play
//    mode, score (the server sends it ours-first), ball and all players
//    (right side rotated by 180 degrees into our frame); referee `hear`
//    messages set the play mode and goals (goal_l_N / goal_r_N) the score;
//    `sense_body` sets stamina, neck, tackle and foul state and counts
//    stopped cycles; `change_player_type` and `score` do what they say.
//    Unknown messages are ignored.
//  - Before the first fullstate the state is still usable: cycle, play mode,
//    side, unum, goalie, type and stamina are known; self.localized is false.
// Not thread-safe (one instance per session).
#ifndef SS2D_SERVICE_WORLD_FULLSTATE_WORLD_MODEL_H_
#define SS2D_SERVICE_WORLD_FULLSTATE_WORLD_MODEL_H_

#include <array>
#include <memory>

#include "service/world/world_model.h"

namespace ss2d {

class FullStateWorldModel : public WorldModel {
 public:
  FullStateWorldModel();

  absl::Status Init(const brain::v1::Hello& hello) override;
  void Update(const brain::v1::DecisionRequest& request) override;
  void OnCommandsSent(const PlayerCommands& commands) override;
  const WorldState& state() const override { return state_; }
  const MatchParams& params() const override { return params_; }

  // Feeds one server message (what Update does for each of a request's).
  void Apply(const brain::v1::ServerMessage& message);

  // True once a fullstate has been applied.
  bool has_fullstate() const { return has_fullstate_; }

 private:
  // Unums are 1..11; index 0 is unused.
  static constexpr int kMaxUnum = 11;

  void ApplyInitReply(const brain::v1::InitReply& init);
  void ApplySenseBody(const brain::v1::SenseBody& sb);
  void ApplyReferee(int time, const std::string& message);
  void ApplyFullState(const brain::v1::FullState& fs);
  void ApplyChangePlayerType(const brain::v1::ChangePlayerType& change);
  void SetPlayMode(const PlayMode& mode);
  void AdvanceClock(int time);
  void UpdateLines();
  bool our_side_left() const { return state_.our_side != Side::kRight; }

  WorldState state_;
  MatchParams params_;
  bool initialized_ = false;
  bool has_fullstate_ = false;
  // The time of the latest sense_body (stopped-clock detection); -1 = none.
  int last_sense_time_ = -1;
  // Known types by unum (-1 = unknown), from change_player_type/fullstate.
  std::array<int, kMaxUnum + 1> our_types_;
  std::array<int, kMaxUnum + 1> their_types_;
};

std::unique_ptr<WorldModel> MakeFullStateWorldModel();

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_FULLSTATE_WORLD_MODEL_H_
