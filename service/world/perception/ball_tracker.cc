#include "service/world/perception/ball_tracker.h"

#include <algorithm>

#include "service/geom/angle.h"

namespace ss2d {

void BallTracker::Predict(const ServerParam& sp, bool moving) {
  if (moving) {
    state_.pos += state_.vel;
    state_.vel *= sp.ball_decay;
  } else {
    state_.vel = Vector2D();
  }
  if (state_.pos_count < 1000) ++state_.pos_count;
  if (state_.vel_count < 1000) ++state_.vel_count;
  if (last_seen_age_ < 1000) ++last_seen_age_;
}

void BallTracker::OnSee(const brain::v1::SeenBall& ball, const Vector2D& self_pos, double face,
                        const Vector2D& self_vel, const ServerParam& sp) {
  const double abs_dir = face + ball.direction();
  const Vector2D pos = self_pos + Vector2D::Polar(ball.distance(), abs_dir);
  const bool had_estimate = state_.pos_count < 1000;
  const double gate = options_.reset_gate + 0.1 * ball.distance();
  const bool contradicts = had_estimate && pos.Dist(state_.pos) > gate;

  if (ball.has_dist_change() && ball.has_dir_change()) {
    const Vector2D e = Vector2D::Polar(1.0, abs_dir);
    const Vector2D e_perp(-e.y, e.x);
    state_.vel = self_vel + e * ball.dist_change() +
                 e_perp * (DegToRad(ball.dir_change()) * ball.distance());
    state_.vel_count = 0;
  } else if (contradicts || !had_estimate) {
    const double gap_speed =
        last_seen_age_ >= 1 ? pos.Dist(last_seen_pos_) / static_cast<double>(last_seen_age_) : 0.0;
    // Faster than any ball can move: the referee moved it (kick-off after a
    // goal, free kick), it did not roll there.
    if (last_seen_age_ >= 1 && last_seen_age_ <= 3 && gap_speed <= sp.ball_speed_max) {
      // Mean velocity over the gap, taken to the current step's decay.
      state_.vel = (pos - last_seen_pos_) / static_cast<double>(last_seen_age_) * sp.ball_decay;
      state_.vel_count = last_seen_age_;
    } else {
      state_.vel = Vector2D();
      state_.vel_count = 1000;
    }
  }
  state_.pos = pos;
  state_.pos_count = 0;
  last_seen_pos_ = pos;
  last_seen_age_ = 0;
}

void BallTracker::OnHeard(const Vector2D& pos, const Vector2D& vel, int age,
                          const ServerParam& sp) {
  const int count = std::max(options_.heard_count, age);
  if (state_.pos_count <= count) return;  // ours is at least as fresh
  Vector2D p = pos, v = vel;
  for (int i = 0; i < age; ++i) {
    p += v;
    v *= sp.ball_decay;
  }
  state_.pos = p;
  state_.vel = v;
  state_.pos_count = count;
  state_.vel_count = count;
}

}  // namespace ss2d
