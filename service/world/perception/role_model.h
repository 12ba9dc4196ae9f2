// RoleModel: where each player of one team stands as a function of the
// ball's position -- his role in the team's formation -- learned online
// from this match's observations.
//
// Per uniform number, a ridge regression of the player's position on
// features of the ball's position (1, x, y, x^2, y^2, xy, |y|, each scaled
// to the pitch), from the samples Add is given (a player seen with the ball
// known, in play). Predict returns the fitted position once the player has
// min_samples samples. Both teams of a formation-based side (helios-base
// and ours) move with the ball this way: on a recorded match a player's
// position 40 cycles after he was last seen is 3.8-4.6 m from this fit
// (p50) against 8-10 m from his last position (docs/TEAM.md "Session 28").
//
// The fit is refreshed every refit_interval samples of that player, so
// Add is O(features^2) and Predict O(features). Thread-safety: none; one
// instance per team per tracker.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_ROLE_MODEL_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_ROLE_MODEL_H_

#include <array>
#include <optional>

#include "service/geom/vector2d.h"
#include "service/world/perception/ridge_fit.h"

namespace ss2d {

class RoleModel {
 public:
  struct Options {
    // A player's fit is used once it has this many samples.
    int min_samples = 100;
    // Ridge weight on the non-constant terms (in samples' worth): with
    // few samples the fit stays near the player's mean position.
    double ridge = 1.0;
    // Samples of one player between two refits.
    int refit_interval = 25;
  };
  static constexpr int kFeatures = 7;

  RoleModel() : RoleModel(Options{}) {}
  explicit RoleModel(const Options& options) : options_(options) { Reset(); }

  void Reset();
  // Player `unum` (1..11) was at `pos` with the ball at `ball`. Other
  // numbers are ignored.
  void Add(int unum, const Vector2D& ball, const Vector2D& pos);
  // Where `unum` stands with the ball at `ball`, or nullopt while he has
  // fewer than min_samples samples.
  std::optional<Vector2D> Predict(int unum, const Vector2D& ball) const;
  int samples(int unum) const;

 private:
  using Fit = RidgeFit<kFeatures>;
  static Fit::Features FeaturesOf(const Vector2D& ball);
  Fit::Params params() const;

  Options options_;
  std::array<Fit, 12> fits_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_ROLE_MODEL_H_
