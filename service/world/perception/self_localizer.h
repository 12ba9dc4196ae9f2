// SelfLocalizer: the observer's position and face direction from one `see`.
//
// Method (one see; the prior face only breaks a one-flag tie):
//  1. Face direction candidates: from the nearest seen line (the server
//     reports the angle between the line of sight and the line, rcssserver
//     visualsenderplayer.cpp sendLine/calcLineDir), which fixes the face up
//     to 180 degrees -- both readings with one line, the outside-the-pitch
//     reading with two (the server sends two only off the pitch); and from
//     a weighted rigid alignment (2-D Procrustes) of the seen flags'
//     relative positions onto their known global positions; otherwise from
//     the caller's prior.
//  2. For each candidate, the position is the inverse-variance weighted mean
//     of (flag - polar(dist, face + dir)). A position off the pitch (beyond
//     its margin) loses; then, with two or more flags, the candidate whose
//     flags agree best wins; with one flag (every face agrees) the one
//     nearest the prior face, else the first.
//  3. Gauss-Newton refinement of (x, y, face) over all flag distances and
//     directions and the line direction, each weighted by its quantization
//     error (see Options).
//
// The result is in the server's GLOBAL frame; ToOurFrame converts it for a
// right-side player (pos -> -pos, face -> face + 180, as librcsc does).
//
// Allocation-free: observations are kept in a fixed-size array.
// Thread-safety: a SelfLocalizer is immutable after construction; Localize
// is const and may be called concurrently.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_SELF_LOCALIZER_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_SELF_LOCALIZER_H_

#include <optional>

#include "absl/status/statusor.h"
#include "service/geom/vector2d.h"
#include "service/world/world_state.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d {

struct SelfPose {
  Vector2D pos;
  // Face direction (body + neck), degrees.
  double face = 0.0;
  // Estimated 1-sigma position error (metres) and face error (degrees),
  // from the weighted least-squares covariance.
  double pos_sigma = 0.0;
  double face_sigma = 0.0;
  int flags_used = 0;
  bool used_line = false;
};

// `global` converted into the frame of a player on `side`.
SelfPose ToOurFrame(const SelfPose& global, Side side);

class SelfLocalizer {
 public:
  struct Options {
    // Relative 1-sigma error of a flag distance: the log distance is
    // quantized with quantize_step_l = 0.01 (rcssserver.md §4), a uniform
    // error of +-0.5% -> 0.01 / sqrt(12).
    double flag_dist_rel_sigma = 0.01 / 3.4641016;
    // Absolute 1-sigma error from the final 0.1 m rounding: 0.1 / sqrt(12).
    double dist_round_sigma = 0.1 / 3.4641016;
    // Directions are rounded to whole degrees: 1 / sqrt(12).
    double dir_sigma_deg = 1.0 / 3.4641016;
    // Gauss-Newton iterations after the initial estimate.
    int iterations = 4;
    // Flags beyond this distance are ignored (their error is largest);
    // 125 = everything on the pitch.
    double max_flag_dist = 125.0;
    // Where a player can be (global |x|, |y|): the pitch plus the server's
    // pitch margin (5 m) and a metre of noise. A face whose position falls
    // beyond loses to any other candidate.
    double max_abs_x = 52.5 + 5.0 + 1.0;
    double max_abs_y = 34.0 + 5.0 + 1.0;
  };

  SelfLocalizer() : SelfLocalizer(Options{}) {}
  explicit SelfLocalizer(const Options& options) : options_(options) {}

  // Localizes from `see`. `prior_face` (global degrees) is used when the
  // see has fewer than two named flags: the face itself without a line, the
  // nearer of the line's two readings with one. Fails when the see
  // has no named flag, or a single flag and no way to know the face.
  absl::StatusOr<SelfPose> Localize(const brain::v1::See& see,
                                    std::optional<double> prior_face = std::nullopt) const;

 private:
  Options options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_SELF_LOCALIZER_H_
