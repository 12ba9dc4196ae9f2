#include "service/world/perception/self_localizer.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "absl/status/status.h"
#include "service/geom/angle.h"
#include "service/world/perception/landmarks.h"

namespace ss2d {
namespace {

constexpr int kMaxFlags = 64;

struct FlagObs {
  Vector2D global;  // the flag's known position
  Vector2D rel;     // polar(dist, dir): its position in the face frame
  double dist = 0.0;
  double dir = 0.0;  // degrees, relative to the face
  double w_dist = 0.0;
  double w_pos = 0.0;  // weight of the point estimate (1 / total variance)
};

// The weighted mean position given `face`, and the weighted spread of the
// per-flag estimates around it (the consistency score of `face`).
Vector2D MeanPosition(const std::array<FlagObs, kMaxFlags>& obs, int n, double face,
                      double* spread) {
  Vector2D sum;
  double wsum = 0.0;
  for (int i = 0; i < n; ++i) {
    const FlagObs& o = obs[static_cast<size_t>(i)];
    sum += (o.global - Vector2D::Polar(o.dist, face + o.dir)) * o.w_pos;
    wsum += o.w_pos;
  }
  const Vector2D mean = sum / wsum;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const FlagObs& o = obs[static_cast<size_t>(i)];
    s += o.w_pos * (o.global - Vector2D::Polar(o.dist, face + o.dir)).SquaredDist(mean);
  }
  if (spread != nullptr) *spread = s;
  return mean;
}

}  // namespace

SelfPose ToOurFrame(const SelfPose& global, Side side) {
  SelfPose p = global;
  p.pos = FromGlobal(global.pos, side);
  p.face = AngleFromGlobal(global.face, side);
  return p;
}

absl::StatusOr<SelfPose> SelfLocalizer::Localize(const brain::v1::See& see,
                                                 std::optional<double> prior_face) const {
  std::array<FlagObs, kMaxFlags> obs;
  int n = 0;
  const double dir_var = DegToRad(options_.dir_sigma_deg) * DegToRad(options_.dir_sigma_deg);
  for (const brain::v1::SeenMarker& m : see.markers()) {
    if (!m.in_view() || n >= kMaxFlags) continue;
    if (m.distance() > options_.max_flag_dist) continue;
    const std::optional<Vector2D> g = LandmarkPosition(m.name());
    if (!g) continue;
    FlagObs& o = obs[static_cast<size_t>(n++)];
    o.global = *g;
    o.dist = m.distance();
    o.dir = m.direction();
    o.rel = Vector2D::Polar(o.dist, o.dir);
    const double sd = options_.flag_dist_rel_sigma * o.dist;
    const double dist_var = sd * sd + options_.dist_round_sigma * options_.dist_round_sigma;
    o.w_dist = 1.0 / dist_var;
    o.w_pos = 1.0 / (dist_var + o.dist * o.dist * dir_var);
  }
  if (n == 0) return absl::NotFoundError("see has no named flag");

  // Face from the nearest usable line (inside-the-pitch reading). The
  // server sends exactly one line to a player inside the pitch and up to two
  // outside it (sendLines), so two lines mean the outside reading, as
  // librcsc reads them; with one, both readings are candidates below.
  std::optional<double> line_face;
  double line_dist = 0.0;
  int named_lines = 0;
  for (const brain::v1::SeenLine& l : see.lines()) {
    const std::optional<FieldLine> line = LineByName(l.name());
    if (!line) continue;
    ++named_lines;
    if (l.direction() == 0.0) continue;  // 0: sight ~ +-90, ambiguous
    if (line_face && l.distance() >= line_dist) continue;
    // calcLineDir: reported = sight - 90 (sight > 0) or sight + 90 (sight < 0),
    // with sight = line_normal - face.
    const double sight = l.direction() < 0.0 ? l.direction() + 90.0 : l.direction() - 90.0;
    line_face = NormalizeAngle(line->outward_normal - sight);
    line_dist = l.distance();
  }

  std::array<double, 3> candidates{};
  int n_cand = 0;
  if (line_face) {
    const double inside = *line_face, outside = NormalizeAngle(*line_face + 180.0);
    if (named_lines >= 2) {
      candidates[static_cast<size_t>(n_cand++)] = outside;
    } else {
      candidates[static_cast<size_t>(n_cand++)] = inside;
      candidates[static_cast<size_t>(n_cand++)] = outside;
    }
  }
  if (n >= 2) {
    // Weighted 2-D Procrustes: the rotation taking face-frame points onto
    // global points.
    Vector2D rc, gc;
    double wsum = 0.0;
    for (int i = 0; i < n; ++i) {
      const FlagObs& o = obs[static_cast<size_t>(i)];
      rc += o.rel * o.w_pos;
      gc += o.global * o.w_pos;
      wsum += o.w_pos;
    }
    rc = rc / wsum;
    gc = gc / wsum;
    double s_cross = 0.0, s_dot = 0.0;
    for (int i = 0; i < n; ++i) {
      const FlagObs& o = obs[static_cast<size_t>(i)];
      const Vector2D a = o.rel - rc;
      const Vector2D b = o.global - gc;
      s_cross += o.w_pos * a.Cross(b);
      s_dot += o.w_pos * a.Dot(b);
    }
    if (s_cross != 0.0 || s_dot != 0.0) {
      candidates[static_cast<size_t>(n_cand++)] = RadToDeg(std::atan2(s_cross, s_dot));
    }
  }
  if (n_cand == 0) {
    if (!prior_face) return absl::FailedPreconditionError("one flag, no line and no prior face");
    candidates[static_cast<size_t>(n_cand++)] = *prior_face;
  }

  // The candidate whose flags agree best; a pose no player can have (off
  // the pitch beyond its margin) loses to any other. One flag agrees with
  // every face, so then the face nearest the prior wins, else the first.
  double face = candidates[0];
  Vector2D pos;
  double best_spread = 0.0, best_prior_diff = 0.0;
  bool best_possible = false;
  for (int c = 0; c < n_cand; ++c) {
    const double cand = candidates[static_cast<size_t>(c)];
    double spread = 0.0;
    const Vector2D p = MeanPosition(obs, n, cand, &spread);
    const bool possible =
        std::fabs(p.x) <= options_.max_abs_x && std::fabs(p.y) <= options_.max_abs_y;
    const double prior_diff = prior_face ? std::fabs(AngleDiff(cand, *prior_face)) : 0.0;
    bool better = c == 0;
    if (!better && possible != best_possible) {
      better = possible;
    } else if (!better && n >= 2) {
      better = spread < best_spread;
    } else if (!better) {
      better = prior_diff < best_prior_diff;
    }
    if (better) {
      face = cand;
      pos = p;
      best_spread = spread;
      best_prior_diff = prior_diff;
      best_possible = possible;
    }
  }
  // The line constrains the face only when its reading (inside/outside)
  // agrees with the chosen candidate.
  const bool use_line = line_face && (std::fabs(AngleDiff(face, *line_face)) < 90.0 ||
                                      std::fabs(AngleDiff(face, *line_face + 180.0)) < 90.0);
  double line_obs = 0.0;
  if (use_line) {
    line_obs = std::fabs(AngleDiff(face, *line_face)) < 90.0 ? *line_face
                                                             : NormalizeAngle(*line_face + 180.0);
  }

  // Gauss-Newton over (x, y, face[rad]).
  double f = DegToRad(face);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (int it = 0; it <= options_.iterations; ++it) {
    h.setZero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      const FlagObs& o = obs[static_cast<size_t>(i)];
      const double dx = o.global.x - pos.x, dy = o.global.y - pos.y;
      const double r2 = dx * dx + dy * dy;
      const double r = std::sqrt(r2);
      if (r < 0.05) continue;
      // Distance: model r, d(r)/d(x, y) = -(dx, dy) / r.
      const Eigen::Vector3d jd(-dx / r, -dy / r, 0.0);
      const double ed = o.dist - r;
      h += o.w_dist * jd * jd.transpose();
      g += o.w_dist * ed * jd;
      // Direction: model atan2(dy, dx) - face.
      const Eigen::Vector3d ja(dy / r2, -dx / r2, -1.0);
      const double ea = DegToRad(AngleDiff(o.dir, RadToDeg(std::atan2(dy, dx) - f)));
      h += (1.0 / dir_var) * ja * ja.transpose();
      g += (1.0 / dir_var) * ea * ja;
    }
    if (use_line) {
      const Eigen::Vector3d jl(0.0, 0.0, 1.0);
      const double el = DegToRad(AngleDiff(line_obs, RadToDeg(f)));
      h += (1.0 / dir_var) * jl * jl.transpose();
      g += (1.0 / dir_var) * el * jl;
    }
    if (it == options_.iterations) break;  // last pass: only the covariance
    // A tiny prior on the face keeps a single-flag, line-less solve regular.
    Eigen::Matrix3d hr = h;
    hr(2, 2) += 1e-6;
    hr(0, 0) += 1e-9;
    hr(1, 1) += 1e-9;
    const Eigen::Vector3d step = hr.ldlt().solve(g);
    if (!step.allFinite()) break;
    pos.x += step(0);
    pos.y += step(1);
    f += step(2);
    if (step.head<2>().squaredNorm() < 1e-8 && std::fabs(step(2)) < 1e-7) break;
  }

  SelfPose out;
  out.pos = pos;
  out.face = NormalizeAngle(RadToDeg(f));
  out.flags_used = n;
  out.used_line = use_line;
  Eigen::Matrix3d hr = h;
  hr(2, 2) += 1e-6;
  const Eigen::Matrix3d cov = hr.inverse();
  if (cov.allFinite()) {
    out.pos_sigma = std::sqrt(std::max(0.0, cov(0, 0) + cov(1, 1)));
    out.face_sigma = RadToDeg(std::sqrt(std::max(0.0, cov(2, 2))));
  }
  if (!std::isfinite(out.pos.x) || !std::isfinite(out.pos.y)) {
    return absl::InternalError("localization diverged");
  }
  return out;
}

}  // namespace ss2d
