// Landmarks: the 55 flags and goals of the rcssserver pitch and its 4 lines,
// with their global coordinates (the server's frame: left goal at -x, "top"
// at -y), looked up by the server's name ("f p r t", "g l", "l b").
//
// Source: rcssserver 19.0.0 src/landmarkreader.cpp and src/serverparam.cpp
// (summarised in /work/shared/reference/rcssserver.md §6). The pitch is fixed
// in the server (not a parameter), so the table is static.
//
// Thread-safety: the tables are immutable after static initialisation; all
// functions are safe to call concurrently.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_LANDMARKS_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_LANDMARKS_H_

#include <optional>
#include <string_view>

#include "absl/types/span.h"
#include "service/geom/vector2d.h"

namespace ss2d {

struct Landmark {
  std::string_view name;  // the server's name without parentheses
  Vector2D pos;           // global coordinates, metres
};

// All 55 flags and goals (53 flags + "g l" + "g r").
absl::Span<const Landmark> AllLandmarks();

// The global position of the flag or goal called `name` ("f c", "g r",
// "f t l 10", ...), or nullopt for an unknown name (including the close-by
// "F"/"G", which carry no identity).
std::optional<Vector2D> LandmarkPosition(std::string_view name);

// A pitch line: x = value (vertical, "l"/"r") or y = value ("t"/"b").
struct FieldLine {
  char id = 0;  // 'l', 'r', 't' or 'b'
  bool vertical = false;
  double value = 0.0;  // the line's x (vertical) or y (horizontal)
  // Direction (degrees, global) of the normal pointing out of the pitch.
  double outward_normal = 0.0;
};

// The line called `name` ("l", "r", "t", "b"), or nullopt.
std::optional<FieldLine> LineByName(std::string_view name);

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_LANDMARKS_H_
