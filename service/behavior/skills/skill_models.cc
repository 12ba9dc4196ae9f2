#include "service/behavior/skills/skill_models.h"

namespace ss2d {
namespace {

std::vector<PlayerType> TypesOf(const MatchParams& params) {
  std::vector<PlayerType> types = params.types;
  if (types.empty()) types.push_back(PlayerType{}.Derive(params.server));
  return types;
}

}  // namespace

SkillModels::SkillModels(const MatchParams& params, const SkillModelOptions& options)
    : params_(params),
      ball_(params.server),
      intercept_(params, options.intercept),
      types_(TypesOf(params)) {
  bodies_.reserve(types_.size());
  planners_.reserve(types_.size());
  for (const PlayerType& t : types_) {
    bodies_.emplace_back(params.server, t);
    planners_.emplace_back(params.server, t, options.kick_planner);
  }
}

size_t SkillModels::Index(int type_id) const {
  if (type_id >= 0 && static_cast<size_t>(type_id) < types_.size()) {
    return static_cast<size_t>(type_id);
  }
  return 0;
}

bool SkillModels::SameMatch(const MatchParams& params) const {
  if (params.types.size() != params_.types.size()) return false;
  const ServerParam& a = params.server;
  const ServerParam& b = params_.server;
  if (a.ball_decay != b.ball_decay || a.ball_speed_max != b.ball_speed_max ||
      a.kickable_margin != b.kickable_margin || a.stamina_max != b.stamina_max) {
    return false;
  }
  for (size_t i = 0; i < params.types.size(); ++i) {
    const PlayerType& x = params.types[i];
    const PlayerType& y = params_.types[i];
    if (x.player_decay != y.player_decay || x.kickable_margin != y.kickable_margin ||
        x.dash_power_rate != y.dash_power_rate || x.inertia_moment != y.inertia_moment) {
      return false;
    }
  }
  return true;
}

}  // namespace ss2d
