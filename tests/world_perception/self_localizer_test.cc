#include "service/world/perception/self_localizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <vector>

#include "tests/world_perception/see_synth.h"

namespace ss2d {
namespace {

using testing::Pose;
using testing::SeeSynth;

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

struct Errors {
  std::vector<double> pos, face;
  int failures = 0;
  int unlocalizable = 0;
};

Errors RunRandomPoses(double view_angle, double x_max, double y_max, int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-x_max, x_max), uy(-y_max, y_max), ua(-180.0, 180.0),
      un(-90.0, 90.0);
  SeeSynth synth(view_angle);
  SelfLocalizer loc;
  Errors e;
  for (int i = 0; i < n; ++i) {
    Pose p;
    p.pos = {ux(rng), uy(rng)};
    p.body = ua(rng);
    p.neck = std::rint(un(rng));
    const brain::v1::See see = synth.Make(p);
    int named = 0;
    for (const auto& m : see.markers()) named += m.in_view() ? 1 : 0;
    // Localizable without history: two flags, or one flag and a line.
    if (named < 2 && !(named == 1 && see.lines_size() > 0)) {
      ++e.unlocalizable;
      continue;
    }
    absl::StatusOr<SelfPose> r = loc.Localize(see);
    if (!r.ok()) {
      if (std::getenv("SS2D_DEBUG") != nullptr) {
        std::printf("fail at (%.1f %.1f) face %.1f: %s (%d markers, %d lines)\n", p.pos.x, p.pos.y,
                    p.face(), r.status().ToString().c_str(), see.markers_size(), see.lines_size());
      }
      ++e.failures;
      continue;
    }
    e.pos.push_back(r->pos.Dist(p.pos));
    e.face.push_back(std::fabs(AngleDiff(r->face, p.face())));
  }
  return e;
}

TEST(SelfLocalizerTest, RandomPosesNormalView) {
  const Errors e = RunRandomPoses(120.0, 52.0, 33.0, 2000, 12345);
  EXPECT_EQ(e.failures, 0);
  const double p95 = Percentile(e.pos, 0.95), p50 = Percentile(e.pos, 0.5);
  const double f95 = Percentile(e.face, 0.95);
  std::printf("normal view: pos p50 %.3f p95 %.3f max %.3f m; face p95 %.3f max %.3f deg\n", p50,
              p95, Percentile(e.pos, 1.0), f95, Percentile(e.face, 1.0));
  EXPECT_LT(p95, 0.5);
  EXPECT_LT(f95, 1.0);
}

TEST(SelfLocalizerTest, RandomPosesNarrowView) {
  const Errors e = RunRandomPoses(60.0, 52.0, 33.0, 2000, 777);
  // A narrow cone near the edge facing out may see fewer than two flags.
  EXPECT_EQ(e.failures, 0);
  EXPECT_LT(e.unlocalizable, 20);
  const double p95 = Percentile(e.pos, 0.95);
  std::printf("narrow view: pos p95 %.3f m; face p95 %.3f deg (%d without flags)\n", p95,
              Percentile(e.face, 0.95), e.unlocalizable);
  EXPECT_LT(p95, 0.7);
  EXPECT_LT(Percentile(e.face, 0.95), 1.5);
}

TEST(SelfLocalizerTest, OutsideThePitch) {
  // Players may stand off the pitch (kick-ins, corners): two lines, the
  // 180-degree line reading flips.
  const Errors e = RunRandomPoses(120.0, 56.0, 38.0, 1000, 99);
  EXPECT_EQ(e.failures, 0);
  EXPECT_LT(e.unlocalizable, 50);
  std::printf("off pitch: pos p95 %.3f max %.3f m; face p95 %.3f deg (%d without flags)\n",
              Percentile(e.pos, 0.95), Percentile(e.pos, 1.0), Percentile(e.face, 0.95),
              e.unlocalizable);
  EXPECT_LT(Percentile(e.pos, 0.95), 0.5);
  EXPECT_LT(Percentile(e.face, 0.95), 1.0);
}

// One flag and one line fix the pose only up to the line's 180-degree
// reading, and one flag cannot tell the two apart. Session 11 found
// players near the touch lines, facing out with a narrow view, put 25-30 m
// off the pitch (the flag's mirror image) about 1 % of the cycles. Every
// such see, inside the pitch and off it, must land within a metre.
TEST(SelfLocalizerTest, OneFlagAndALineNearTheEdge) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> ux(-56.0, 56.0), uy(22.0, 38.0), ua(-180.0, 180.0),
      sign(-1.0, 1.0), prior_err(-10.0, 10.0);
  SeeSynth synth(60.0);
  SelfLocalizer loc;
  int cases = 0, far_without_prior = 0, far_with_prior = 0;
  for (int i = 0; i < 40000 && cases < 300; ++i) {
    Pose p;
    p.pos = {ux(rng), sign(rng) < 0.0 ? -uy(rng) : uy(rng)};
    p.body = ua(rng);
    const brain::v1::See see = synth.Make(p);
    int named = 0;
    for (const auto& m : see.markers()) named += m.in_view() ? 1 : 0;
    if (named != 1 || see.lines_size() == 0) continue;
    ++cases;
    absl::StatusOr<SelfPose> bare = loc.Localize(see);
    ASSERT_TRUE(bare.ok()) << bare.status();
    if (bare->pos.Dist(p.pos) > 1.0) ++far_without_prior;
    absl::StatusOr<SelfPose> with = loc.Localize(see, NormalizeAngle(p.face() + prior_err(rng)));
    ASSERT_TRUE(with.ok()) << with.status();
    if (with->pos.Dist(p.pos) > 1.0) {
      ++far_with_prior;
      ADD_FAILURE() << "at (" << p.pos.x << " " << p.pos.y << ") face " << p.face() << ": got ("
                    << with->pos.x << " " << with->pos.y << ") face " << with->face << ", "
                    << see.lines_size() << " line(s)";
    }
  }
  std::printf("one flag + line: %d cases, %d off by > 1 m without a prior, %d with\n", cases,
              far_without_prior, far_with_prior);
  ASSERT_GE(cases, 100);
  EXPECT_EQ(far_with_prior, 0);
  // Without a prior only an impossible pose (far off the pitch) is ruled
  // out; the rest are the inside reading.
  EXPECT_LT(far_without_prior, cases / 4);
}

TEST(SelfLocalizerTest, RightSideFrame) {
  SeeSynth synth;
  Pose p;
  p.pos = {20.0, -10.0};  // global
  p.body = 150.0;
  p.neck = 10.0;
  absl::StatusOr<SelfPose> r = SelfLocalizer().Localize(synth.Make(p));
  ASSERT_TRUE(r.ok());
  const SelfPose ours = ToOurFrame(*r, Side::kRight);
  EXPECT_NEAR(ours.pos.x, -20.0, 0.3);
  EXPECT_NEAR(ours.pos.y, 10.0, 0.3);
  EXPECT_NEAR(AngleDiff(ours.face, -20.0), 0.0, 1.0);  // 160 + 180
  const SelfPose left = ToOurFrame(*r, Side::kLeft);
  EXPECT_NEAR(left.pos.x, 20.0, 0.3);
}

TEST(SelfLocalizerTest, NoFlagsIsAnError) {
  brain::v1::See see;
  auto* m = see.add_markers();
  m->set_name("F");
  m->set_distance(1.0);
  EXPECT_FALSE(SelfLocalizer().Localize(see).ok());
}

TEST(SelfLocalizerTest, SingleFlagNeedsLineOrPrior) {
  brain::v1::See see;
  auto* m = see.add_markers();
  m->set_name("f c");
  m->set_in_view(true);
  m->set_distance(10.0);
  m->set_direction(0.0);
  EXPECT_FALSE(SelfLocalizer().Localize(see).ok());
  absl::StatusOr<SelfPose> r = SelfLocalizer().Localize(see, 90.0);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->pos.x, 0.0, 1e-6);
  EXPECT_NEAR(r->pos.y, -10.0, 1e-6);
}

}  // namespace
}  // namespace ss2d
