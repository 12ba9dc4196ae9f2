#include "service/world/fullstate_world_model.h"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "service/world/param_convert.h"

namespace ss2d {
namespace {

namespace pb = brain::v1;

Side FromProtoSide(pb::Side s) {
  switch (s) {
    case pb::SIDE_LEFT:
      return Side::kLeft;
    case pb::SIDE_RIGHT:
      return Side::kRight;
    default:
      return Side::kUnknown;
  }
}

bool ValidUnum(int unum, int max_unum) { return unum >= 1 && unum <= max_unum; }

}  // namespace

FullStateWorldModel::FullStateWorldModel() {
  our_types_.fill(-1);
  their_types_.fill(-1);
  params_.types.push_back(PlayerType{}.Derive(params_.server));
}

absl::Status FullStateWorldModel::Init(const pb::Hello& hello) {
  const pb::InitReply& reply = hello.init().init();
  Side side = FromProtoSide(hello.side());
  if (side == Side::kUnknown) side = FromProtoSide(reply.side());
  const int unum = hello.unum() > 0 ? hello.unum() : reply.unum();

  absl::StatusOr<MatchParams> params = MatchParamsFromProto(hello.init());
  if (!params.ok()) return params.status();
  params_ = *std::move(params);

  const bool same_player = initialized_ && side == state_.our_side && unum == state_.self.unum;
  if (!same_player) {
    state_ = WorldState{};
    has_fullstate_ = false;
    last_sense_time_ = -1;
    our_types_.fill(-1);
    their_types_.fill(-1);
    state_.self.stamina = params_.server.stamina_max;
    state_.self.stamina_capacity = params_.server.stamina_capacity;
    state_.self.effort = params_.server.effort_init;
    state_.self.recovery = params_.server.recover_init;
  }
  state_.our_side = side;
  state_.self.unum = unum;
  state_.self.goalie = hello.goalie();
  if (!same_player && !reply.play_mode().empty()) {
    SetPlayMode(ParsePlayMode(reply.play_mode(), our_side_left()));
  }
  for (const pb::ChangePlayerType& change : hello.init().changes()) ApplyChangePlayerType(change);
  if (ValidUnum(unum, kMaxUnum) && our_types_[static_cast<size_t>(unum)] >= 0) {
    state_.self.type_id = our_types_[static_cast<size_t>(unum)];
  }
  initialized_ = true;
  return absl::OkStatus();
}

void FullStateWorldModel::Update(const pb::DecisionRequest& request) {
  for (const pb::ServerMessage& m : request.messages()) Apply(m);
}

void FullStateWorldModel::OnCommandsSent(const PlayerCommands& /*commands*/) {
  // Ground truth arrives every cycle; nothing to dead-reckon.
}

void FullStateWorldModel::Apply(const pb::ServerMessage& m) {
  switch (m.body_case()) {
    case pb::ServerMessage::kInit:
      ApplyInitReply(m.init());
      break;
    case pb::ServerMessage::kSenseBody:
      ApplySenseBody(m.sense_body());
      break;
    case pb::ServerMessage::kHear:
      if (m.hear().sender_case() == pb::Hear::kReferee) {
        ApplyReferee(m.hear().time(), m.hear().referee());
      }
      break;
    case pb::ServerMessage::kFullstate:
      ApplyFullState(m.fullstate());
      break;
    case pb::ServerMessage::kChangePlayerType:
      ApplyChangePlayerType(m.change_player_type());
      break;
    case pb::ServerMessage::kScore:
      state_.our_score = m.score().our();
      state_.their_score = m.score().their();
      break;
    default:
      break;
  }
}

void FullStateWorldModel::ApplyInitReply(const pb::InitReply& init) {
  const Side side = FromProtoSide(init.side());
  if (side != Side::kUnknown) state_.our_side = side;
  if (!init.reconnect() && init.unum() > 0) state_.self.unum = init.unum();
  if (!init.play_mode().empty()) SetPlayMode(ParsePlayMode(init.play_mode(), our_side_left()));
}

void FullStateWorldModel::AdvanceClock(int time) {
  if (time == last_sense_time_) {
    ++state_.stopped_cycles;
  } else {
    state_.stopped_cycles = 0;
  }
  last_sense_time_ = time;
  state_.cycle = time;
}

void FullStateWorldModel::ApplySenseBody(const pb::SenseBody& sb) {
  AdvanceClock(sb.time());
  SelfState& self = state_.self;
  self.stamina = sb.stamina();
  self.effort = sb.effort();
  self.stamina_capacity = sb.stamina_capacity();
  self.neck = sb.head_angle();
  self.tackle_expires = sb.tackle_expires();
  self.foul_charged = sb.foul_charged();
  if (!has_fullstate_) {
    // Without a pose the body angle is unknown; keep the speed direction
    // relative to the (assumed) body so the magnitude is still right.
    self.vel = Vector2D::Polar(sb.speed(), self.body + self.neck + sb.speed_direction());
  }
}

void FullStateWorldModel::SetPlayMode(const PlayMode& mode) {
  if (mode.mode == GameMode::kUnknown) return;
  state_.play_mode = mode;
}

void FullStateWorldModel::ApplyReferee(int /*time*/, const std::string& msg) {
  // Referee events that end a half or the match; the server switches to
  // before_kick_off / time_over after them.
  if (msg == "half_time" || msg == "time_extended") {
    SetPlayMode(PlayMode{GameMode::kBeforeKickOff, ModeSide::kNone});
    return;
  }
  if (msg == "time_up" || msg == "time_up_without_a_team") {
    SetPlayMode(PlayMode{GameMode::kTimeOver, ModeSide::kNone});
    return;
  }
  const PlayMode mode = ParsePlayMode(msg, our_side_left());
  if (mode.mode == GameMode::kGoal && msg.size() > 7) {
    // goal_l_N: N is the scoring team's new score.
    const int score = std::atoi(msg.c_str() + 7);
    if (mode.side == ModeSide::kOurs) {
      state_.our_score = score;
    } else {
      state_.their_score = score;
    }
  }
  SetPlayMode(mode);
}

void FullStateWorldModel::ApplyChangePlayerType(const pb::ChangePlayerType& change) {
  const int unum = change.unum();
  if (!ValidUnum(unum, kMaxUnum)) return;
  const size_t idx = static_cast<size_t>(unum);
  if (change.has_type()) {
    our_types_[idx] = change.type();
    if (unum == state_.self.unum) state_.self.type_id = change.type();
    for (PlayerState& p : state_.teammates) {
      if (p.unum == unum) p.type_id = change.type();
    }
  } else {
    their_types_[idx] = -1;  // changed to a type we are not told
  }
}

void FullStateWorldModel::ApplyFullState(const pb::FullState& fs) {
  const Side side = state_.our_side;
  const bool left = our_side_left();
  state_.cycle = fs.time();
  SetPlayMode(ParsePlayMode(fs.play_mode(), left));
  state_.our_score = fs.score_our();
  state_.their_score = fs.score_their();

  BallState& ball = state_.ball;
  ball.pos = FromGlobal({fs.ball().x(), fs.ball().y()}, side);
  ball.vel = FromGlobal({fs.ball().vx(), fs.ball().vy()}, side);
  ball.pos_count = 0;
  ball.vel_count = 0;

  const pb::Side our_proto_side = left ? pb::SIDE_LEFT : pb::SIDE_RIGHT;
  state_.teammates.clear();
  state_.opponents.clear();
  for (const pb::FullStatePlayer& fp : fs.players()) {
    const bool ours = fp.side() == our_proto_side;
    const Vector2D pos = FromGlobal({fp.x(), fp.y()}, side);
    const Vector2D vel = FromGlobal({fp.vx(), fp.vy()}, side);
    const double body = AngleFromGlobal(fp.body(), side);
    if (ValidUnum(fp.unum(), kMaxUnum)) {
      (ours ? our_types_ : their_types_)[static_cast<size_t>(fp.unum())] = fp.type();
    }
    if (ours && fp.unum() == state_.self.unum) {
      SelfState& self = state_.self;
      self.goalie = fp.goalie() || self.goalie;
      self.type_id = fp.type();
      self.pos = pos;
      self.vel = vel;
      self.body = body;
      self.neck = fp.neck();
      self.stamina = fp.stamina();
      self.effort = fp.effort();
      self.recovery = fp.recovery();
      self.stamina_capacity = fp.stamina_capacity();
      self.pos_count = 0;
      self.localized = true;
      continue;
    }
    PlayerState p;
    p.ours = ours;
    p.unum = fp.unum();
    p.goalie = fp.goalie();
    p.type_id = fp.type();
    p.pos = pos;
    p.vel = vel;
    p.body = body;
    p.neck = fp.neck();
    p.pos_count = 0;
    p.vel_count = 0;
    p.body_count = 0;
    p.tackling = fp.tackling();
    p.kicking = fp.kicking();
    p.charged = fp.foul_charged();
    (ours ? state_.teammates : state_.opponents).push_back(p);
  }
  state_.from_fullstate = true;
  has_fullstate_ = true;
  UpdateLines();
}

void FullStateWorldModel::UpdateLines() {
  const double half_length = params_.server.pitch_length * 0.5;
  // Offside line: the second-last opponent or the ball, whichever is
  // further forward, and never behind the halfway line.
  std::vector<double> xs;
  for (const PlayerState& p : state_.opponents) xs.push_back(p.pos.x);
  while (xs.size() < 2) xs.push_back(half_length);
  std::partial_sort(xs.begin(), xs.begin() + 2, xs.end(), std::greater<double>());
  state_.offside_line_x = std::max({xs[1], state_.ball.pos.x, 0.0});

  // Our defense line: the deepest of our field players.
  double line = state_.self.goalie ? half_length : state_.self.pos.x;
  for (const PlayerState& p : state_.teammates) {
    if (!p.goalie) line = std::min(line, p.pos.x);
  }
  state_.our_defense_line_x = line;
}

std::unique_ptr<WorldModel> MakeFullStateWorldModel() {
  return std::make_unique<FullStateWorldModel>();
}

}  // namespace ss2d
