// PlayerTracker: teammates and opponents (our frame) from `(p ...)`
// observations, with tracks that persist between sees.
//
// Matching, per see:
//  1. An observation with a uniform number updates the track with that
//     number (or adopts the nearest anonymous track of its team within the
//     gate, or starts a new named track).
//  2. An observation without a number updates the nearest not-yet-updated
//     track of its team within the gate
//        gate = gate_base + gate_per_count * min(pos_count, gate_count_cap)
//               + gate_dist_rate * dist,
//     else starts an anonymous track (unum 0).
//  3. An observation without a team updates the nearest track of either
//     team within the gate, else is ignored (v18 always names the team).
// Tracks are predicted each step (a seen velocity is kept for
// sustain_vel_cycles, then decays with player_decay; with role_pull set, a
// named player unseen for role_pull_after cycles is also drawn toward where
// his role puts him, RoleModel, learned from this match's sees), and dropped when
// stale (pos_count over max_count_*) or when the see covered their predicted
// position (inside the view cone with a margin for their uncertainty, or
// within visible_distance) and nobody matched them. A team keeps at most 11
// tracks (10 for ours, without self): the stalest anonymous ones go first.
//
// Our team is the hello's team name; a seen name may be quoted.
// Thread-safety: none; one instance per player session. After Reset the
// track vectors have reserved capacity, so updates do not allocate.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_PLAYER_TRACKER_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_PLAYER_TRACKER_H_

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "service/params/server_param.h"
#include "service/world/perception/motion_model.h"
#include "service/world/perception/role_model.h"
#include "service/world/world_state.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d {

class PlayerTracker {
 public:
  struct Options {
    // Gate of an unnamed match (metres): base, growth per cycle unseen
    // (player_speed_max = 1.05 m/cycle), its cap, and the see's distance
    // quantization (~ +-5% for players, q = 0.1 in log space).
    double gate_base = 1.5;
    double gate_per_count = 1.05;
    int gate_count_cap = 10;
    double gate_dist_rate = 0.1;
    // Tracks unseen for longer are dropped.
    int max_count_named = 50;
    int max_count_anonymous = 20;
    // Angular margin (degrees) inside the view cone before an unseen track
    // counts as "looked at and not there".
    double view_margin_deg = 4.0;
    // Only tracks predicted nearer than this are dropped by the cone test.
    double cone_drop_max_dist = 60.0;
    // An unseen player is taken to dash on at the velocity last seen (the
    // see's dist/dir change) for this many cycles after it was seen: the
    // velocity stays and each step moves vel / player_decay (the seen
    // velocity is the decayed one). After that it decays with
    // player_decay. 0: decays from the first cycle. (Session 10, replays
    // of 6 recorded matches: opponents within 5 m of our ball holder with
    // no estimate within 3 m 22 % -> 11 %; in goals against helios-base
    // not separable: 3.80 and 5.40 a match in two runs of 10, against 5.10
    // without it: docs/TEAM.md "Session 10".)
    int sustain_vel_cycles = 10;
    // Role pull: a named player unseen for role_pull_after cycles or more
    // moves each step role_pull of the way (at most role_pull_max_step
    // metres) toward where his role (RoleModel, per team, learned by
    // LearnRoles) puts him with the ball where Predict is told it is.
    // 0 = off. (Session 28, replaying a recorded match against its .rcg:
    // the players unseen for 10+ cycles 2.9-3.5 m off (p50, opponents;
    // p90 7.4-8.1) instead of 5.1-6.3 (p90 12-15), teammates 3.8-4.2
    // instead of 4.5-6.0; in matches against helios-base the goal
    // difference within the noise: docs/TEAM.md "Session 28".)
    double role_pull = 0.1;
    int role_pull_after = 5;
    double role_pull_max_step = 0.8;
    // Role naming: a track seen without a number this see takes the number
    // of the untracked player of its team whose role (with the ball where
    // OnSee is told it is) is nearest, when that is within role_name_gate
    // metres and the next such player's role is role_name_margin metres
    // farther. 0 = off.
    double role_name_gate = 0.0;
    double role_name_margin = 3.0;
    // Role fill (FillFromRoles): a numbered player of a team with no track,
    // while the team has fewer tracks than players and no unnumbered track
    // stands within role_fill_gate metres of his role, is put into the
    // decision's picture where his role puts him, with this pos_count (so
    // the staleness charges treat him as long unseen). 0 = off.
    int role_fill_count = 0;
    double role_fill_gate = 8.0;
    // Heard motion: a heard report (OnHeardOpponent / OnHeardTeammate) of a
    // player whose track has a velocity seen within sustain_vel_cycles, and
    // whose position advanced by that velocity for the report's age is
    // within heard_motion_gate metres of the track, moves the track there
    // and keeps its velocity (the report is `age` cycles old and says
    // nothing of motion). Off: the track takes the reported position as is
    // and its velocity becomes unknown (zero), so a moving player falls
    // behind. (Moving opponents 1 / 2 cycles after a see were 0.4 / 0.8 m
    // behind along their run, mostly for want of a seen velocity beyond
    // 20 m; with this on, those 2 cycles unseen 0.93 m off instead of 1.03,
    // p50, replaying fill1 m01: docs/TEAM.md "Session 30".)
    bool heard_motion = false;
    double heard_motion_gate = 2.5;
    // Learned motion: each team's MotionModel learns from this match's
    // re-sightings of named players (seen again 2..learned_motion_max
    // cycles after a sighting with the ball known); a named player unseen
    // for learned_motion_after..learned_motion_max cycles is then put where
    // the fit says his run has taken him, with the ball where Predict is
    // told it is, instead of running on at his velocity and the role pull
    // (which take over after learned_motion_max). Off: nothing is learned.
    // (Session 31, replaying a recorded match against its .rcg: the
    // opponents unseen 3-5 / 6-10 cycles 0.90 / 1.96 m off, p50, instead of
    // 1.16 / 2.53; against helios-base 24-67 in 30 matches, -1.43 +- 0.34
    // a match, against 10-53 in 20 with it off, -2.15 +- 0.41 -- within two
    // standard errors: docs/TEAM.md "Session 31".)
    bool learned_motion = true;
    int learned_motion_after = 2;
    int learned_motion_max = 15;
    MotionModel::Options motion;
    RoleModel::Options roles;
  };

  PlayerTracker() : PlayerTracker(Options{}) {}
  explicit PlayerTracker(const Options& options)
      : options_(options),
        roles_{RoleModel(options.roles), RoleModel(options.roles)},
        motion_{MotionModel(options.motion), MotionModel(options.motion)} {}

  // `our_team`: the hello's team name; `our_unum`: self (never tracked).
  void Reset(std::string_view our_team, int our_unum);

  // One simulation step without observation. With `role_ball` (where we
  // think the ball is; null outside play or when unknown) and
  // Options::role_pull set, long-unseen named players are drawn toward
  // their roles.
  void Predict(const ServerParam& sp, bool moving, const Vector2D* role_ball = nullptr);

  // Adds every player seen in the last see (pos_count 0, numbered) to his
  // team's RoleModel with the ball at `ball`. Call after OnSee, in play
  // and with the ball known.
  void LearnRoles(const Vector2D& ball);
  // [0] our team's roles, [1] theirs.
  const RoleModel& roles(int team) const { return roles_[team]; }
  // [0] our team's motion fit, [1] theirs (Options::learned_motion).
  const MotionModel& motion(int team) const { return motion_[team]; }

  // `self_pos`, `face`, `self_vel` in our frame; `view_angle` the full view
  // cone width in degrees (60 / 120 / 180); `role_ball` as for Predict
  // (for Options::role_name_gate).
  void OnSee(const brain::v1::See& see, const Vector2D& self_pos, double face,
             const Vector2D& self_vel, double view_angle, const ServerParam& sp,
             const Vector2D* role_ball = nullptr);

  // A teammate's say: opponent `unum` was at `pos` (our frame) `age` cycles
  // ago (1: seen at the sender's last decision). Updates that opponent's
  // track when the report is fresher than it (adopting the nearest
  // anonymous track within the gate when none has the number), or starts
  // one while the team has fewer than 11 tracks; its velocity is then
  // unknown (zero, vel_count stale) unless Options::heard_motion keeps it
  // (with the player_decay of the last Predict).
  void OnHeardOpponent(int unum, const Vector2D& pos, int age);
  // The same for a teammate's report of itself (never self; at most 10
  // teammate tracks).
  void OnHeardTeammate(int unum, const Vector2D& pos, int age);

  // Appends to `players` (team `team`'s tracks: [0] ours, [1] theirs) a
  // player at his role (zero velocity, unknown body) for each numbered
  // player Options::role_fill_count says is missing, with the ball at
  // `ball`; the tracks themselves are not changed. Nothing when
  // role_fill_count is 0 or the team's roles are not learned yet.
  void FillFromRoles(int team, const Vector2D& ball, std::vector<PlayerState>& players) const;

  const std::vector<PlayerState>& teammates() const { return tracks_[0]; }
  const std::vector<PlayerState>& opponents() const { return tracks_[1]; }

 private:
  void OnHeard(int team, int unum, const Vector2D& pos, int age);
  // A named player's last sighting, for Options::learned_motion.
  struct Anchor {
    bool valid = false;
    MotionModel::Sighting sighting;
    int age = 0;  // Predict steps since
  };
  static constexpr int kBallHistory = 32;
  // Options::learned_motion after a see: a sample for each named player
  // seen again, and his new anchor.
  void LearnMotion(const Vector2D* ball);
  // Options::learned_motion in Predict: moves `p` (team `team`) by the fit
  // when it applies; false when it does not.
  bool PredictByMotion(int team, PlayerState& p, const Vector2D& ball);
  // Options::role_name_gate for the anonymous tracks seen this see.
  void NameByRoles(const Vector2D& ball);
  // Index of the best unmatched track of `team` for `pos`, or -1.
  int Nearest(int team, const Vector2D& pos, double dist, bool only_anonymous) const;
  void Apply(PlayerState& track, const brain::v1::SeenPlayer& p, const Vector2D& pos, double face,
             const Vector2D& self_vel, bool ours);

  Options options_;
  std::string our_team_;
  int our_unum_ = 0;
  // [0] teammates, [1] opponents; matched_ parallels them.
  std::vector<PlayerState> tracks_[2];
  std::vector<char> matched_[2];
  RoleModel roles_[2];
  MotionModel motion_[2];
  std::array<Anchor, 12> anchors_[2];
  // The ball Predict was told of, the last kBallHistory steps (newest at
  // ball_head_); unknown where ball_known_ is false.
  std::array<Vector2D, kBallHistory> ball_history_{};
  std::array<bool, kBallHistory> ball_known_{};
  int ball_head_ = 0;
  double player_decay_ = 0.4;  // of the last Predict (Options::heard_motion)
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_PLAYER_TRACKER_H_
