#include "service/world/perception/landmarks.h"

#include <array>

namespace ss2d {
namespace {

// Pitch half-sizes and flag offsets (rcssserver serverparam.cpp: 105 x 68,
// pitch margin 5, goal width 14.02, penalty area 16.5 x 40.32).
constexpr double kHalfL = 52.5;
constexpr double kHalfW = 34.0;
constexpr double kOutL = 57.5;   // kHalfL + margin
constexpr double kOutW = 39.0;   // kHalfW + margin
constexpr double kGoalY = 7.01;  // goal_width / 2
constexpr double kPenX = 36.0;   // kHalfL - 16.5
constexpr double kPenY = 20.16;  // 40.32 / 2

constexpr std::array<Landmark, 55> kLandmarks = {{
    {"f c", {0.0, 0.0}},
    {"f c t", {0.0, -kHalfW}},
    {"f c b", {0.0, kHalfW}},
    {"f l t", {-kHalfL, -kHalfW}},
    {"f l b", {-kHalfL, kHalfW}},
    {"f r t", {kHalfL, -kHalfW}},
    {"f r b", {kHalfL, kHalfW}},
    {"g l", {-kHalfL, 0.0}},
    {"g r", {kHalfL, 0.0}},
    {"f g l t", {-kHalfL, -kGoalY}},
    {"f g l b", {-kHalfL, kGoalY}},
    {"f g r t", {kHalfL, -kGoalY}},
    {"f g r b", {kHalfL, kGoalY}},
    {"f p l t", {-kPenX, -kPenY}},
    {"f p l c", {-kPenX, 0.0}},
    {"f p l b", {-kPenX, kPenY}},
    {"f p r t", {kPenX, -kPenY}},
    {"f p r c", {kPenX, 0.0}},
    {"f p r b", {kPenX, kPenY}},
    {"f t 0", {0.0, -kOutW}},
    {"f t l 10", {-10.0, -kOutW}},
    {"f t l 20", {-20.0, -kOutW}},
    {"f t l 30", {-30.0, -kOutW}},
    {"f t l 40", {-40.0, -kOutW}},
    {"f t l 50", {-50.0, -kOutW}},
    {"f t r 10", {10.0, -kOutW}},
    {"f t r 20", {20.0, -kOutW}},
    {"f t r 30", {30.0, -kOutW}},
    {"f t r 40", {40.0, -kOutW}},
    {"f t r 50", {50.0, -kOutW}},
    {"f b 0", {0.0, kOutW}},
    {"f b l 10", {-10.0, kOutW}},
    {"f b l 20", {-20.0, kOutW}},
    {"f b l 30", {-30.0, kOutW}},
    {"f b l 40", {-40.0, kOutW}},
    {"f b l 50", {-50.0, kOutW}},
    {"f b r 10", {10.0, kOutW}},
    {"f b r 20", {20.0, kOutW}},
    {"f b r 30", {30.0, kOutW}},
    {"f b r 40", {40.0, kOutW}},
    {"f b r 50", {50.0, kOutW}},
    {"f l 0", {-kOutL, 0.0}},
    {"f l t 10", {-kOutL, -10.0}},
    {"f l t 20", {-kOutL, -20.0}},
    {"f l t 30", {-kOutL, -30.0}},
    {"f l b 10", {-kOutL, 10.0}},
    {"f l b 20", {-kOutL, 20.0}},
    {"f l b 30", {-kOutL, 30.0}},
    {"f r 0", {kOutL, 0.0}},
    {"f r t 10", {kOutL, -10.0}},
    {"f r t 20", {kOutL, -20.0}},
    {"f r t 30", {kOutL, -30.0}},
    {"f r b 10", {kOutL, 10.0}},
    {"f r b 20", {kOutL, 20.0}},
    {"f r b 30", {kOutL, 30.0}},
}};

}  // namespace

absl::Span<const Landmark> AllLandmarks() { return kLandmarks; }

std::optional<Vector2D> LandmarkPosition(std::string_view name) {
  // 55 short names: a linear scan is a few hundred byte compares and needs
  // no allocation or static initialisation.
  for (const Landmark& l : kLandmarks) {
    if (l.name == name) return l.pos;
  }
  return std::nullopt;
}

std::optional<FieldLine> LineByName(std::string_view name) {
  if (name.size() != 1) return std::nullopt;
  switch (name[0]) {
    case 'l':
      return FieldLine{'l', true, -kHalfL, 180.0};
    case 'r':
      return FieldLine{'r', true, kHalfL, 0.0};
    case 't':
      return FieldLine{'t', false, -kHalfW, -90.0};
    case 'b':
      return FieldLine{'b', false, kHalfW, 90.0};
    default:
      return std::nullopt;
  }
}

}  // namespace ss2d
