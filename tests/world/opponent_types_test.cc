// OpponentTypeAnalyzer on simulated exact motion (rcssserver's player step:
// v' = v + accel + noise, pos += v', vel = v' * decay) and the coach's
// opponent-types message.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "service/world/opponent_type_analyzer.h"
#include "service/world/opponent_types_message.h"

namespace ss2d {
namespace {

std::vector<PlayerType> Types() {
  std::vector<PlayerType> types;
  for (int id = 0; id < 18; ++id) {
    PlayerType t;
    t.id = id;
    t.player_decay = 0.30 + 0.011 * id;  // 0.30 .. 0.487
    types.push_back(t.Derive(ServerParam{}));
  }
  return types;
}

// Moves a player of `decay` for `cycles` steps with random full dashes,
// 10 % movement noise and, every `collide_every` cycles, a collision
// (vel *= -0.1 after the move), observing it each cycle.
void Simulate(OpponentTypeAnalyzer* analyzer, int unum, double decay, int cycles, int start,
              std::mt19937* rng, int collide_every = 0) {
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Vector2D pos(0.0, 0.0);
  Vector2D vel(0.0, 0.0);
  double body = 0.0;
  for (int i = 0; i < cycles; ++i) {
    if (unit(*rng) < 0.1) body = angle(*rng);
    Vector2D v = vel;
    if (unit(*rng) < 0.7) v += Vector2D(0.5 * std::cos(body), 0.5 * std::sin(body));
    if (v.Length() > 1.05) v = v.WithLength(1.05);
    v += Vector2D::Polar(0.1 * v.Length() * unit(*rng), angle(*rng) * 57.29578);
    pos += v;
    vel = v * decay;
    if (collide_every > 0 && i % collide_every == 0) vel = vel * -0.1;
    // Printed with 4 decimals, as rcssserver does at these magnitudes.
    auto round4 = [](double x) { return std::round(x * 1e4) / 1e4; };
    analyzer->Observe(start + i, unum, Vector2D(round4(pos.x), round4(pos.y)),
                      Vector2D(round4(vel.x), round4(vel.y)), false);
  }
}

TEST(OpponentTypeAnalyzerTest, IdentifiesEachPlayersDecay) {
  const std::vector<PlayerType> types = Types();
  OpponentTypeAnalyzer analyzer(types);
  std::mt19937 rng(7);
  const std::array<int, 12> truth = {-1, 0, 5, 9, 3, 14, 17, 1, 8, 12, 2, 11};
  for (int unum = 1; unum <= 11; ++unum) {
    Simulate(&analyzer, unum, types[static_cast<size_t>(truth[unum])].player_decay, 60, 100, &rng,
             /*collide_every=*/7);
  }
  const std::array<int, 12> got = analyzer.Types();
  for (int unum = 1; unum <= 11; ++unum) EXPECT_EQ(got[unum], truth[unum]) << unum;
}

TEST(OpponentTypeAnalyzerTest, UnknownUntilEnoughVotesAndAfterASubstitution) {
  const std::vector<PlayerType> types = Types();
  OpponentTypeAnalyzer analyzer(types);
  std::mt19937 rng(3);
  Simulate(&analyzer, 4, types[6].player_decay, 2, 10, &rng);
  EXPECT_EQ(analyzer.Types()[4], -1);  // one observation at most
  Simulate(&analyzer, 4, types[6].player_decay, 40, 20, &rng);
  EXPECT_EQ(analyzer.Types()[4], 6);
  analyzer.Forget(4);
  EXPECT_EQ(analyzer.Types()[4], -1);
  Simulate(&analyzer, 4, types[10].player_decay, 40, 100, &rng);
  EXPECT_EQ(analyzer.Types()[4], 10);
}

TEST(OpponentTypeAnalyzerTest, RefereeMovesAndGapsDoNotVote) {
  const std::vector<PlayerType> types = Types();
  OpponentTypeAnalyzer analyzer(types);
  // Moved 1 m with vel 0.4: decay 0.4 -- but by the referee, or across a gap.
  for (int i = 0; i < 10; ++i) {
    analyzer.Observe(10 * i, 2, Vector2D(i, 0.0), Vector2D(0.4, 0.0), false);
    analyzer.Observe(10 * i + 1, 2, Vector2D(i + 1.0, 0.0), Vector2D(0.4, 0.0), true);
    analyzer.Observe(10 * i + 5, 3, Vector2D(i, 0.0), Vector2D(0.4, 0.0), false);
  }
  for (int t = 0; t < 18; ++t) {
    EXPECT_EQ(analyzer.votes(2, t), 0);
    EXPECT_EQ(analyzer.votes(3, t), 0);
  }
}

TEST(OpponentTypeAnalyzerTest, OneTypePerTeamGoesToTheClearestPlayer) {
  const std::vector<PlayerType> types = Types();
  OpponentTypeAnalyzer analyzer(types);
  // Player 2 looks like type 4 (20 votes), player 3 like type 4 (8) or 5 (5):
  // 4 is player 2's, so 3 gets 5 (its best among the types left).
  for (int i = 0; i < 20; ++i) {
    analyzer.Observe(2 * i, 2, Vector2D(0, 0), Vector2D(), false);
    analyzer.Observe(2 * i + 1, 2, Vector2D(1, 0), Vector2D(types[4].player_decay, 0), false);
  }
  for (int i = 0; i < 13; ++i) {
    const double d = i < 8 ? types[4].player_decay : types[5].player_decay;
    analyzer.Observe(2 * i, 3, Vector2D(0, 0), Vector2D(), false);
    analyzer.Observe(2 * i + 1, 3, Vector2D(1, 0), Vector2D(d, 0), false);
  }
  const std::array<int, 12> got = analyzer.Types();
  EXPECT_EQ(got[2], 4);
  EXPECT_EQ(got[3], 5);
}

TEST(OpponentTypesMessageTest, RoundTripsWithAndWithoutTheFreeformWrapper) {
  std::array<int, 12> types;
  types.fill(-1);
  types[1] = 0;
  types[2] = 10;
  types[5] = 17;
  types[11] = 35;
  const std::string text = EncodeOpponentTypes(types);
  EXPECT_EQ(text, "ot 0a--h-----z");
  for (const std::string& payload :
       {text, "\"" + text + "\"", "(freeform \"" + text + "\")", " (freeform \"" + text + "\") "}) {
    absl::StatusOr<std::array<int, 12>> back = DecodeOpponentTypes(payload);
    ASSERT_TRUE(back.ok()) << payload << ": " << back.status();
    EXPECT_EQ(*back, types) << payload;
  }
  types[3] = 36;  // out of range: sent as unknown
  EXPECT_EQ(EncodeOpponentTypes(types), "ot 0a--h-----z");
}

TEST(OpponentTypesMessageTest, RejectsOtherMessages) {
  for (const char* bad : {"", "ot ", "ot 0a--h-----", "ot 0a--h-----zz", "xx 0a--h-----z",
                          "ot 0a--h-----Z", "(freeform \"ot 0a--h-----z\"", "(info ...)"}) {
    EXPECT_FALSE(DecodeOpponentTypes(bad).ok()) << bad;
  }
}

}  // namespace
}  // namespace ss2d
