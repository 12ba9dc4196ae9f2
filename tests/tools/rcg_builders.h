// Small builders of rcg values for the tools' tests on constructed logs.
#ifndef SS2D_TESTS_TOOLS_RCG_BUILDERS_H_
#define SS2D_TESTS_TOOLS_RCG_BUILDERS_H_

#include "tools/rcg_reader.h"

namespace ss2d::rcg::testing {

// A standing player of `side` ('l' / 'r') at (x, y) facing `body` degrees.
inline Player MakePlayer(char side, int unum, double x, double y, double body = 0.0) {
  Player p;
  p.side = side;
  p.unum = unum;
  p.state = kStateStand;
  p.x = x;
  p.y = y;
  p.body = body;
  return p;
}

}  // namespace ss2d::rcg::testing

#endif  // SS2D_TESTS_TOOLS_RCG_BUILDERS_H_
