// SearchClock: the monotonic clock the chain search reads its deadline
// against, injectable so tests step time explicitly.
//
// SteadySearchClock reads std::chrono::steady_clock. Implementations must
// be monotonic; Now() may be called from the searching thread only.
#ifndef SS2D_SERVICE_CHAIN_SEARCH_CLOCK_H_
#define SS2D_SERVICE_CHAIN_SEARCH_CLOCK_H_

#include <chrono>

namespace ss2d::chain {

class SearchClock {
 public:
  using TimePoint = std::chrono::steady_clock::time_point;
  virtual ~SearchClock() = default;
  virtual TimePoint Now() const = 0;
};

class SteadySearchClock final : public SearchClock {
 public:
  TimePoint Now() const override { return std::chrono::steady_clock::now(); }
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_SEARCH_CLOCK_H_
