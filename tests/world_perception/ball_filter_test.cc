// BallTracker's range-narrowing filter against the v18 quantizer
// (see_synth.h: Quantize(exp(Quantize(ln(d + EPS), 0.1)), 0.1), integer
// directions, DistChg / DirChg): a stationary and a rolling ball seen every
// cycle from 30-50 m by a walking observer, many seeded random cases. The
// filtered error after several sightings must be well below the raw
// sighting's error (p50 and p95; the 1 m p95 target is not reached, see
// the measured numbers below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "service/params/server_param.h"
#include "service/world/perception/ball_tracker.h"
#include "tests/world_perception/see_synth.h"

namespace ss2d {
namespace {

using testing::Mover;
using testing::Pose;
using testing::SeeSynth;

double P95(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(0.95 * static_cast<double>(v.size() - 1))];
}

struct Result {
  double raw_p50 = 0.0;
  double filtered_p50 = 0.0;
  double raw_p95 = 0.0;
  double filtered_p95 = 0.0;
};

// `cases` seeded runs of `sees` cycles; errors scored from sighting
// `warmup` on. `ball_speed` is the initial speed range (0 = stationary).
// Our own pose as the tracker gets it has Gaussian errors `pos_sigma` (m,
// per axis) and `face_sigma` (deg), like the self localizer's.
// With `focus` the focus point is put on the tracker's predicted ball for
// the next see (as skills/focus_policy does; the server's focus distance
// limit is 40 m).
Result RunCases(unsigned seed, double speed_min, double speed_max, int cases, int sees, int warmup,
                double pos_sigma = 1e-12, double face_sigma = 1e-12, bool focus = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ua(-180, 180), ud(30, 50), us(speed_min, speed_max),
      uw(0.0, 0.6);
  const ServerParam sp;
  const SeeSynth synth;
  std::vector<double> raw_err, filt_err;
  for (int c = 0; c < cases; ++c) {
    Pose self;
    self.pos = {0.0, 0.0};
    self.vel = Vector2D::Polar(uw(rng), ua(rng));
    Mover ball;
    const double d0 = ud(rng);
    ball.pos = Vector2D::Polar(d0, ua(rng));
    // Rolling: roughly across or along the line of sight, not out of range.
    ball.vel = Vector2D::Polar(us(rng), ua(rng));
    BallTracker bt;
    for (int t = 0; t < sees; ++t) {
      if (t > 0) {
        ball.pos += ball.vel;
        ball.vel *= sp.ball_decay;
        self.pos += self.vel;
        bt.Predict(sp, true);
      }
      self.body =
          (ball.pos - self.pos).Angle() + std::uniform_real_distribution<double>(-30, 30)(rng);
      brain::v1::See see;
      // The focus point: on the prediction (the first see: at ourselves),
      // at most 40 m away.
      Vector2D focus_point = self.pos;
      if (focus && t > 0) {
        const Vector2D rel = bt.state().pos - self.pos;
        focus_point = self.pos + Vector2D::Polar(std::min(40.0, rel.Length()), rel.Angle());
      }
      if (!synth.AddBall(self, ball, &see, &focus_point)) {
        ADD_FAILURE() << "ball out of view";
        return {};
      }
      std::normal_distribution<double> npos(0.0, pos_sigma), nface(0.0, face_sigma);
      const Vector2D my_pos = self.pos + Vector2D(npos(rng), npos(rng));
      const double my_face = self.face() + nface(rng);
      // The tracker knows the focus point relative to its own pose.
      const Vector2D my_focus = my_pos + (focus_point - self.pos);
      bt.OnSee(see.ball(), my_pos, my_face, self.vel, sp, my_focus);
      const Vector2D raw =
          my_pos + Vector2D::Polar(see.ball().distance(), my_face + see.ball().direction());
      if (t >= warmup) {
        raw_err.push_back(raw.Dist(ball.pos));
        filt_err.push_back(bt.state().pos.Dist(ball.pos));
      }
    }
  }
  std::sort(filt_err.begin(), filt_err.end());
  std::sort(raw_err.begin(), raw_err.end());
  return {raw_err[raw_err.size() / 2], filt_err[filt_err.size() / 2], P95(raw_err), P95(filt_err)};
}

TEST(BallFilterTest, QuantDistIntervalHoldsTheTruth) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ud(0.0, 60.0);
  for (int i = 0; i < 20000; ++i) {
    const double d = ud(rng);
    const double r = testing::QuantDist(d, 0.1);
    double lo = 0, hi = 0;
    BallTracker::QuantDistInterval(r, 0.1, &lo, &hi);
    ASSERT_LE(lo, d + 1e-9) << "d " << d << " r " << r;
    ASSERT_GE(hi, d - 1e-9) << "d " << d << " r " << r;
    // No wider than two log steps.
    if (d > 1.0) {
      ASSERT_LT(hi / lo, std::exp(0.21)) << "d " << d;
    }
  }
}

// Measured (this seed set, 40 sees, scored from the 16th, 1000 samples):
// stationary p50 1.01 -> 0.19 m, p95 2.17 -> 1.66 m; rolling p50 1.01 ->
// 0.12 m, p95 2.50 -> 0.84 m. For a stationary ball p95 < 1 m is NOT met
// at 30-50 m: DistChg's radial step is 0.02 * d (+-0.4 m/cycle at 40 m),
// so the radial velocity, and with it the radial position, stays loosely
// known unless our own motion changes the distance by a quantization step
// (the tail is the cases with little radial observer motion).
TEST(BallFilterTest, StationaryBallFrom30To50m) {
  const Result r = RunCases(101, 0.0, 0.0, 300, 40, 15);
  std::printf("stationary: raw p50 %.3f p95 %.3f m, filtered p50 %.3f p95 %.3f m\n", r.raw_p50,
              r.raw_p95, r.filtered_p50, r.filtered_p95);
  EXPECT_LT(r.filtered_p50, 0.3 * r.raw_p50);
  EXPECT_LT(r.filtered_p95, 0.85 * r.raw_p95);
}

TEST(BallFilterTest, RollingBallFrom30To50m) {
  const Result r = RunCases(202, 0.5, 2.0, 300, 40, 15);
  std::printf("rolling: raw p50 %.3f p95 %.3f m, filtered p50 %.3f p95 %.3f m\n", r.raw_p50,
              r.raw_p95, r.filtered_p50, r.filtered_p95);
  EXPECT_LT(r.filtered_p50, 0.2 * r.raw_p50);
  EXPECT_LT(r.filtered_p95, 0.4 * r.raw_p95);
  EXPECT_LT(r.filtered_p95, 1.0);
}

// With the self localizer's error (p95 ~0.1 m, ~0.3 deg): the see's set
// is widened by Options::dir_slack / dist_slack. Measured: rolling p50
// 1.01 -> 0.13 m, p95 2.47 -> 0.72 m.
TEST(BallFilterTest, RollingBallWithSelfPoseNoise) {
  const Result r = RunCases(303, 0.5, 2.0, 300, 40, 15, 0.04, 0.15);
  std::printf("noisy self, rolling: raw p50 %.3f p95 %.3f m, filtered p50 %.3f p95 %.3f m\n",
              r.raw_p50, r.raw_p95, r.filtered_p50, r.filtered_p95);
  EXPECT_LT(r.filtered_p50, 0.25 * r.raw_p50);
  EXPECT_LT(r.filtered_p95, 0.5 * r.raw_p95);
  EXPECT_LT(r.filtered_p95, 1.0);
}

TEST(BallFilterTest, ObservedDistMatchesTheQuantizer) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ud(0.1, 60.0), uf(0.0, 40.0);
  for (int i = 0; i < 20000; ++i) {
    const double d = ud(rng), f = uf(rng);
    const double reported = testing::QuantDistFocus(d, f, 0.1);
    ASSERT_NEAR(std::rint(BallTracker::ObservedDist(d, f, 0.1) / 0.1) * 0.1, reported, 1e-9);
    // At the observer (f = d) it is the classic quantizer.
    ASSERT_NEAR(testing::QuantDistFocus(d, d, 0.1), testing::QuantDist(d, 0.1), 1e-9);
  }
}

// The focus point on the predicted ball halves each see's distance error
// and decorrelates successive ones. Measured (same seeds as above): see the
// printed numbers in docs/WORLD_MODEL.md.
TEST(BallFilterTest, StationaryBallWithFocusFrom30To50m) {
  const Result plain = RunCases(101, 0.0, 0.0, 300, 40, 15, 0.04, 0.15, false);
  const Result r = RunCases(101, 0.0, 0.0, 300, 40, 15, 0.04, 0.15, true);
  std::printf(
      "stationary, noisy self: no focus p50 %.3f p95 %.3f m; focus raw p50 %.3f p95 %.3f m, "
      "filtered p50 %.3f p95 %.3f m\n",
      plain.filtered_p50, plain.filtered_p95, r.raw_p50, r.raw_p95, r.filtered_p50, r.filtered_p95);
  EXPECT_LT(r.raw_p95, 0.65 * plain.raw_p95);
  EXPECT_LT(r.filtered_p95, 0.8 * plain.filtered_p95);
  EXPECT_LT(r.filtered_p95, 1.0);
}

TEST(BallFilterTest, RollingBallWithFocusFrom30To50m) {
  const Result plain = RunCases(303, 0.5, 2.0, 300, 40, 15, 0.04, 0.15, false);
  const Result r = RunCases(303, 0.5, 2.0, 300, 40, 15, 0.04, 0.15, true);
  std::printf(
      "rolling, noisy self: no focus p50 %.3f p95 %.3f m; focus raw p50 %.3f p95 %.3f m, "
      "filtered p50 %.3f p95 %.3f m\n",
      plain.filtered_p50, plain.filtered_p95, r.raw_p50, r.raw_p95, r.filtered_p50, r.filtered_p95);
  EXPECT_LT(r.raw_p95, 0.65 * plain.raw_p95);
  EXPECT_LT(r.filtered_p95, plain.filtered_p95);
}

// A teammate 3 m from the ball reports it (one cycle old, codec-rounded):
// our 40 m see's set is cut to the report's disk. A report that does not
// meet the see (the ball was kicked since) is ignored.
TEST(BallFilterTest, HeardReportNarrowsAFarSee) {
  const ServerParam sp;
  const SeeSynth synth;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> ua(-180, 180), ud(35, 45), ur(-0.05, 0.05);
  std::vector<double> alone, fused;
  int used = 0;
  for (int c = 0; c < 200; ++c) {
    Pose self;
    Mover ball;
    ball.pos = Vector2D::Polar(ud(rng), ua(rng));
    self.body = ball.pos.Angle();
    BallTracker solo, heard;
    for (int t = 0; t < 3; ++t) {
      if (t > 0) {
        solo.Predict(sp, true);
        heard.Predict(sp, true);
        // The report of the previous cycle: exact up to the codec's 0.1 m.
        heard.OnHeard(ball.pos + Vector2D(ur(rng), ur(rng)), Vector2D(), 1, sp, 3.0);
      }
      brain::v1::See see;
      ASSERT_TRUE(synth.AddBall(self, ball, &see));
      solo.OnSee(see.ball(), self.pos, self.face(), self.vel, sp);
      heard.OnSee(see.ball(), self.pos, self.face(), self.vel, sp);
    }
    used += heard.last_see_used_heard() ? 1 : 0;
    alone.push_back(solo.state().pos.Dist(ball.pos));
    fused.push_back(heard.state().pos.Dist(ball.pos));
  }
  std::printf(
      "40 m standing ball, 3 sees: alone p95 %.3f m, with a 3 m teammate's report p95 %.3f m\n",
      P95(alone), P95(fused));
  EXPECT_EQ(used, 200);
  EXPECT_LT(P95(fused), 0.45);
  EXPECT_LT(P95(fused), 0.5 * P95(alone));

  // Stale: the ball was kicked 3 m after the report.
  BallTracker bt;
  Pose self;
  Mover ball;
  ball.pos = {40.0, 0.0};
  brain::v1::See see;
  ASSERT_TRUE(synth.AddBall(self, ball, &see));
  bt.OnSee(see.ball(), self.pos, self.face(), self.vel, sp);
  bt.Predict(sp, true);
  bt.OnHeard({37.0, 0.0}, Vector2D(), 1, sp, 3.0);
  brain::v1::See again;
  ASSERT_TRUE(synth.AddBall(self, ball, &again));
  bt.OnSee(again.ball(), self.pos, self.face(), self.vel, sp);
  EXPECT_FALSE(bt.last_see_used_heard());
  EXPECT_LT(bt.state().pos.Dist(ball.pos), 2.5);
}

TEST(BallFilterTest, KickedBallFallsBackToTheSighting) {
  const ServerParam sp;
  const SeeSynth synth;
  Pose self;
  Mover ball;
  ball.pos = {35.0, 5.0};
  BallTracker bt;
  for (int t = 0; t < 5; ++t) {
    if (t > 0) bt.Predict(sp, true);
    self.body = (ball.pos - self.pos).Angle();
    brain::v1::See see;
    ASSERT_TRUE(synth.AddBall(self, ball, &see));
    bt.OnSee(see.ball(), self.pos, self.face(), self.vel, sp);
  }
  // Kicked: 2.5 m away from the prediction in one cycle.
  ball.pos += Vector2D(-2.5, 0.0);
  bt.Predict(sp, true);
  brain::v1::See see;
  ASSERT_TRUE(synth.AddBall(self, ball, &see));
  bt.OnSee(see.ball(), self.pos, self.face(), self.vel, sp);
  EXPECT_LT(bt.state().pos.Dist(ball.pos), 0.06 * ball.pos.Length());
}

}  // namespace
}  // namespace ss2d
