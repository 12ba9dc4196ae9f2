#include "service/world/perception/log_quantizer.h"

#include <algorithm>
#include <cmath>

namespace ss2d {
namespace {

constexpr double kEps = 1.0e-10;

double Level(double x, double step) { return std::rint(std::log(x + kEps) / step); }

}  // namespace

double LogQuantizer::Reference(double x, double step) { return std::exp(Level(x, step) * step); }

LogQuantizer::LogQuantizer(double step) : step_(step) {
  if (!(step > 0.0)) return;
  const int lo = static_cast<int>(Level(kMinX, step));
  const int hi = static_cast<int>(Level(kMaxX, step));
  // Levels lo+1 .. hi start inside the range; the edge of each is found by
  // bisection between the x of the previous level's start and kMaxX.
  edges_.push_back(kMinX);
  values_.push_back(std::exp(lo * step));
  for (int k = lo + 1; k <= hi; ++k) {
    double below = edges_.back();  // level < k
    double above = kMaxX;          // level >= k
    while (true) {
      const double mid = below + (above - below) * 0.5;
      if (mid <= below || mid >= above) break;
      if (Level(mid, step) >= k) {
        above = mid;
      } else {
        below = mid;
      }
    }
    edges_.push_back(above);
    values_.push_back(std::exp(k * step));
  }
}

double LogQuantizer::Quantize(double x) const {
  if (edges_.empty() || !(x >= kMinX) || x > kMaxX) return Reference(x, step_);
  // The last edge <= x.
  const auto it = std::upper_bound(edges_.begin(), edges_.end(), x);
  return values_[static_cast<size_t>(it - edges_.begin()) - 1];
}

}  // namespace ss2d
