#include "service/world/perception/role_model.h"

#include <cmath>
#include <cstddef>

namespace ss2d {

void RoleModel::Reset() {
  for (Fit& f : fits_) f.Reset();
}

RoleModel::Fit::Params RoleModel::params() const {
  Fit::Params p;
  p.min_samples = options_.min_samples;
  p.ridge = options_.ridge;
  p.refit_interval = options_.refit_interval;
  p.first_ridged = 1;  // the constant term is the player's mean place
  return p;
}

RoleModel::Fit::Features RoleModel::FeaturesOf(const Vector2D& ball) {
  const double x = ball.x / kFitHalfLength;
  const double y = ball.y / kFitHalfWidth;
  Fit::Features f;
  f << 1.0, x, y, x * x, y * y, x * y, std::fabs(y);
  return f;
}

void RoleModel::Add(int unum, const Vector2D& ball, const Vector2D& pos) {
  if (unum < 1 || unum > 11) return;
  fits_[static_cast<size_t>(unum)].Add(FeaturesOf(ball), pos, params());
}

std::optional<Vector2D> RoleModel::Predict(int unum, const Vector2D& ball) const {
  if (unum < 1 || unum > 11) return std::nullopt;
  return fits_[static_cast<size_t>(unum)].Predict(FeaturesOf(ball));
}

int RoleModel::samples(int unum) const {
  if (unum < 1 || unum > 11) return 0;
  return fits_[static_cast<size_t>(unum)].samples();
}

}  // namespace ss2d
