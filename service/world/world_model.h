// WorldModel: turns one player's stream of server messages into WorldState.
//
// The world model is the brain's edge toward the wire format: it reads the
// typed server messages (ss2d.brain.v1) and produces our own value types;
// nothing above it (physics, chain action, behaviours) sees protobuf.
//
// Implementations: FullStateWorldModel (ground truth from `fullstate`) and
// the perception model in service/world/perception. Not thread-safe: one
// instance per session, used by one decision at a time.
#ifndef SS2D_SERVICE_WORLD_WORLD_MODEL_H_
#define SS2D_SERVICE_WORLD_WORLD_MODEL_H_

#include "absl/status/status.h"
#include "service/action/player_commands.h"
#include "service/params/match_params.h"
#include "service/world/world_state.h"
#include "ss2d/brain/v1/session.pb.h"

namespace ss2d {

class WorldModel {
 public:
  virtual ~WorldModel() = default;

  // (Re)starts the model from a session's hello: side, unum, goalie and the
  // init parameters. Called again when a session resumes; keeps what it
  // knew when the player is the same.
  virtual absl::Status Init(const brain::v1::Hello& hello) = 0;

  // Feeds every message of one decision request, in arrival order.
  virtual void Update(const brain::v1::DecisionRequest& request) = 0;

  // Tells the model what was sent this cycle (for dead reckoning of the
  // player's own motion). Called after each decision.
  virtual void OnCommandsSent(const PlayerCommands& commands) = 0;

  virtual const WorldState& state() const = 0;
  virtual const MatchParams& params() const = 0;

  // The server's ground truth (fullstate) kept beside a perception estimate,
  // for logging only; nullptr when there is none or when state() already is
  // the ground truth.
  virtual const WorldState* ground_truth() const { return nullptr; }
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_WORLD_MODEL_H_
