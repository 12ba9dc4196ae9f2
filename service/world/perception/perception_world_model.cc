#include "service/world/perception/perception_world_model.h"

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "service/world/opponent_types_message.h"
#include "service/world/param_convert.h"
#include "service/world/perception/say_codec.h"
#include "service/world/play_mode.h"

namespace ss2d {
namespace {

// The ball counts as known, for the players' roles, when seen (or heard)
// within this many cycles.
constexpr int kRoleBallMaxCount = 3;

Side SideFromProto(brain::v1::Side s) {
  switch (s) {
    case brain::v1::SIDE_LEFT:
      return Side::kLeft;
    case brain::v1::SIDE_RIGHT:
      return Side::kRight;
    default:
      return Side::kUnknown;
  }
}

double ViewAngle(brain::v1::ViewWidth w) {
  // Synchronous see mode (the v18 default): narrow 60, normal 120, wide 180
  // degrees (rcssserver player.cpp, rcssserver.md §1).
  switch (w) {
    case brain::v1::VIEW_WIDTH_NARROW:
      return 60.0;
    case brain::v1::VIEW_WIDTH_WIDE:
      return 180.0;
    default:
      return 120.0;
  }
}

// The second-largest of the values, or nullopt with fewer than two.
template <typename F>
std::optional<double> SecondLargest(const std::vector<PlayerState>& ps, int max_count, F value) {
  double a = -1e9, b = -1e9;
  int n = 0;
  for (const PlayerState& p : ps) {
    if (p.pos_count > max_count) continue;
    const double v = value(p);
    ++n;
    if (v > a) {
      b = a;
      a = v;
    } else if (v > b) {
      b = v;
    }
  }
  if (n < 2) return std::nullopt;
  return b;
}

}  // namespace

PerceptionWorldModel::PerceptionWorldModel(const Options& options)
    : options_(options),
      localizer_(options.localizer),
      ball_(options.ball),
      players_(options.players) {
  our_types_.fill(-1);
  their_types_.fill(-1);
}

absl::Status PerceptionWorldModel::Init(const brain::v1::Hello& hello) {
  absl::StatusOr<MatchParams> params = MatchParamsFromProto(hello.init());
  if (!params.ok()) return params.status();
  Side side = SideFromProto(hello.side());
  if (side == Side::kUnknown) side = SideFromProto(hello.init().init().side());
  const int unum = hello.unum() > 0 ? hello.unum() : hello.init().init().unum();
  if (side == Side::kUnknown) return absl::InvalidArgumentError("hello: side unknown");
  if (unum < 1 || unum > 11) return absl::InvalidArgumentError("hello: unum out of 1..11");

  params_ = *std::move(params);
  // The ground-truth model only mirrors fullstate; its Init errors are ours.
  (void)truth_.Init(hello);

  const bool same = initialized_ && state_.self.unum == unum && state_.our_side == side &&
                    team_name_ == hello.team_name();
  for (const brain::v1::ChangePlayerType& c : hello.init().changes()) {
    if (c.has_type() && c.unum() >= 1 && c.unum() <= 11)
      our_types_[static_cast<size_t>(c.unum())] = c.type();
  }
  if (same) return absl::OkStatus();

  team_name_ = hello.team_name();
  their_types_.fill(-1);
  state_ = WorldState{};
  state_.our_side = side;
  state_.play_mode = ParsePlayMode(hello.init().init().play_mode(), side != Side::kRight);
  self_.Reset(unum, hello.goalie());
  if (our_types_[static_cast<size_t>(unum)] >= 0)
    self_.set_type_id(our_types_[static_cast<size_t>(unum)]);
  ball_.Reset();
  players_.Reset(team_name_, unum);
  last_sense_time_ = -1;
  last_pose_.reset();
  initialized_ = true;
  Finish();
  return absl::OkStatus();
}

void PerceptionWorldModel::Update(const brain::v1::DecisionRequest& request) {
  for (const brain::v1::ServerMessage& m : request.messages()) Apply(m);
  Finish();
}

void PerceptionWorldModel::Apply(const brain::v1::ServerMessage& message) {
  using M = brain::v1::ServerMessage;
  truth_.Apply(message);
  switch (message.body_case()) {
    case M::kSenseBody:
      OnSenseBody(message.sense_body());
      break;
    case M::kSee:
      OnSee(message.see());
      break;
    case M::kHear:
      OnHear(message.hear());
      break;
    case M::kInit:
      if (message.init().side() != brain::v1::SIDE_UNKNOWN) {
        state_.our_side = SideFromProto(message.init().side());
      }
      state_.play_mode = ParsePlayMode(message.init().play_mode(), state_.our_side != Side::kRight);
      break;
    case M::kChangePlayerType: {
      const brain::v1::ChangePlayerType& c = message.change_player_type();
      if (c.has_type() && c.unum() >= 1 && c.unum() <= 11) {
        our_types_[static_cast<size_t>(c.unum())] = c.type();
        if (c.unum() == self_.state().unum) self_.set_type_id(c.type());
      }
      break;
    }
    case M::kScore:
      state_.our_score = message.score().our();
      state_.their_score = message.score().their();
      break;
    default:
      break;
  }
}

const Vector2D* PerceptionWorldModel::RoleBall() const {
  const BallState& ball = ball_.state();
  if (!state_.play_mode.IsPlayOn() || ball.pos_count > kRoleBallMaxCount) return nullptr;
  return &ball.pos;
}

void PerceptionWorldModel::OnSenseBody(const brain::v1::SenseBody& sb) {
  if (last_sense_time_ >= 0 && sb.time() == last_sense_time_) {
    ++state_.stopped_cycles;
  } else {
    state_.stopped_cycles = 0;
  }
  last_sense_time_ = sb.time();
  state_.cycle = sb.time();
  view_angle_ = ViewAngle(sb.view_width());

  const bool mv = moving();
  ball_.Predict(params_.server, mv);
  players_.Predict(params_.server, mv, RoleBall());
  self_.OnSenseBody(sb, self_type(), params_.server, mv);
  if (mv && sb.collision_ball() && self_.state().localized) {
    ball_.OnCollision(self_.state().pos, self_type().player_size + params_.server.ball_size);
  }
}

void PerceptionWorldModel::OnSee(const brain::v1::See& see) {
  const Side side = state_.our_side;
  std::optional<double> prior;
  if (self_.face_count() < 1000) prior = AngleToGlobal(self_.face(), side);
  absl::StatusOr<SelfPose> pose = localizer_.Localize(see, prior);
  if (pose.ok()) {
    last_pose_ = *pose;
    self_.OnLocalized(ToOurFrame(*pose, side));
  }
  const SelfState& me = self_.state();
  if (!me.localized) return;  // nothing to anchor relative observations to
  const double face = self_.face();
  // The v18 focus point of this see (sense_body focus_point, relative to
  // the face); at the observer when the focus distance is 0.
  const Vector2D focus = me.pos + Vector2D::Polar(me.focus_dist, face + me.focus_dir);
  if (see.ball_seen()) ball_.OnSee(see.ball(), me.pos, face, me.vel, params_.server, focus);
  const Vector2D* role_ball = RoleBall();
  players_.OnSee(see, me.pos, face, me.vel, view_angle_, params_.server, role_ball);
  if (role_ball != nullptr) players_.LearnRoles(*role_ball);
}

void PerceptionWorldModel::OnHear(const brain::v1::Hear& hear) {
  if (hear.has_referee()) {
    const std::string& msg = hear.referee();
    const bool left = state_.our_side != Side::kRight;
    // goal_l_N / goal_r_N carry the new score.
    if (msg.size() > 7 && msg.compare(0, 5, "goal_") == 0 && msg[6] == '_') {
      const int n = std::atoi(msg.c_str() + 7);
      const bool ours = (msg[5] == 'l') == left;
      (ours ? state_.our_score : state_.their_score) = n;
    }
    const PlayMode mode = ParsePlayMode(msg, left);
    if (mode.mode != GameMode::kUnknown) {
      if (mode.mode != GameMode::kPlayOn && mode.mode != GameMode::kDropBall) ball_.SetStopped();
      state_.play_mode = mode;
    }
    return;
  }
  if (hear.has_coach()) {
    // Our online coach only (the other team's coach speaks its own code).
    const char* ours = state_.our_side == Side::kRight ? "online_coach_right" : "online_coach_left";
    if (!options_.use_coach_opponent_types || hear.coach().who() != ours) return;
    absl::StatusOr<std::array<int, 12>> types = DecodeOpponentTypes(hear.coach().message());
    if (!types.ok()) return;
    for (int unum = 1; unum <= 11; ++unum) {
      const int t = (*types)[static_cast<size_t>(unum)];
      their_types_[static_cast<size_t>(unum)] =
          t >= 0 && static_cast<size_t>(t) < params_.types.size() ? t : -1;
    }
    return;
  }
  if (hear.has_teammate()) {
    absl::StatusOr<SayMessage> m = DecodeSay(hear.teammate().message());
    // Said at the previous cycle's decision, heard now: one step old.
    if (m.ok() && (m->kind == SayMessage::Kind::kOpponents || m->kind == SayMessage::Kind::kSelf)) {
      if (m->kind == SayMessage::Kind::kSelf) {
        players_.OnHeardTeammate(hear.teammate().unum(), m->sender_pos, 1);
      }
      for (int i = 0; i < m->num_opponents; ++i) {
        const SaidPlayer& o = m->opponents[static_cast<size_t>(i)];
        players_.OnHeardOpponent(o.unum, o.pos, 1);
      }
    } else if (m.ok()) {
      ball_.OnHeard(m->ball_pos, m->ball_vel, 1, params_.server, m->sender_dist, m->kick);
      if (m->kind == SayMessage::Kind::kPass) {
        state_.heard_pass = {m->receiver, m->target, static_cast<int>(hear.time())};
      }
    }
  }
}

void PerceptionWorldModel::OnCommandsSent(const PlayerCommands& commands) {
  const KickCmd* kick = std::get_if<KickCmd>(&commands.body);
  if (options_.predict_own_kick && kick != nullptr && self_.state().localized && moving()) {
    const KickModel model(params_.server, self_type());
    ball_.OnOwnKick(model, self_.state().pos, self_.state().body,
                    KickCommand{kick->power, kick->direction});
  }
  self_.OnCommandsSent(commands);
}

void PerceptionWorldModel::Finish() {
  state_.from_fullstate = false;
  state_.self = self_.state();
  state_.ball = ball_.state();
  state_.teammates = players_.teammates();
  state_.opponents = players_.opponents();
  if (const Vector2D* role_ball = RoleBall()) {
    players_.FillFromRoles(0, *role_ball, state_.teammates);
    players_.FillFromRoles(1, *role_ball, state_.opponents);
  }
  for (PlayerState& p : state_.teammates) {
    if (p.unum >= 1 && p.unum <= 11 && our_types_[static_cast<size_t>(p.unum)] >= 0) {
      p.type_id = our_types_[static_cast<size_t>(p.unum)];
    }
  }
  for (PlayerState& p : state_.opponents) {
    if (p.unum >= 1 && p.unum <= 11 && their_types_[static_cast<size_t>(p.unum)] >= 0) {
      p.type_id = their_types_[static_cast<size_t>(p.unum)];
    }
  }
  if (options_.decide_on_truth.any() && truth_.has_fullstate()) {
    SubstituteTruth(truth_.state(), options_.decide_on_truth, state_);
  }

  const int max_count = options_.line_max_count;
  const double ball_x = state_.ball.pos_count < 1000 ? state_.ball.pos.x : 0.0;
  const std::optional<double> second_opp =
      SecondLargest(state_.opponents, max_count, [](const PlayerState& p) { return p.pos.x; });
  state_.offside_line_x = std::max({0.0, ball_x, second_opp.value_or(0.0)});

  // Our defense line: the second-smallest x of our players (self included).
  double a = state_.self.pos.x, b = 1e9;
  for (const PlayerState& p : state_.teammates) {
    if (p.pos_count > max_count) continue;
    if (p.pos.x < a) {
      b = a;
      a = p.pos.x;
    } else if (p.pos.x < b) {
      b = p.pos.x;
    }
  }
  state_.our_defense_line_x = std::min(ball_x, b < 1e8 ? b : a);
}

const WorldState* PerceptionWorldModel::ground_truth() const {
  return truth_.has_fullstate() ? &truth_.state() : nullptr;
}

std::unique_ptr<WorldModel> MakePerceptionWorldModel() {
  return std::make_unique<PerceptionWorldModel>();
}

std::unique_ptr<WorldModel> MakePerceptionWorldModel(const PerceptionWorldModel::Options& options) {
  return std::make_unique<PerceptionWorldModel>(options);
}

}  // namespace ss2d
