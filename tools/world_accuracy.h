// WorldAccuracy: scores world-model traces (service/world/perception/
// world_trace.h, JSON lines in the server's global frame) against the
// ground truth of the match's .rcg.
//
// Alignment: a trace line of cycle t is the decision at cycle t, made on
// the see/sense_body that describe the state after the step t-1 -> t,
// which is the .rcg's `show t`. Cycles with more than one show (stoppages,
// where the clock stands still) are skipped: which show a decision saw is
// ambiguous there.
//
// Measures: self position error; ball position error for seen-this-cycle
// (pos_count 0) and overall; teammates' and opponents' position errors
// bucketed by pos_count (0, 1-2, 3-5, 6-10, >10); identity: each tracked
// player is matched to the nearest true player (any side) and counts as
// right when that true player's side equals the estimated side and, where
// the estimated unum is not 0, the unum too.
//
// Breakdown of the seen ball (diagnosis; the headline stays ball_seen):
// by the TRUE self-to-ball distance (bands 0-5, 5-10, 10-20, 20-30, 30-40,
// >= 40 m), and the error of the ball relative to self (estimated ball -
// estimated self against true ball - true self), which leaves out the
// self-localization error.
//
// Ball velocity error (m/cycle, |estimated - true velocity|): seen this
// cycle, overall, and overall while the true ball moves at >= 1 m/cycle
// (a kicked ball, where intercepts are decided).
#ifndef SS2D_TOOLS_WORLD_ACCURACY_H_
#define SS2D_TOOLS_WORLD_ACCURACY_H_

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "tools/rcg_reader.h"

namespace ss2d {
namespace accuracy {

// One line of a world trace (the estimate only; "truth" is ignored).
struct TracePlayer {
  char side = 'l';
  int unum = 0;
  double x = 0.0;
  double y = 0.0;
  int pos_count = 0;
};
struct TraceLine {
  int cycle = 0;
  char side = 'l';
  int unum = 0;
  double self_x = 0.0;
  double self_y = 0.0;
  double ball_x = 0.0;
  double ball_y = 0.0;
  double ball_vx = 0.0;
  double ball_vy = 0.0;
  int ball_pos_count = 0;
  std::vector<TracePlayer> players;
};

// Parses one JSON line of a world trace.
absl::StatusOr<TraceLine> ParseTraceLine(std::string_view line);

// The q-th percentile (q in [0, 100]) by linear interpolation between
// closest ranks (numpy's default); 0 for an empty set. Sorts `values`.
double Percentile(std::vector<double>* values, double q);

struct Stat {
  size_t n = 0;
  double p50 = 0.0;
  double p95 = 0.0;
  double mean = 0.0;
  double max = 0.0;
};
Stat Summarize(std::vector<double> values);

// The pos_count buckets: 0, 1-2, 3-5, 6-10, >10.
inline constexpr int kBuckets = 5;
int Bucket(int pos_count);
const char* BucketName(int bucket);

// Identity of a tracked player matched to truth.
struct IdentityCount {
  size_t tracked = 0;     // estimated players matched to a true player
  size_t side_right = 0;  // nearest true player is on the estimated side
  size_t with_unum = 0;   // estimated unum != 0
  size_t unum_right = 0;  // ... and (side, unum) equal the nearest truth
  size_t right = 0;       // side right, and unum right where known
};

// Matches each estimated player (excluding nothing) to its nearest true
// player among `truth` (excluding the tracer itself: `self_side`,
// `self_unum`), and adds to `count`. A match farther than `max_dist`
// counts as tracked but not right (a ghost).
void CountIdentity(const std::vector<TracePlayer>& estimated, const rcg::Show& truth,
                   char self_side, int self_unum, double max_dist, IdentityCount* count);

// The true-distance bands of the seen-ball breakdown.
inline constexpr int kDistBands = 6;
int DistBand(double dist);
const char* DistBandName(int band);

struct Report {
  size_t lines = 0;
  size_t lines_scored = 0;
  size_t skipped_no_show = 0;
  size_t skipped_stoppage = 0;
  Stat self;
  Stat ball_seen;
  Stat ball_all;
  // Seen ball by true distance band, and relative to self.
  std::array<Stat, kDistBands> ball_seen_by_dist;
  Stat ball_seen_rel;
  // Ball velocity error: seen this cycle, overall, true speed >= 1.
  Stat ball_vel_seen;
  Stat ball_vel_all;
  Stat ball_vel_fast;
  std::array<Stat, kBuckets> teammates;
  std::array<Stat, kBuckets> opponents;
  IdentityCount identity;
  // Worst self errors (cycle, unum, error) for diagnosis.
  std::vector<std::array<double, 3>> worst_self;
};

// Accumulates errors over trace lines; then Finish() builds the report.
class Accumulator {
 public:
  explicit Accumulator(const rcg::Log* log) : log_(log) {}
  // Adds one trace line.
  void Add(const TraceLine& line);
  Report Finish() const;

 private:
  const rcg::Log* log_;
  Report counts_;
  std::vector<double> self_, ball_seen_, ball_all_, ball_seen_rel_;
  std::vector<double> ball_vel_seen_, ball_vel_all_, ball_vel_fast_;
  std::array<std::vector<double>, kDistBands> ball_seen_dist_;
  std::array<std::vector<double>, kBuckets> mates_, opps_;
  std::vector<std::array<double, 3>> self_errors_;
};

// Reads every *.jsonl in `dir` into `acc`.
absl::Status AddTraceDir(const std::string& dir, Accumulator* acc);

// Human-readable text and JSON renderings of a report.
std::string ReportText(const Report& r);
std::string ReportJson(const Report& r);

}  // namespace accuracy
}  // namespace ss2d

#endif  // SS2D_TOOLS_WORLD_ACCURACY_H_
