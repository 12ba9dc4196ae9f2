#include "service/world/perception/role_model.h"

#include <cmath>
#include <cstddef>

namespace ss2d {
namespace {

// Half the pitch: features are O(1) over the field.
constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;

}  // namespace

void RoleModel::Reset() {
  for (Fit& f : fits_) {
    f.xtx.setZero();
    f.xty.setZero();
    f.coef.setZero();
    f.n = 0;
    f.since_refit = 0;
    f.valid = false;
  }
}

RoleModel::Features RoleModel::FeaturesOf(const Vector2D& ball) {
  const double x = ball.x / kHalfLength;
  const double y = ball.y / kHalfWidth;
  Features f;
  f << 1.0, x, y, x * x, y * y, x * y, std::fabs(y);
  return f;
}

void RoleModel::Add(int unum, const Vector2D& ball, const Vector2D& pos) {
  if (unum < 1 || unum > 11) return;
  Fit& fit = fits_[static_cast<size_t>(unum)];
  const Features f = FeaturesOf(ball);
  fit.xtx.noalias() += f * f.transpose();
  fit.xty.col(0) += f * pos.x;
  fit.xty.col(1) += f * pos.y;
  ++fit.n;
  if (++fit.since_refit >= options_.refit_interval ||
      (!fit.valid && fit.n >= options_.min_samples)) {
    Refit(fit);
  }
}

void RoleModel::Refit(Fit& fit) const {
  fit.since_refit = 0;
  if (fit.n < options_.min_samples) return;
  Eigen::Matrix<double, kFeatures, kFeatures> a = fit.xtx;
  for (int i = 1; i < kFeatures; ++i) a(i, i) += options_.ridge;
  Eigen::LDLT<Eigen::Matrix<double, kFeatures, kFeatures>> ldlt(a);
  if (ldlt.info() != Eigen::Success) return;
  fit.coef = ldlt.solve(fit.xty);
  fit.valid = fit.coef.allFinite();
}

std::optional<Vector2D> RoleModel::Predict(int unum, const Vector2D& ball) const {
  if (unum < 1 || unum > 11) return std::nullopt;
  const Fit& fit = fits_[static_cast<size_t>(unum)];
  if (!fit.valid) return std::nullopt;
  const Features f = FeaturesOf(ball);
  return Vector2D(fit.coef.col(0).dot(f), fit.coef.col(1).dot(f));
}

int RoleModel::samples(int unum) const {
  if (unum < 1 || unum > 11) return 0;
  return fits_[static_cast<size_t>(unum)].n;
}

}  // namespace ss2d
