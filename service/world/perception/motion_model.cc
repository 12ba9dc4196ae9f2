#include "service/world/perception/motion_model.h"

#include <cmath>
#include <cstddef>

namespace ss2d {
namespace {

// Half the pitch: positions are O(1) over the field.
constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;

}  // namespace

void MotionModel::Reset() {
  for (Fit& f : fits_) {
    f.xtx.setZero();
    f.xty.setZero();
    f.coef.setZero();
    f.n = 0;
    f.since_refit = 0;
    f.valid = false;
  }
}

int MotionModel::samples(int unum) const {
  if (unum < 1 || unum > 11) return 0;
  return fits_[static_cast<size_t>(unum)].n;
}

MotionModel::Features MotionModel::FeaturesOf(const Sighting& from, const Vector2D& ball_now,
                                              int cycles) const {
  const double k = static_cast<double>(cycles);
  const Vector2D to_ball = ball_now - from.pos;
  const double dist = to_ball.Length();
  const Vector2D dir = dist > 1e-6 ? to_ball / dist : Vector2D();
  const double near = dist < options_.near_ball ? 1.0 : 0.0;
  const Vector2D ball_moved = ball_now - from.ball;
  Features f;
  f << k, k * from.vel.x, k * from.vel.y, ball_moved.x, ball_moved.y, k * dir.x, k * dir.y,
      k * near * dir.x, k * near * dir.y, k * from.pos.x / kHalfLength, k * from.pos.y / kHalfWidth,
      k * ball_now.x / kHalfLength, k * ball_now.y / kHalfWidth;
  return f;
}

void MotionModel::Add(int unum, const Sighting& from, const Vector2D& ball_now, int cycles,
                      const Vector2D& pos_now) {
  if (cycles < 1) return;
  const Features f = FeaturesOf(from, ball_now, cycles);
  const Vector2D moved = pos_now - from.pos;
  Add(fits_[0], f, moved);
  if (options_.per_player && unum >= 1 && unum <= 11) {
    Add(fits_[static_cast<size_t>(unum)], f, moved);
  }
}

void MotionModel::Add(Fit& fit, const Features& f, const Vector2D& moved) const {
  fit.xtx.noalias() += f * f.transpose();
  fit.xty.col(0) += f * moved.x;
  fit.xty.col(1) += f * moved.y;
  ++fit.n;
  if (++fit.since_refit >= options_.refit_interval ||
      (!fit.valid && fit.n >= options_.min_samples)) {
    Refit(fit);
  }
}

void MotionModel::Refit(Fit& fit) const {
  fit.since_refit = 0;
  if (fit.n < options_.min_samples) return;
  Eigen::Matrix<double, kFeatures, kFeatures> a = fit.xtx;
  for (int i = 0; i < kFeatures; ++i) a(i, i) += options_.ridge;
  Eigen::LDLT<Eigen::Matrix<double, kFeatures, kFeatures>> ldlt(a);
  if (ldlt.info() != Eigen::Success) return;
  const Eigen::Matrix<double, kFeatures, 2> coef = ldlt.solve(fit.xty);
  if (!coef.allFinite()) return;
  fit.coef = coef;
  fit.valid = true;
}

std::optional<Vector2D> MotionModel::Predict(int unum, const Sighting& from,
                                             const Vector2D& ball_now, int cycles) const {
  const Fit* fit = &fits_[0];
  if (options_.per_player && unum >= 1 && unum <= 11 && fits_[static_cast<size_t>(unum)].valid) {
    fit = &fits_[static_cast<size_t>(unum)];
  }
  if (!fit->valid) return std::nullopt;
  const Features f = FeaturesOf(from, ball_now, cycles);
  return from.pos + Vector2D(fit->coef.col(0).dot(f), fit->coef.col(1).dot(f));
}

}  // namespace ss2d
