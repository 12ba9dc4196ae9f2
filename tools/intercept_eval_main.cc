// ss2d-intercept-eval RCG [--misses] [--events] [--legacy] [--tackle P] [--angled]:
// (--events: one line per scored event, hit / miss / slow)
// scores InterceptEstimator's predicted first player to a free ball
// against a match's .rcg. --legacy: the first version's kicker attribution
// (any risen counter); --tackle P: a tackle with success probability >= P
// counts as reaching the ball; --angled: angled dashes without a turn;
// --tie-margin: equal predictions broken by the estimate's margin;
// --team-tackle SIDE,P,PDANGER: that team's players (ours: l) also reach
// the ball by a tackle of success >= P (>= PDANGER nearer their goal than
// x -30), as its known tackle policy does.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tools/intercept_eval.h"
#include "tools/rcg_reader.h"

int main(int argc, char** argv) {
  std::string rcg;
  bool misses = false;
  bool all_events = false;
  ss2d::intercept_eval::EvalOptions options;
  bool bad = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--misses") {
      misses = true;
    } else if (a == "--events") {
      all_events = true;
    } else if (a == "--legacy") {
      options.legacy_attribution = true;
    } else if (a == "--tie-margin") {
      options.tie_by_margin = true;
    } else if (a == "--team-tackle" && i + 1 < argc) {
      // SIDE,P,PDANGER: e.g. l,0.7,0.35 (ours, TackleOptions' defaults).
      char side = 0;
      double p = 0.0, pd = 0.0;
      char tail = 0;
      bad = bad || std::sscanf(argv[++i], "%c,%lf,%lf%c", &side, &p, &pd, &tail) != 3 ||
            (side != 'l' && side != 'r') || !(p >= 0.0 && p < 1.0) || !(pd >= 0.0 && pd < 1.0);
      options.tackle_team_side = side;
      options.team_tackle_probability = p;
      options.team_tackle_probability_danger = pd;
    } else if (a == "--team-tackle-cycles" && i + 1 < argc) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      bad = bad || end == nullptr || *end != '\0' || n < 0 || n > 100;
      options.team_tackle_max_cycles = static_cast<int>(n);
    } else if (a == "--angled") {
      options.estimator.allow_angled_dash = true;
    } else if (a == "--tackle" && i + 1 < argc) {
      char* end = nullptr;
      options.estimator.tackle_probability = std::strtod(argv[++i], &end);
      bad = bad || end == nullptr || *end != '\0' ||
            !(options.estimator.tackle_probability >= 0.0 &&
              options.estimator.tackle_probability < 1.0);
    } else if (rcg.empty()) {
      rcg = a;
    } else {
      rcg.clear();
      break;
    }
  }
  if (rcg.empty() || bad) {
    std::fprintf(stderr,
                 "usage: %s RCG [--misses] [--events] [--legacy] [--tackle P(0..1)] [--team-tackle "
                 "SIDE,P,PDANGER [--team-tackle-cycles N]] [--angled] [--tie-margin]\n",
                 argv[0]);
    return 2;
  }
  absl::StatusOr<ss2d::rcg::Log> log = ss2d::rcg::ReadRcgFile(rcg);
  if (!log.ok()) {
    std::fprintf(stderr, "%s\n", log.status().ToString().c_str());
    return 1;
  }
  const ss2d::MatchParams params = ss2d::intercept_eval::ParamsFromLog(*log);
  std::printf("%s vs %s, %zu shows, %zu player types\n", log->left_team.c_str(),
              log->right_team.c_str(), log->shows.size(), log->player_types.size());
  const ss2d::intercept_eval::Result r = ss2d::intercept_eval::Evaluate(*log, params, options);
  std::fputs(ss2d::intercept_eval::ResultText(r, misses, all_events).c_str(), stdout);
  return 0;
}
