#include "service/world/perception/motion_model.h"

#include <cmath>
#include <cstddef>

namespace ss2d {

void MotionModel::Reset() {
  for (Fit& f : fits_) f.Reset();
}

int MotionModel::samples(int unum) const {
  if (unum < 1 || unum > 11) return 0;
  return fits_[static_cast<size_t>(unum)].samples();
}

MotionModel::Fit::Params MotionModel::params() const {
  Fit::Params p;
  p.min_samples = options_.min_samples;
  p.ridge = options_.ridge;
  p.refit_interval = options_.refit_interval;
  p.first_ridged = 0;  // every term scales with the cycles: all are penalized
  return p;
}

MotionModel::Fit::Features MotionModel::FeaturesOf(const Sighting& from, const Vector2D& ball_now,
                                                   int cycles) const {
  const double k = static_cast<double>(cycles);
  const Vector2D to_ball = ball_now - from.pos;
  const double dist = to_ball.Length();
  const Vector2D dir = dist > 1e-6 ? to_ball / dist : Vector2D();
  const double near = dist < options_.near_ball ? 1.0 : 0.0;
  const Vector2D ball_moved = ball_now - from.ball;
  Fit::Features f;
  f << k, k * from.vel.x, k * from.vel.y, ball_moved.x, ball_moved.y, k * dir.x, k * dir.y,
      k * near * dir.x, k * near * dir.y, k * from.pos.x / kFitHalfLength,
      k * from.pos.y / kFitHalfWidth, k * ball_now.x / kFitHalfLength,
      k * ball_now.y / kFitHalfWidth;
  return f;
}

void MotionModel::Add(int unum, const Sighting& from, const Vector2D& ball_now, int cycles,
                      const Vector2D& pos_now) {
  if (cycles < 1) return;
  const Fit::Features f = FeaturesOf(from, ball_now, cycles);
  const Vector2D moved = pos_now - from.pos;
  const Fit::Params p = params();
  fits_[0].Add(f, moved, p);
  if (options_.per_player && unum >= 1 && unum <= 11) {
    fits_[static_cast<size_t>(unum)].Add(f, moved, p);
  }
}

std::optional<Vector2D> MotionModel::Predict(int unum, const Sighting& from,
                                             const Vector2D& ball_now, int cycles) const {
  const Fit* fit = &fits_[0];
  if (options_.per_player && unum >= 1 && unum <= 11 && fits_[static_cast<size_t>(unum)].valid()) {
    fit = &fits_[static_cast<size_t>(unum)];
  }
  const std::optional<Vector2D> moved = fit->Predict(FeaturesOf(from, ball_now, cycles));
  if (!moved) return std::nullopt;
  return from.pos + *moved;
}

}  // namespace ss2d
