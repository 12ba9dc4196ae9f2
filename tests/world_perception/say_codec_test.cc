#include "service/world/perception/say_codec.h"

#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <string>

namespace ss2d {
namespace {

// Encodes `m`; when the text is a valid say of `size` characters, decodes it
// (in quotes when `quoted`). nullopt, with the failure recorded, otherwise.
std::optional<SayMessage> RoundTrip(const SayMessage& m, size_t size, bool quoted = false) {
  const std::string s = EncodeSay(m);
  if (!IsValidSayText(s) || s.size() != size) {
    ADD_FAILURE() << "not a valid say of " << size << " characters: '" << s << "'";
    return std::nullopt;
  }
  absl::StatusOr<SayMessage> d = DecodeSay(quoted ? "\"" + s + "\"" : s);
  if (!d.ok()) {
    ADD_FAILURE() << s << ": " << d.status();
    return std::nullopt;
  }
  return *d;
}

// `n` opponents with random numbers and positions on the pitch.
void AddRandomOpponents(int n, std::mt19937& rng, SayMessage* m) {
  std::uniform_real_distribution<double> ux(-57.5, 57.5), uy(-39, 39);
  std::uniform_int_distribution<int> un(1, 11);
  m->num_opponents = n;
  for (int k = 0; k < n; ++k) m->opponents[static_cast<size_t>(k)] = {un(rng), {ux(rng), uy(rng)}};
}

// The decoded opponents are the sent ones, within half a position step.
void ExpectSameOpponents(const SayMessage& sent, const SayMessage& got) {
  ASSERT_EQ(got.num_opponents, sent.num_opponents);
  for (int k = 0; k < sent.num_opponents; ++k) {
    const SaidPlayer& a = sent.opponents[static_cast<size_t>(k)];
    const SaidPlayer& b = got.opponents[static_cast<size_t>(k)];
    EXPECT_EQ(b.unum, a.unum);
    EXPECT_LE(std::fabs(b.pos.x - a.pos.x), kSayOpponentPosStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(b.pos.y - a.pos.y), kSayOpponentPosStep / 2 + 1e-9);
  }
}

TEST(SayCodecTest, BallRoundTripWithinHalfAStep) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-57.5, 57.5), uy(-39, 39), uv(-3, 3), ud(0, 63.5);
  for (int i = 0; i < 20000; ++i) {
    SayMessage m;
    m.ball_pos = {ux(rng), uy(rng)};
    m.ball_vel = {uv(rng), uv(rng)};
    m.sender_dist = ud(rng);
    const std::optional<SayMessage> d = RoundTrip(m, 9);
    ASSERT_TRUE(d.has_value());
    EXPECT_EQ(d->kind, SayMessage::Kind::kBall);
    EXPECT_LE(std::fabs(d->ball_pos.x - m.ball_pos.x), kSayBallPosStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->ball_pos.y - m.ball_pos.y), kSayBallPosStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->ball_vel.x - m.ball_vel.x), kSayBallVelStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->ball_vel.y - m.ball_vel.y), kSayBallVelStep / 2 + 1e-9);
    // Level 0 is the kicker's: a sender nearer than a quarter step reports half a step.
    EXPECT_LE(std::fabs(d->sender_dist - std::max(m.sender_dist, kSaySenderDistStep)),
              kSaySenderDistStep / 2 + 1e-9);
    EXPECT_FALSE(d->kick);
  }
}

TEST(SayCodecTest, KickFlagRoundTrips) {
  SayMessage m;
  m.ball_pos = {10.0, -5.0};
  m.ball_vel = {2.0, -1.0};
  m.sender_dist = 0.0;
  absl::StatusOr<SayMessage> plain = DecodeSay(EncodeSay(m));
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->kick);
  EXPECT_DOUBLE_EQ(plain->sender_dist, kSaySenderDistStep);
  m.kick = true;
  m.sender_dist = 3.0;  // ignored for a kick
  absl::StatusOr<SayMessage> kick = DecodeSay(EncodeSay(m));
  ASSERT_TRUE(kick.ok());
  EXPECT_TRUE(kick->kick);
  EXPECT_DOUBLE_EQ(kick->sender_dist, 0.0);
  EXPECT_NEAR(kick->ball_vel.x, 2.0, kSayBallVelStep);
  m.kind = SayMessage::Kind::kPass;
  m.receiver = 7;
  absl::StatusOr<SayMessage> pass = DecodeSay(EncodeSay(m));
  ASSERT_TRUE(pass.ok());
  EXPECT_TRUE(pass->kick);
}

TEST(SayCodecTest, PassRoundTripWithinHalfAStep) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> ux(-57.5, 57.5), uy(-39, 39), uv(-3, 3);
  std::uniform_int_distribution<int> uu(1, 11);
  for (int i = 0; i < 20000; ++i) {
    SayMessage m;
    m.kind = SayMessage::Kind::kPass;
    m.ball_pos = {ux(rng), uy(rng)};
    m.ball_vel = {uv(rng), uv(rng)};
    m.receiver = uu(rng);
    m.target = {ux(rng), uy(rng)};
    const std::optional<SayMessage> d = RoundTrip(m, 10, /*quoted=*/true);
    ASSERT_TRUE(d.has_value());
    EXPECT_EQ(d->kind, SayMessage::Kind::kPass);
    EXPECT_EQ(d->receiver, m.receiver);
    EXPECT_LE(std::fabs(d->ball_pos.x - m.ball_pos.x), kSayPassBallPosStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->ball_pos.y - m.ball_pos.y), kSayPassBallPosStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->ball_vel.x - m.ball_vel.x), kSayPassBallVelStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->ball_vel.y - m.ball_vel.y), kSayPassBallVelStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->target.x - m.target.x), kSayPassTargetStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->target.y - m.target.y), kSayPassTargetStep / 2 + 1e-9);
  }
}

TEST(SayCodecTest, ExtremesAndClamping) {
  SayMessage m;
  m.ball_pos = {100, -100};
  m.ball_vel = {-9, 9};
  m.sender_dist = 500.0;
  absl::StatusOr<SayMessage> d = DecodeSay(EncodeSay(m));
  ASSERT_TRUE(d.ok());
  EXPECT_DOUBLE_EQ(d->ball_pos.x, 57.5);
  EXPECT_DOUBLE_EQ(d->ball_pos.y, -39.0);
  EXPECT_NEAR(d->ball_vel.x, -3.0, 1e-9);
  EXPECT_NEAR(d->ball_vel.y, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(d->sender_dist, 63.5);
}

TEST(SayCodecTest, OpponentsRoundTripWithinHalfAStep) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> count(0, kSayMaxOpponents);
  for (int i = 0; i < 20000; ++i) {
    SayMessage m;
    m.kind = SayMessage::Kind::kOpponents;
    AddRandomOpponents(count(rng), rng, &m);
    const std::optional<SayMessage> d = RoundTrip(m, 10);
    ASSERT_TRUE(d.has_value());
    ASSERT_EQ(d->kind, SayMessage::Kind::kOpponents);
    ExpectSameOpponents(m, *d);
  }
  // Numbers outside 1..11 are not sent; a value past the last slot is refused.
  SayMessage bad;
  bad.kind = SayMessage::Kind::kOpponents;
  bad.num_opponents = 2;
  bad.opponents[0] = {0, {1.0, 1.0}};
  bad.opponents[1] = {12, {2.0, 2.0}};
  absl::StatusOr<SayMessage> none = DecodeSay(EncodeSay(bad));
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->num_opponents, 0);
  EXPECT_FALSE(DecodeSay("o_________").ok());
}

TEST(SayCodecTest, SelfReportsRoundTripWithinHalfAStep) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> ux(-57.5, 57.5), uy(-39, 39);
  std::uniform_int_distribution<int> count(0, kSaySelfMaxOpponents);
  for (int i = 0; i < 20000; ++i) {
    SayMessage m;
    m.kind = SayMessage::Kind::kSelf;
    m.sender_pos = {ux(rng), uy(rng)};
    AddRandomOpponents(count(rng), rng, &m);
    const std::optional<SayMessage> d = RoundTrip(m, 10);
    ASSERT_TRUE(d.has_value());
    ASSERT_EQ(d->kind, SayMessage::Kind::kSelf);
    EXPECT_LE(std::fabs(d->sender_pos.x - m.sender_pos.x), kSaySelfPosStep / 2 + 1e-9);
    EXPECT_LE(std::fabs(d->sender_pos.y - m.sender_pos.y), kSaySelfPosStep / 2 + 1e-9);
    ExpectSameOpponents(m, *d);
  }
  // A third opponent is not sent; off the pitch is clamped to its corner.
  SayMessage m;
  m.kind = SayMessage::Kind::kSelf;
  m.sender_pos = {80.0, -50.0};
  m.num_opponents = 3;
  m.opponents = {{{2, {1.0, 1.0}}, {3, {2.0, 2.0}}, {4, {3.0, 3.0}}}};
  absl::StatusOr<SayMessage> d = DecodeSay(EncodeSay(m));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->num_opponents, 2);
  EXPECT_DOUBLE_EQ(d->sender_pos.x, 57.5);
  EXPECT_DOUBLE_EQ(d->sender_pos.y, -39.0);
  // The largest 9 digits are past the last position level.
  EXPECT_FALSE(DecodeSay("s_________").ok());
  EXPECT_FALSE(DecodeSay("s12345678").ok());  // too short
}

TEST(SayCodecTest, RejectsForeignMessages) {
  EXPECT_FALSE(DecodeSay("").ok());
  EXPECT_FALSE(DecodeSay("hello").ok());
  EXPECT_FALSE(DecodeSay("b1234567").ok());    // too short (the old 8-char form)
  EXPECT_FALSE(DecodeSay("b123 4567").ok());   // bad digit
  EXPECT_FALSE(DecodeSay("b_________").ok());  // wrong length
  EXPECT_FALSE(DecodeSay("b________").ok());   // out of range
  EXPECT_FALSE(IsValidSayText("abc\"def"));
  EXPECT_FALSE(IsValidSayText("12345678901"));
}

}  // namespace
}  // namespace ss2d
