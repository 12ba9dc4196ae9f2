// RcgFullState: the server's `fullstate` of one cycle rebuilt from a game
// log's show line, so that a recorded match (played without fullstate) can
// be replayed with its ground truth: ss2d-replay --truth_rcg appends it to
// each recorded request, the perception world model keeps it as its ground
// truth, and --decide_on_truth's parts (TruthParts) then apply offline as
// they would in a match with server::fullstate_l on.
//
// A show holds what the server's fullstate holds for the ball and the
// players (global frame: positions, velocities, body and neck angles,
// types, stamina, goalie / tackle / kick / foul flags); the counters, view,
// arm and score are not filled (the truth parts use none of them). Pure function; thread-safe.
#ifndef SS2D_TOOLS_REPLAY_RCG_FULLSTATE_H_
#define SS2D_TOOLS_REPLAY_RCG_FULLSTATE_H_

#include "ss2d/brain/v1/sensors.pb.h"
#include "tools/rcg_reader.h"

namespace ss2d::replay {

// The fullstate of `show` (time = its cycle, play mode = the one in force).
brain::v1::FullState FullStateFromShow(const rcg::Show& show);

}  // namespace ss2d::replay

#endif  // SS2D_TOOLS_REPLAY_RCG_FULLSTATE_H_
