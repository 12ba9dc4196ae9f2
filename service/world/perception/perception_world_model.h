// PerceptionWorldModel: the default WorldModel, built only from what a real
// player perceives (see, sense_body, hear) and the commands it sent.
//
// Per message (Update feeds a request's messages in arrival order):
//   sense_body  one simulation step: the ball and player tracks are
//               predicted with decay (the ball with our own kick, which
//               OnCommandsSent applied, and a reported collision with us),
//               the self model dead-reckons (turn/move
//               from the last commands, position from the reported speed),
//               neck, stamina and view width are taken.
//   see         SelfLocalizer gives position and face (global frame,
//               converted to ours for the right side); then the ball and the
//               players are updated relative to that pose.
//   hear        referee: play mode (ParsePlayMode) and score (goal_l_N /
//               goal_r_N); teammate: our SayCodec ball info (lower
//               confidence, taken only when fresher than ours), the
//               opponents a teammate saw (PlayerTracker::OnHeardOpponent)
//               and where a teammate is (its self report: OnHeardTeammate,
//               by the hear's unum).
//   fullstate   NOT used for the estimate; kept as ground_truth() (via a
//               FullStateWorldModel) so it can be logged beside it, and
//               for the research ablation Options::decide_on_truth
//               (truth_substitution.h; off by default).
// After each request the WorldState is rebuilt: self, ball, teammates,
// opponents, offside line (max of the second-last opponent's x, the ball's x
// and 0) and our defense line (min of our second-last player's x and the
// ball's x).
//
// Thread-safety: none; one instance per session (the WorldModel contract).
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_PERCEPTION_WORLD_MODEL_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_PERCEPTION_WORLD_MODEL_H_

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "service/world/fullstate_world_model.h"
#include "service/world/perception/ball_tracker.h"
#include "service/world/perception/player_tracker.h"
#include "service/world/perception/self_localizer.h"
#include "service/world/perception/self_model.h"
#include "service/world/perception/truth_substitution.h"
#include "service/world/world_model.h"

namespace ss2d {

class PerceptionWorldModel : public WorldModel {
 public:
  struct Options {
    SelfLocalizer::Options localizer;
    BallTracker::Options ball;
    PlayerTracker::Options players;
    // Opponent tracks older than this do not count for the offside line.
    int line_max_count = 30;
    // Apply our own kick commands to the ball's prediction
    // (BallTracker::OnOwnKick).
    bool predict_own_kick = true;
    // Parts of state() taken from the fullstate ground truth instead of the
    // estimate (an ablation for research runs; none by default).
    TruthParts decide_on_truth;
    // Take the opponents' types (by unum) from our online coach's
    // messages (opponent_types_message.h); otherwise they play type 0.
    bool use_coach_opponent_types = true;
  };

  PerceptionWorldModel() : PerceptionWorldModel(Options{}) {}
  explicit PerceptionWorldModel(const Options& options);

  absl::Status Init(const brain::v1::Hello& hello) override;
  void Update(const brain::v1::DecisionRequest& request) override;
  void OnCommandsSent(const PlayerCommands& commands) override;
  const WorldState& state() const override { return state_; }
  const MatchParams& params() const override { return params_; }

  // Feeds one server message; call Finish() after a batch (Update does both).
  void Apply(const brain::v1::ServerMessage& message);
  // Rebuilds state() from the trackers.
  void Finish();

  // The fullstate ground truth of the latest cycle, when the server sends
  // fullstate (for logging beside the estimate only).
  const WorldState* ground_truth() const override;

  // The last see's localization (global frame), if it succeeded.
  const std::optional<SelfPose>& last_pose() const { return last_pose_; }

 private:
  void OnSenseBody(const brain::v1::SenseBody& sb);
  void OnSee(const brain::v1::See& see);
  void OnHear(const brain::v1::Hear& hear);
  bool moving() const { return state_.play_mode.mode != GameMode::kBeforeKickOff; }
  // Where the players' roles are read and learned (PlayerTracker): the
  // ball's estimate in play_on when it is known, else null.
  const Vector2D* RoleBall() const;
  const PlayerType& self_type() const { return params_.Type(self_.state().type_id); }

  Options options_;
  SelfLocalizer localizer_;
  SelfModel self_;
  BallTracker ball_;
  PlayerTracker players_;
  MatchParams params_;
  WorldState state_;
  FullStateWorldModel truth_;
  bool initialized_ = false;
  std::string team_name_;
  int last_sense_time_ = -1;
  double view_angle_ = 120.0;
  std::optional<SelfPose> last_pose_;
  // Our players' types by unum (-1 = unknown).
  std::array<int, 12> our_types_{};
  // The opponents' types by unum as our coach said them (-1 = unknown).
  std::array<int, 12> their_types_{};
};

std::unique_ptr<WorldModel> MakePerceptionWorldModel();
std::unique_ptr<WorldModel> MakePerceptionWorldModel(const PerceptionWorldModel::Options& options);

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_PERCEPTION_WORLD_MODEL_H_
