// Tests of the accuracy math: percentiles, pos_count buckets, trace-line
// parsing, identity matching and the cycle alignment of the accumulator, on
// constructed data.
#include "tools/world_accuracy.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/tools/rcg_builders.h"

namespace ss2d {
namespace accuracy {
namespace {

using rcg::testing::MakePlayer;

TEST(PercentileTest, InterpolatesBetweenClosestRanks) {
  std::vector<double> v = {5, 1, 4, 2, 3};
  EXPECT_DOUBLE_EQ(Percentile(&v, 50), 3.0);
  EXPECT_DOUBLE_EQ(Percentile(&v, 0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(&v, 100), 5.0);
  EXPECT_DOUBLE_EQ(Percentile(&v, 95), 4.8);  // rank 3.8 -> 4 + 0.8
  std::vector<double> empty;
  EXPECT_DOUBLE_EQ(Percentile(&empty, 95), 0.0);
}

TEST(PercentileTest, SummarizeOfOneHundred) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Stat s = Summarize(v);
  EXPECT_EQ(s.n, 100u);
  EXPECT_DOUBLE_EQ(s.p50, 50.5);
  EXPECT_NEAR(s.p95, 95.05, 1e-9);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
}

TEST(BucketTest, Boundaries) {
  EXPECT_EQ(Bucket(0), 0);
  EXPECT_EQ(Bucket(1), 1);
  EXPECT_EQ(Bucket(2), 1);
  EXPECT_EQ(Bucket(3), 2);
  EXPECT_EQ(Bucket(5), 2);
  EXPECT_EQ(Bucket(6), 3);
  EXPECT_EQ(Bucket(10), 3);
  EXPECT_EQ(Bucket(11), 4);
  EXPECT_EQ(Bucket(1000), 4);
  EXPECT_STREQ(BucketName(4), ">10");
}

TEST(TraceLineTest, ParsesWriterFormat) {
  const std::string line =
      "{\"cycle\":12,\"side\":\"r\",\"unum\":7,\"self\":{\"x\":-1.500,\"y\":2.000,\"body\":"
      "10.000,\"neck\":0.000},\"ball\":{\"x\":3.000,\"y\":-4.000,\"vx\":0.100,\"vy\":0.000,"
      "\"pos_count\":2},\"players\":[{\"side\":\"l\",\"unum\":0,\"x\":1.000,\"y\":1.000,"
      "\"pos_count\":3}],\"truth\":{\"self\":{\"x\":0,\"y\":0,\"body\":0,\"neck\":0},\"ball\":"
      "{\"x\":0,\"y\":0,\"vx\":0,\"vy\":0,\"pos_count\":0},\"players\":[]}}";
  absl::StatusOr<TraceLine> t = ParseTraceLine(line);
  ASSERT_TRUE(t.ok()) << t.status();
  EXPECT_EQ(t->cycle, 12);
  EXPECT_EQ(t->side, 'r');
  EXPECT_EQ(t->unum, 7);
  EXPECT_DOUBLE_EQ(t->self_x, -1.5);
  EXPECT_DOUBLE_EQ(t->ball_y, -4.0);
  EXPECT_EQ(t->ball_pos_count, 2);
  ASSERT_EQ(t->players.size(), 1u);
  EXPECT_EQ(t->players[0].side, 'l');
  EXPECT_EQ(t->players[0].pos_count, 3);
  EXPECT_FALSE(ParseTraceLine("{\"cycle\":1}").ok());
  EXPECT_FALSE(ParseTraceLine("{\"cycle\":1,").ok());
}

TEST(IdentityTest, NearestTruthDecidesSideAndUnum) {
  rcg::Show truth;
  truth.players = {MakePlayer('l', 1, 0, 0), MakePlayer('l', 2, 10, 0), MakePlayer('r', 3, 20, 0),
                   MakePlayer('r', 4, 30, 0)};
  std::vector<TracePlayer> est = {
      {'l', 2, 10.5, 0.0, 0},  // right: side and unum
      {'r', 0, 19.0, 0.5, 4},  // right: side, unum unknown
      {'r', 3, 29.5, 0.0, 1},  // wrong unum (nearest is r4)
      {'l', 0, 31.0, 0.0, 2},  // wrong side (nearest is r4)
      {'r', 4, 80.0, 0.0, 9},  // ghost: nearest truth 50 m away
      {'l', 1, 8.0, 0.0, 0},   // says l1, but the true l1 is the tracer (excluded): nearest l2
  };
  IdentityCount c;
  CountIdentity(est, truth, 'l', 1, 5.0, &c);
  EXPECT_EQ(c.tracked, 6u);
  EXPECT_EQ(c.right, 2u);
  EXPECT_EQ(c.side_right, 4u);  // l2, r?, r3->r4, l1->l2
  EXPECT_EQ(c.with_unum, 3u);   // l2, r3, l1 (the ghost is out of range)
  EXPECT_EQ(c.unum_right, 1u);
}

TEST(AccumulatorTest, AlignsTraceCycleWithShowAndSkipsStoppages) {
  rcg::Log log = *rcg::ParseRcg(
      "ULG6\n"
      "(playmode 1 play_on)\n"
      "(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 -10 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
      "(c 0 0 0 0 0 0 0 0 0 0 0 0)) ((r 1) 0 0x1 10 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
      "(c 0 0 0 0 0 0 0 0 0 0 0 0)))\n"
      "(show 2 ((b) 1 0 0 0) ((l 1) 0 0x1 -9 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
      "(c 0 0 0 0 0 0 0 0 0 0 0 0)) ((r 1) 0 0x1 10 1 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
      "(c 0 0 0 0 0 0 0 0 0 0 0 0)))\n"
      "(show 2 ((b) 5 0 0 0) ((l 1) 0 0x1 -5 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
      "(c 0 0 0 0 0 0 0 0 0 0 0 0)) ((r 1) 0 0x1 10 1 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
      "(c 0 0 0 0 0 0 0 0 0 0 0 0)))\n");
  Accumulator acc(&log);
  TraceLine a;
  a.cycle = 1;
  a.side = 'l';
  a.unum = 1;
  a.self_x = -10.3;  // 0.3 m off at show 1
  a.ball_x = 0.0;
  a.ball_y = 0.4;
  a.ball_pos_count = 0;
  a.players = {{'r', 1, 10.0, 2.0, 7}};  // 2 m off, bucket 6-10
  acc.Add(a);
  TraceLine b = a;
  b.cycle = 2;  // two shows: skipped
  acc.Add(b);
  TraceLine c = a;
  c.cycle = 7;  // no show
  acc.Add(c);
  TraceLine d = a;
  d.cycle = 1;
  d.ball_pos_count = 3;
  d.ball_x = 1.0;
  acc.Add(d);
  const Report r = acc.Finish();
  EXPECT_EQ(r.lines, 4u);
  EXPECT_EQ(r.lines_scored, 2u);
  EXPECT_EQ(r.skipped_stoppage, 1u);
  EXPECT_EQ(r.skipped_no_show, 1u);
  EXPECT_NEAR(r.self.p50, 0.3, 1e-9);
  EXPECT_EQ(r.ball_seen.n, 1u);
  EXPECT_NEAR(r.ball_seen.max, 0.4, 1e-9);
  EXPECT_EQ(r.ball_all.n, 2u);
  EXPECT_NEAR(r.ball_all.max, std::hypot(1.0, 0.4), 1e-9);
  EXPECT_EQ(r.opponents[3].n, 2u);
  EXPECT_NEAR(r.opponents[3].p95, 2.0, 1e-9);
  EXPECT_EQ(r.teammates[0].n, 0u);
  EXPECT_EQ(r.identity.tracked, 2u);
  EXPECT_EQ(r.identity.right, 2u);
  EXPECT_NE(ReportJson(r).find("\"lines_scored\":2"), std::string::npos);
  // The seen ball is 10 m from the true self: band 10-20. Relative to self
  // the estimate is (10.3, 0.4) against the true (10, 0).
  EXPECT_EQ(r.ball_seen_by_dist[2].n, 1u);
  EXPECT_EQ(r.ball_seen_by_dist[1].n + r.ball_seen_by_dist[3].n, 0u);
  EXPECT_NEAR(r.ball_seen_rel.max, std::hypot(0.3, 0.4), 1e-9);
}

TEST(AccumulatorTest, BallVelocityErrorSeenOverallAndFast) {
  rcg::Log log = *rcg::ParseRcg(
      "ULG6\n"
      "(playmode 1 play_on)\n"
      "(show 1 ((b) 0 0 1.5 0) ((l 1) 0 0x1 -10 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
      "(c 0 0 0 0 0 0 0 0 0 0 0 0)))\n"
      "(show 2 ((b) 1.5 0 0.2 0) ((l 1) 0 0x1 -10 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) "
      "(c 0 0 0 0 0 0 0 0 0 0 0 0)))\n");
  Accumulator acc(&log);
  TraceLine fast;  // seen, 0.3 m/cycle too slow on a 1.5 m/cycle ball
  fast.cycle = 1;
  fast.side = 'l';
  fast.unum = 1;
  fast.self_x = -10.0;
  fast.ball_vx = 1.2;
  fast.ball_pos_count = 0;
  acc.Add(fast);
  TraceLine slow = fast;  // unseen, 0.1 m/cycle off on a slow ball
  slow.cycle = 2;
  slow.ball_x = 1.5;
  slow.ball_vx = 0.2;
  slow.ball_vy = 0.1;
  slow.ball_pos_count = 2;
  acc.Add(slow);
  const Report r = acc.Finish();
  EXPECT_EQ(r.ball_vel_seen.n, 1u);
  EXPECT_NEAR(r.ball_vel_seen.max, 0.3, 1e-9);
  EXPECT_EQ(r.ball_vel_all.n, 2u);
  EXPECT_NEAR(r.ball_vel_all.max, 0.3, 1e-9);
  EXPECT_EQ(r.ball_vel_fast.n, 1u);
  EXPECT_NEAR(r.ball_vel_fast.p50, 0.3, 1e-9);
  EXPECT_NE(ReportJson(r).find("\"ball_vel_fast\":{\"n\":1"), std::string::npos);
  EXPECT_NE(ReportText(r).find("true speed >= 1"), std::string::npos);
}

TEST(DistBandTest, Boundaries) {
  EXPECT_EQ(DistBand(0.0), 0);
  EXPECT_EQ(DistBand(4.99), 0);
  EXPECT_EQ(DistBand(5.0), 1);
  EXPECT_EQ(DistBand(19.9), 2);
  EXPECT_EQ(DistBand(39.9), 4);
  EXPECT_EQ(DistBand(40.0), 5);
  EXPECT_EQ(DistBand(500.0), 5);
  EXPECT_STREQ(DistBandName(5), ">=40");
}

}  // namespace
}  // namespace accuracy
}  // namespace ss2d
