// RidgeFit: an online ridge regression of a position (x, y) on N features,
// the fit behind RoleModel and MotionModel.
//
// Add accumulates X'X and X'Y (O(N^2)) and refits -- solves (X'X + ridge *
// I') b = X'Y by LDLT, I' the identity from feature `first_ridged` on (so
// an intercept in feature 0 can stay unpenalized) -- every refit_interval
// samples, and at once when min_samples is first reached. Predict is O(N)
// and gives nothing until a fit with min_samples samples solved to finite
// coefficients. Thread-safety: none.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_RIDGE_FIT_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_RIDGE_FIT_H_

#include <optional>

#include "Eigen/Dense"
#include "service/geom/vector2d.h"

namespace ss2d {

// Half the pitch, by which the learned models scale places so that their
// features are O(1) over the field.
inline constexpr double kFitHalfLength = 52.5;
inline constexpr double kFitHalfWidth = 34.0;

template <int N>
class RidgeFit {
 public:
  using Features = Eigen::Matrix<double, N, 1>;
  struct Params {
    int min_samples = 100;
    double ridge = 1.0;
    int refit_interval = 25;
    int first_ridged = 0;
  };

  RidgeFit() { Reset(); }

  void Reset() {
    xtx_.setZero();
    xty_.setZero();
    coef_.setZero();
    n_ = 0;
    since_refit_ = 0;
    valid_ = false;
  }

  void Add(const Features& f, const Vector2D& y, const Params& params) {
    xtx_.noalias() += f * f.transpose();
    xty_.col(0) += f * y.x;
    xty_.col(1) += f * y.y;
    ++n_;
    if (++since_refit_ >= params.refit_interval || (!valid_ && n_ >= params.min_samples)) {
      Refit(params);
    }
  }

  std::optional<Vector2D> Predict(const Features& f) const {
    if (!valid_) return std::nullopt;
    return Vector2D(coef_.col(0).dot(f), coef_.col(1).dot(f));
  }

  int samples() const { return n_; }
  bool valid() const { return valid_; }

 private:
  void Refit(const Params& params) {
    since_refit_ = 0;
    if (n_ < params.min_samples) return;
    Eigen::Matrix<double, N, N> a = xtx_;
    for (int i = params.first_ridged; i < N; ++i) a(i, i) += params.ridge;
    Eigen::LDLT<Eigen::Matrix<double, N, N>> ldlt(a);
    if (ldlt.info() != Eigen::Success) return;
    const Eigen::Matrix<double, N, 2> coef = ldlt.solve(xty_);
    if (!coef.allFinite()) return;
    coef_ = coef;
    valid_ = true;
  }

  Eigen::Matrix<double, N, N> xtx_;
  Eigen::Matrix<double, N, 2> xty_;
  Eigen::Matrix<double, N, 2> coef_;
  int n_ = 0;
  int since_refit_ = 0;
  bool valid_ = false;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_RIDGE_FIT_H_
