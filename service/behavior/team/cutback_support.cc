#include "service/behavior/team/cutback_support.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace ss2d {
namespace {

bool IsSupporterUnum(int unum) { return unum >= 6 && unum <= 11; }

}  // namespace

std::vector<Vector2D> CutbackSupport::Spots(const WorldState& w, const ServerParam& sp,
                                            const Vector2D& ball_at) const {
  const SupportOptions& o = options_;
  std::vector<Vector2D> spots;
  if (ball_at.x < o.cutback_min_ball_x || std::fabs(ball_at.y) < o.cutback_min_ball_abs_y) {
    return spots;
  }
  const double side = ball_at.y >= 0.0 ? 1.0 : -1.0;
  const double max_x =
      std::min(sp.pitch_length * 0.5 - o.pitch_inset, w.offside_line_x - o.offside_margin);
  const double max_y = sp.pitch_width * 0.5 - o.pitch_inset;
  auto keep_in = [&](Vector2D p) {
    p.x = std::min(p.x, max_x);
    p.y = std::clamp(p.y, -max_y, max_y);
    return p;
  };
  spots.push_back(keep_in({ball_at.x - o.cutback_back_dist, ball_at.y * o.cutback_y_share}));
  if (o.cutback_supporters >= 2) {
    spots.push_back(keep_in({o.cutback_far_x, -side * o.cutback_far_abs_y}));
  }
  return spots;
}

std::optional<Vector2D> CutbackSupport::Target(const DecisionContext& ctx, const Vector2D& ball_at,
                                               int receiver_index) const {
  const WorldState& w = ctx.world();
  if (!IsSupporterUnum(w.self.unum)) return std::nullopt;
  const std::vector<Vector2D> spots = Spots(w, ctx.sp(), ball_at);
  if (spots.empty()) return std::nullopt;
  struct Candidate {
    int unum;
    Vector2D pos;
    bool taken = false;
  };
  std::vector<Candidate> candidates = {{w.self.unum, w.self.pos}};
  for (size_t i = 0; i < w.teammates.size(); ++i) {
    const PlayerState& t = w.teammates[i];
    if (static_cast<int>(i) == receiver_index || !IsSupporterUnum(t.unum)) continue;
    candidates.push_back({t.unum, t.pos});
  }
  for (const Vector2D& spot : spots) {
    Candidate* best = nullptr;
    double best_dist = std::numeric_limits<double>::max();
    for (Candidate& c : candidates) {
      if (c.taken) continue;
      const double d = c.pos.Dist(spot);
      if (d < best_dist - 1e-9 ||
          (std::fabs(d - best_dist) <= 1e-9 && best && c.unum < best->unum)) {
        best = &c;
        best_dist = d;
      }
    }
    if (best == nullptr) break;
    if (best->unum == w.self.unum) return spot;
    best->taken = true;
  }
  return std::nullopt;
}

}  // namespace ss2d
