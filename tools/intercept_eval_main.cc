// ss2d-intercept-eval RCG [--misses]: scores InterceptEstimator's
// predicted first player to a free ball against a match's .rcg.
#include <cstdio>
#include <string>

#include "tools/intercept_eval.h"
#include "tools/rcg_reader.h"

int main(int argc, char** argv) {
  std::string rcg;
  bool misses = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--misses") {
      misses = true;
    } else if (rcg.empty()) {
      rcg = a;
    } else {
      rcg.clear();
      break;
    }
  }
  if (rcg.empty()) {
    std::fprintf(stderr, "usage: %s RCG [--misses]\n", argv[0]);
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
  const ss2d::intercept_eval::Result r = ss2d::intercept_eval::Evaluate(*log, params);
  std::fputs(ss2d::intercept_eval::ResultText(r, misses).c_str(), stdout);
  return 0;
}
