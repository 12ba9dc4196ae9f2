// BallTracker: the ball's position and velocity (our frame) from `(b)`
// observations, teammates' say messages and decay-based prediction.
//
// Observation model (rcssserver visualsenderplayer.cpp QuantizeObservation):
// the ball is at self + polar(dist, face + dir); DistChg/DirChg are the
// radial and angular velocity of (ball_vel - self_vel), so
//   ball_vel = self_vel + DistChg * e + (DirChg[rad] * dist) * e_perp.
// A close-by `(B)` (outside the view cone, within visible_distance) gives the
// position only. Without DistChg the velocity is kept from prediction unless
// the observation contradicts it, then it is re-estimated from the last two
// positions.
//
// Prediction per step: pos += vel, vel *= ball_decay; pos_count/vel_count
// grow. Our own kick (OnOwnKick, from the command sent) is applied first:
// vel = ApplyAccel(vel, accel) with the accel the noise-free KickModel gives
// for each hypothesis' position, as the server does before the move; the
// kick noise (kick_rand) is left to the next see. Without it, a ball we
// kicked and then see only as a close `(B)` (no DistChg) kept its pre-kick
// velocity. Heard ball info replaces ours only when it is fresher. A heard
// report that carries the sender's distance to the ball is also a
// constraint for this cycle's see: the ball is within
//   heard_radius_base + heard_radius_per_m * sender_dist
//   + heard_radius_per_speed * |vel| * age
// of the report moved forward by `age` steps; the filter keeps the
// hypotheses inside both the see's set and that disk (or re-seeds the
// intersection), and ignores the report when they do not meet (the ball
// was kicked after the report).
//
// Range-narrowing (set-membership) filter: a see does not give a point but
// a set of true states: distances that quantize to the reported one
// (QuantDistInterval: ln-space step +-half, then the 0.1 rounding),
// directions within +-0.5 deg of the reported integer and, with DistChg /
// DirChg, relative velocities within their quantization steps. The tracker
// keeps `samples` (position, velocity) hypotheses consistent with every see
// so far, moves them with the ball physics (pos += vel, vel *= ball_decay;
// our own pose is given per see), drops those outside each new see's set
// and refills from the survivors with a small jitter. The estimate is the
// survivors' mean. Fewer than `min_survivors` (the ball was kicked or
// collided), a referee move (jump logic) or no earlier estimate: the set is
// re-seeded uniformly from the new see, and the raw sighting is used.
//
// v18 focus point F (change_focus): the server reports
//   Quantize(max(0, d - ((f - Q(f)) + (d - Q(d))) / 2), 0.1),
// Q(x) = exp(Quantize(ln(x + EPS), step)), d = |ball - self|, f = |ball - F|
// (rcssserver.md section 4). With F = self (focus distance 0) this is the
// classic Quantize(Q(d), 0.1). Each hypothesis is tested against this
// formula with its own d and f, so a focus point on the ball (f small)
// halves the distance error of every see and the set narrows further.
//
// Thread-safety: none; one instance per player session.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_BALL_TRACKER_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_BALL_TRACKER_H_

#include <optional>
#include <vector>

#include "service/params/server_param.h"
#include "service/physics/kick_model.h"
#include "service/world/perception/fast_random.h"
#include "service/world/perception/log_quantizer.h"
#include "service/world/world_state.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d {

class BallTracker {
 public:
  struct Options {
    // An observation farther than this (plus 10% of the distance, the
    // quantization scale) from the prediction resets the velocity.
    double reset_gate = 1.0;
    // Count given to heard information (a teammate's see of last cycle,
    // coarsely quantized): lower confidence than our own observation.
    int heard_count = 2;
    // Range-narrowing filter on (enabled by default).
    bool range_filter = true;
    // Log-space distance quantization step of the ball (quantize_step).
    double dist_quant_step = 0.1;
    // Hypotheses kept, and the fewest consistent ones to trust the set.
    int samples = 600;
    int min_survivors = 10;
    // Slack on the see's set: direction (deg, beyond the 0.5 rounding) and
    // distance (relative), for our own pose error.
    double dir_slack = 0.3;
    double dist_slack = 0.003;
    // Work bound per see (the filter runs in every decision): new
    // hypotheses are drawn from a seed_dist_cells x seed_dir_cells polar grid
    // over the see's sector, only from the cells that can hold the ball,
    // with at most seed_tries_per_sample * samples tests; a refill from the
    // survivors makes at most refill_tries_per_sample * samples draws.
    int seed_dist_cells = 48;
    int seed_dir_cells = 4;
    int seed_tries_per_sample = 3;
    int refill_tries_per_sample = 4;
    // Refill jitter (uniform +-, per axis): position m, velocity m/cycle.
    double pos_jitter = 0.05;
    double vel_jitter = 0.02;
    // Velocity spread (m/cycle, per axis) of a re-seeded set without
    // DistChg / DirChg, around the tracker's velocity.
    double vel_spread = 0.3;
    // The heard report's disk (see above); heard_fusion off: not used.
    bool heard_fusion = true;
    double heard_radius_base = 0.15;
    double heard_radius_per_m = 0.05;
    double heard_radius_per_speed = 0.15;
  };

  // The interval [lo, hi] of true distances that the server reports as
  // `reported` (Quantize(exp(Quantize(ln(d + EPS), step)), 0.1)).
  static void QuantDistInterval(double reported, double step, double* lo, double* hi);

  BallTracker() : BallTracker(Options{}) {}
  explicit BallTracker(const Options& options)
      : options_(options), dist_quant_(options.dist_quant_step) {}

  void Reset() {
    state_ = BallState{};
    samples_.clear();
  }

  // One simulation step without observation. `moving` is false before
  // kick-off, when the server stops everything.
  void Predict(const ServerParam& sp, bool moving);

  // `self_pos`, `face`, `self_vel` in our frame, for the see's time;
  // `focus_point` (our frame) is the v18 focus point of that see, nullopt
  // for the observer itself.
  void OnSee(const brain::v1::SeenBall& ball, const Vector2D& self_pos, double face,
             const Vector2D& self_vel, const ServerParam& sp,
             const std::optional<Vector2D>& focus_point = std::nullopt);

  // Our kick `cmd` from `self_pos` facing `body` (our frame, the decision's
  // estimate): the velocity of the estimate and of every hypothesis becomes
  // the one right after the kick, so the next Predict moves the kicked
  // ball. Nothing when the ball is not kickable in the estimate or never
  // seen.
  void OnOwnKick(const KickModel& model, const Vector2D& self_pos, double body,
                 const KickCommand& cmd);

  // sense_body said the ball collided with us in the last step: the server
  // pushed it out to `radius` (player_size + ball_size) from `self_pos`
  // (our new position) and reversed its velocity (v *= -0.1), so the
  // prediction of every hypothesis is corrected the same way.
  void OnCollision(const Vector2D& self_pos, double radius);

  // The distance the server reports for true distance `d` and focus
  // distance `f` (before the final 0.1 rounding), with log step `step`.
  static double ObservedDist(double d, double f, double step);

  // A teammate's report (our frame) of the ball `age` steps ago;
  // `sender_dist` is the sender's distance to the ball (< 0: unknown, no
  // constraint for the next see). `kick`: the sender kicked the ball `age`
  // steps ago and `vel` is what its kick gave; then any estimate of ours
  // not seen this cycle (pos_count >= 1) predates the kick and is replaced
  // (count `age`), where a plain report replaces only an estimate older
  // than heard_count.
  void OnHeard(const Vector2D& pos, const Vector2D& vel, int age, const ServerParam& sp,
               double sender_dist = -1.0, bool kick = false);

  // Whether this cycle's see was narrowed by a heard report (for tests and
  // diagnosis).
  bool last_see_used_heard() const { return last_see_used_heard_; }

  // Referee restarts put the ball at rest.
  void SetStopped() {
    state_.vel = Vector2D();
    state_.vel_count = std::min(state_.vel_count, 1);
    for (Sample& s : samples_) s.vel = Vector2D();
  }

  const BallState& state() const { return state_; }

 private:
  struct Sample {
    Vector2D pos;
    Vector2D vel;
  };

  // The range-narrowing step after the raw update; `keep` is false when
  // the earlier set cannot hold the ball any more (referee move, no
  // estimate).
  void Narrow(const brain::v1::SeenBall& ball, const Vector2D& self_pos, double abs_dir,
              const Vector2D& self_vel, const Vector2D& focus, bool keep);

  Options options_;
  // Q(x) of the see's distances at options_.dist_quant_step (Narrow).
  LogQuantizer dist_quant_;
  std::vector<Sample> samples_;
  FastRandom rng_{20261213};
  BallState state_;
  Vector2D last_seen_pos_;
  int last_seen_age_ = 1000;
  // The heard disk for the current cycle (cleared by Predict).
  bool heard_valid_ = false;
  Vector2D heard_pos_;
  Vector2D heard_vel_;
  double heard_radius_ = 0.0;
  bool last_see_used_heard_ = false;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_BALL_TRACKER_H_
