// WorldTraceWriter: one JSON object per line per decision, so a player's
// estimated world (and the fullstate truth beside it, when present) can be
// plotted or scored offline.
//
// Line format (coordinates in the SERVER's GLOBAL frame: a right-side
// player's state is rotated back by 180 degrees; angles in degrees):
//   {"cycle":N,"side":"l"|"r","unum":U,
//    "self":{"x":..,"y":..,"body":..,"neck":..},
//    "ball":{"x":..,"y":..,"vx":..,"vy":..,"pos_count":..},
//    "players":[{"side":"l"|"r","unum":0 if unknown,"x":..,"y":..,"pos_count":..,
//                "vx":..,"vy":..,"vel_count":..
//                [,"goalie":true when seen as a goalie]},...],
//    "truth":{ same "self"/"ball"/"players" members },   <- only with truth
//    "decision":{"intent":"intercept","body":"dash 100 0",...}}  <- when given
// One file per player: <dir>/<team>_<unum>.jsonl (the directory must exist).
//
// Thread-safety: none; one writer per player. Write formats into a reused
// buffer (no allocation once it has grown).
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_WORLD_TRACE_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_WORLD_TRACE_H_

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "service/world/world_state.h"

namespace ss2d {

class WorldTraceWriter {
 public:
  WorldTraceWriter() = default;
  ~WorldTraceWriter();
  WorldTraceWriter(const WorldTraceWriter&) = delete;
  WorldTraceWriter& operator=(const WorldTraceWriter&) = delete;

  // Opens (truncates) <dir>/<team>_<unum>.jsonl.
  absl::Status Open(std::string_view dir, std::string_view team, int unum);
  bool is_open() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }

  // Appends one line for `estimate`, with `truth` when not null, and
  // `decision` (a JSON object's text, e.g. {"intent":"intercept",...}) as
  // member "decision" when not empty.
  absl::Status Write(const WorldState& estimate, const WorldState* truth,
                     std::string_view decision = {});
  absl::Status Flush();
  void Close();

  // The JSON line (without the newline) Write would emit; for tests.
  static void Format(const WorldState& estimate, const WorldState* truth, std::string* out,
                     std::string_view decision = {});

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::string buffer_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_WORLD_TRACE_H_
