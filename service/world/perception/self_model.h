// SelfModel: the observer's own state (SelfState in OUR frame) from
// sense_body, the localized pose of each see, and dead reckoning between
// sees from the commands sent and the server's motion model.
//
// Contract, per simulation step (one sense_body):
//   OnSenseBody(sb)   advances one step: applies the turn/move of the last
//                     commands if the server's counters say they executed,
//                     takes the neck angle and stamina, sets the velocity
//                     from (speed dir) relative to the predicted face, and
//                     moves the position by v / decay (the server moves by
//                     the pre-decay velocity: p += v; v *= decay).
//   OnLocalized(pose) replaces position and face by the see's estimate
//                     (body = face - neck) and recomputes the velocity
//                     direction from the new face.
//   OnCommandsSent(c) remembers the body command for the next step.
//
// Thread-safety: none; one instance per player session.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_SELF_MODEL_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_SELF_MODEL_H_

#include "service/action/player_commands.h"
#include "service/params/match_params.h"
#include "service/world/perception/self_localizer.h"
#include "service/world/world_state.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d {

class SelfModel {
 public:
  void Reset(int unum, bool goalie);
  void set_type_id(int id) { state_.type_id = id; }

  // One step. `type` is the player's type, `sp` the server parameters,
  // `moving_allowed` false before kick-off (the server zeroes velocities).
  void OnSenseBody(const brain::v1::SenseBody& sb, const PlayerType& type, const ServerParam& sp,
                   bool moving_allowed);
  // `pose` in our frame.
  void OnLocalized(const SelfPose& pose);
  void OnCommandsSent(const PlayerCommands& commands);

  const SelfState& state() const { return state_; }
  // Face direction (body + neck), our frame.
  double face() const { return NormalizeAngle(state_.body + state_.neck); }
  // Cycles since the face direction was last observed.
  int face_count() const { return face_count_; }

 private:
  SelfState state_;
  // Last sense_body speed, relative to the face.
  double speed_ = 0.0;
  double speed_dir_ = 0.0;
  int face_count_ = 1000;
  // The body command of the last decision, applied at the next step.
  BodyCmd pending_;
  int last_turn_count_ = -1;
  int last_move_count_ = -1;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_SELF_MODEL_H_
