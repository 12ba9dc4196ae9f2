// LogQuantizer: rcssserver's log-space distance quantization,
//   Q(x) = exp(rint(ln(x + EPS) / step) * step),   EPS = 1e-10
// (visualsenderplayer.cpp QuantizeObservation), without a log or an exp
// per call.
//
// The constructor finds, for every level k whose band lies in [kMinX,
// kMaxX], the smallest double x with rint(ln(x + EPS) / step) >= k by
// bisection on the formula itself, so a lookup (binary search over the
// band edges) returns exactly the formula's value for every x in that
// range; outside it the formula is evaluated. The ball filter tests each
// of its hypotheses against a see with up to four of these (BallTracker::
// Narrow), where the log and exp were 9 % of a running brain's samples.
// Immutable after construction; thread-safe.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_LOG_QUANTIZER_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_LOG_QUANTIZER_H_

#include <vector>

namespace ss2d {

class LogQuantizer {
 public:
  // The range served from the table (metres); a step <= 0 serves none.
  static constexpr double kMinX = 0.01;
  static constexpr double kMaxX = 250.0;

  explicit LogQuantizer(double step);

  // exp(rint(ln(x + EPS) / step) * step), as the server computes it.
  double Quantize(double x) const;
  // The formula itself.
  static double Reference(double x, double step);

  double step() const { return step_; }

 private:
  double step_;
  // edges_[i]: the smallest x (from kMinX) of the i-th level at or above
  // kMinX's; values_[i]: that level's value. Levels run up to the one that
  // holds kMaxX.
  std::vector<double> edges_;
  std::vector<double> values_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_LOG_QUANTIZER_H_
