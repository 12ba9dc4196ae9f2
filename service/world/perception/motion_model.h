// MotionModel: where a player has gone `cycles` cycles after he was last
// seen, given where the ball has gone since -- the run of an unseen player,
// learned online from this match's re-sightings.
//
// Ridge regressions of the player's displacement since the
// sighting on features of that sighting (his position, his velocity when it
// was seen, the ball then) and of the ball now, each term scaled by the
// cycles unseen so that one fit serves every count: the constant drift,
// his seen velocity, the ball's displacement, the direction to the ball
// (and that direction again when it is within near_ball metres: the chase),
// his place and the ball's on the pitch: one fit for the whole team and,
// with Options::per_player, one per uniform number (a back and a forward
// of a formation run differently), used once it has min_samples samples
// (the team's fit until then). Add takes a re-sighting (the player seen
// again `cycles` after the sighting, at `pos_now`); Predict gives the
// fitted position.
//
// How well (docs/TEAM.md "Session 31"): fitted offline to 12 recorded
// matches of helios-base from their true states (.rcg) and tried on 2
// others, the team's fit put a player 3-10 cycles after a state 1.09 m from
// his place (p50) against 1.37 m for running on at his velocity and 2.04 m
// for standing still. Online, in the tracker (PlayerTracker::Options::
// learned_motion, per player), replaying a recorded match against its .rcg:
// the opponents unseen 3-5 cycles 0.90 m off (p50) instead of 1.16, 6-10
// cycles 1.97 instead of 2.53.
//
// Add is O(features^2) (a refit every refit_interval samples, O(features^3)),
// Predict O(features). Thread-safety: none; one instance per team per
// tracker.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_MOTION_MODEL_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_MOTION_MODEL_H_

#include <array>
#include <optional>

#include "service/geom/vector2d.h"
#include "service/world/perception/ridge_fit.h"

namespace ss2d {

class MotionModel {
 public:
  struct Options {
    // The fit is used once it has this many samples.
    int min_samples = 200;
    // Ridge weight on every term (in samples' worth).
    double ridge = 1.0;
    // Samples between two refits.
    int refit_interval = 50;
    // Metres from the ball within which the chase terms apply.
    double near_ball = 15.0;
    // A fit per uniform number besides the team's.
    bool per_player = true;
  };
  // What was known when the player was last seen (our frame).
  struct Sighting {
    Vector2D pos;
    Vector2D vel;  // zero when the see gave none
    Vector2D ball;
  };
  static constexpr int kFeatures = 13;

  MotionModel() : MotionModel(Options{}) {}
  explicit MotionModel(const Options& options) : options_(options) { Reset(); }

  void Reset();
  // Player `unum` (1..11; 0: unknown, the team's fit only), last seen as
  // `from`, was seen again `cycles` (>= 1) later at `pos_now` with the ball
  // at `ball_now`. Other counts are ignored.
  void Add(int unum, const Sighting& from, const Vector2D& ball_now, int cycles,
           const Vector2D& pos_now);
  // Where player `unum`, last seen as `from`, is `cycles` later with the
  // ball at `ball_now`: by his own fit when it is ready, else the team's;
  // nullopt while neither has min_samples.
  std::optional<Vector2D> Predict(int unum, const Sighting& from, const Vector2D& ball_now,
                                  int cycles) const;
  // Samples of the team's fit, or of `unum`'s own.
  int samples() const { return fits_[0].samples(); }
  int samples(int unum) const;

 private:
  using Fit = RidgeFit<kFeatures>;
  Fit::Features FeaturesOf(const Sighting& from, const Vector2D& ball_now, int cycles) const;
  Fit::Params params() const;

  Options options_;
  // [0] the team's, [1..11] per uniform number.
  std::array<Fit, 12> fits_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_MOTION_MODEL_H_
