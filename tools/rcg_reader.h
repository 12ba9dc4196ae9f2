// RcgReader: parses rcssserver text game logs (.rcg, version 6 "ULG6") into
// per-show ground truth: ball and players (position, velocity, body, neck,
// flags and command counters), play mode changes, team names and scores,
// and the (server_param ...) / (player_type ...) lines as key/value maps.
//
// Show line grammar (rcssserver 19):
//   (show T ((b) x y vx vy) ((side unum) type state x y vx vy body neck
//     [pointx pointy] (v h|l width) [(fp dist dir)] (s stamina effort
//     recovery [capacity]) [(f side unum)] (c kick dash turn catch move
//     turn_neck change_view say tackle pointto attentionto [change_focus]))
//     ...)
// All coordinates are the server's global frame.
//
// The clock stands still during stoppages, so a cycle number may have
// several shows; RcgLog keeps them all in file order and LastShowAt()
// returns the last one of a cycle.
#ifndef SS2D_TOOLS_RCG_READER_H_
#define SS2D_TOOLS_RCG_READER_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace ss2d {
namespace rcg {

// Player state flags of the show line (rcssserver types.h).
inline constexpr unsigned kStateStand = 0x1;
inline constexpr unsigned kStateKick = 0x2;
inline constexpr unsigned kStateGoalie = 0x8;
inline constexpr unsigned kStateCatch = 0x10;
inline constexpr unsigned kStateTackle = 0x1000;
inline constexpr unsigned kStateFoulCharged = 0x20000;

struct Ball {
  double x = 0.0;
  double y = 0.0;
  double vx = 0.0;
  double vy = 0.0;
};

struct Player {
  char side = 'l';  // 'l' or 'r'
  int unum = 0;
  int type = 0;
  unsigned state = 0;
  double x = 0.0;
  double y = 0.0;
  double vx = 0.0;
  double vy = 0.0;
  double body = 0.0;  // degrees, global
  double neck = 0.0;  // relative to the body
  double stamina = 0.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 0.0;
  // Command counters from (c ...).
  int kick_count = 0;
  int dash_count = 0;
  int turn_count = 0;
  int catch_count = 0;
  int move_count = 0;
  int tackle_count = 0;

  bool on_field() const { return (state & kStateStand) != 0; }
  bool goalie() const { return (state & kStateGoalie) != 0; }
};

struct Show {
  int cycle = 0;
  // Play mode in force at this show (the last (playmode ...) line before it).
  std::string play_mode;
  Ball ball;
  std::vector<Player> players;

  // The player (side, unum), or nullptr.
  const Player* Find(char side, int unum) const;
};

struct PlayModeChange {
  int cycle = 0;
  std::string mode;
};

struct Log {
  int version = 0;
  std::string left_team;
  std::string right_team;
  int left_score = 0;
  int right_score = 0;
  std::map<std::string, double> server_params;
  // Indexed by (player_type (id N) ...); each a name -> value map.
  std::vector<std::map<std::string, double>> player_types;
  std::vector<PlayModeChange> play_modes;
  std::vector<Show> shows;

  // Index into `shows` of the last show with `cycle`, or -1.
  int LastShowAt(int cycle) const;
  // Number of shows with `cycle` (more than one during stoppages).
  int ShowCount(int cycle) const;

 private:
  friend absl::StatusOr<Log> ParseRcg(std::string_view text);
  void BuildIndex();
  std::map<int, std::pair<int, int>> index_;  // cycle -> (last index, count)
};

// Parses one "(show ...)" line.
absl::StatusOr<Show> ParseShowLine(std::string_view line);
// Parses "(key value)(key value)..." as in (server_param ...) lines;
// non-numeric values are skipped.
std::map<std::string, double> ParseParamLine(std::string_view line);

// Parses a whole text .rcg (v4..v6 show syntax).
absl::StatusOr<Log> ParseRcg(std::string_view text);
absl::StatusOr<Log> ReadRcgFile(const std::string& path);

}  // namespace rcg
}  // namespace ss2d

#endif  // SS2D_TOOLS_RCG_READER_H_
