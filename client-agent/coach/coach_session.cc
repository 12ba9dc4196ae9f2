#include "client-agent/coach/coach_session.h"

#include "absl/strings/str_cat.h"
#include "client-agent/protocol/server_message_parser.h"
#include "client-agent/protocol/sexp.h"
#include "client-agent/runtime/log.h"
#include "service/world/opponent_types_message.h"
#include "service/world/param_convert.h"

namespace ss2d::agent {
namespace {

// The atom or string at `i` of a list, or empty.
std::string_view TextAt(SexpNode list, size_t i) {
  if (!list.is_list() || i >= list.size()) return {};
  return list[i].text();
}

}  // namespace

std::string CoachSession::InitCommand(std::string_view team) {
  return absl::StrCat("(init ", std::string(team), " (version 18))");
}

int CoachSession::confirmed() const {
  int n = 0;
  for (bool c : confirmed_) n += c ? 1 : 0;
  return n;
}

std::vector<std::string> CoachSession::OnMessage(std::string_view datagram) {
  std::vector<std::string> out;
  absl::StatusOr<SexpTree> tree = SexpTree::Parse(datagram);
  if (!tree.ok() || tree->root().size() != 1 || !tree->root()[0].is_list() ||
      tree->root()[0].size() == 0) {
    ++parse_errors_;
    Log(LogLevel::kWarning,
        absl::StrCat("skipped a malformed message: ",
                     tree.ok() ? "not one list" : std::string(tree.status().message())));
    return out;
  }
  const SexpNode message = tree->root()[0];
  const std::string_view head = message[0].text();

  if (head == "init") {
    // (init SIDE ok)
    const std::string_view side = TextAt(message, 1);
    if (side == "l" || side == "r") {
      side_ = side[0];
      out.push_back("(eye on)");
    } else {
      ++parse_errors_;
      Log(LogLevel::kWarning,
          absl::StrCat("unexpected init reply: ", std::string(message.source())));
    }
    return out;
  }
  if (head == "see_global") {
    int t = 0;
    if (ParseInt(TextAt(message, 1), &t)) time_ = t;
    OnSeeGlobal(message);
    return out;
  }
  if (head == "hear") {
    // (hear TIME referee PLAYMODE) or a message from a coach.
    int t = 0;
    if (ParseInt(TextAt(message, 1), &t)) time_ = t;
    if (TextAt(message, 2) == "referee") {
      const std::string_view mode = TextAt(message, 3);
      // The server still waits for the (done) of the last cycle's think.
      if (mode == "time_over") time_over_ = true;
      // Play modes, not events (goal_l_1, yellow_card_r_5, ...).
      if (!mode.empty() && mode.find("goal_") != 0 && mode.find("card_") == std::string::npos &&
          mode.find("foul_") != 0) {
        if (mode == "play_on" && play_mode_ != "play_on") play_on_start_ = time_;
        play_mode_ = std::string(mode);
      }
    }
    return out;
  }
  if (head == "think") {
    if (planned_ready_) {
      ++thinks_since_send_;
      SendPending(&out);
    }
    SubstituteTired(&out);
    SayOpponentTypes(&out);
    out.push_back("(done)");
    if (time_over_) finished_ = true;
    return out;
  }
  if (head == "ok" && TextAt(message, 1) == "change_player_type") {
    int unum = 0;
    if (ParseInt(TextAt(message, 2), &unum) && unum >= 1 && unum <= 11)
      confirmed_[static_cast<size_t>(unum)] = true;
    return out;
  }
  if (head == "warning" || head == "error") {
    // no_such_player: that player has not connected yet; it is asked again.
    const bool expected = TextAt(message, 1) == "no_such_player";
    if (TextAt(message, 1) == "no_subs_left") late_subs_sent_ = subs_max_;
    Log(expected ? LogLevel::kDebug : LogLevel::kWarning,
        absl::StrCat("server: ", std::string(message.source())));
    return out;
  }
  if (head == "server_param" || head == "player_param" || head == "player_type") {
    absl::StatusOr<brain::v1::ServerMessage> m = ParseServerMessage(datagram);
    if (!m.ok()) {
      ++parse_errors_;
      Log(LogLevel::kWarning,
          absl::StrCat("skipped ", std::string(head), ": ", m.status().message()));
      return out;
    }
    OnParams(*m);
    return out;
  }
  if (head == "change_player_type") {
    // (change_player_type UNUM): an opponent was substituted (ours carry
    // their type).
    int unum = 0;
    if (message.size() == 2 && ParseInt(TextAt(message, 1), &unum) && analyzer_)
      analyzer_->Forget(unum);
    return out;
  }
  // ok look, ok say, clang, ...: nothing to do.
  return out;
}

void CoachSession::OnSeeGlobal(const SexpNode& message) {
  if (!analyzer_) return;
  const bool moved_by_rules = play_mode_ != "play_on";
  const bool track_ours = fatigue_ != nullptr;
  // ((p "TEAM" UNUM [goalie]) X Y VX VY BODY NECK [POINT] [t|k|f] [r|y])
  for (size_t i = 2; i < message.size(); ++i) {
    const SexpNode object = message[i];
    if (!object.is_list() || object.size() < 5 || !object[0].is_list()) continue;
    const SexpNode name = object[0];
    if (name.size() < 3 || !name[0].IsAtom("p") || !name[1].is_string()) continue;
    const bool ours = name[1].text() == options_.team;
    if (ours && !track_ours) continue;
    int unum = 0;
    double v[4];
    bool ok = ParseInt(name[2].text(), &unum);
    for (size_t k = 0; k < 4 && ok; ++k) ok = ParseFiniteDouble(object[k + 1].text(), &v[k]);
    if (!ok) continue;
    if (ours) {
      fatigue_->Observe(time_, unum, Vector2D(v[2], v[3]), moved_by_rules);
      continue;
    }
    analyzer_->Observe(time_, unum, Vector2D(v[0], v[1]), Vector2D(v[2], v[3]), moved_by_rules);
  }
}

std::array<int, 12> CoachSession::opponent_types() const {
  if (analyzer_) return analyzer_->Types();
  std::array<int, 12> none;
  none.fill(-1);
  return none;
}

bool CoachSession::CanSayFreeform() const {
  if (play_mode_ != "play_on") return true;
  const int period = time_ - play_on_start_;
  if (period <= options_.freeform_wait_period) return false;
  return period % options_.freeform_wait_period < options_.freeform_send_period;
}

void CoachSession::SayOpponentTypes(std::vector<std::string>* out) {
  if (!analyzer_ || !options_.tell_opponent_types || says_ >= options_.max_says) return;
  if (time_ <= 0 || play_mode_ == "time_over" || !CanSayFreeform()) return;
  const std::array<int, 12> types = analyzer_->Types();
  bool any = false;
  for (int unum = 1; unum <= 11; ++unum) any = any || types[static_cast<size_t>(unum)] >= 0;
  if (!any) return;
  const std::string text = EncodeOpponentTypes(types);
  if (text == last_said_ && time_ - last_say_time_ < options_.say_refresh_cycles) return;
  out->push_back(absl::StrCat("(say (freeform \"", text, "\"))"));
  last_said_ = text;
  last_say_time_ = time_;
  ++says_;
  Log(LogLevel::kInfo, absl::StrCat("said at ", time_, ": ", text));
}

void CoachSession::OnParams(const brain::v1::ServerMessage& m) {
  if (m.has_server_param()) {
    *params_.mutable_server_param() = m.server_param();
    have_server_param_ = true;
  } else if (m.has_player_param()) {
    *params_.mutable_player_param() = m.player_param();
    have_player_param_ = true;
  } else if (m.has_player_type()) {
    *params_.add_player_types() = m.player_type();
  }
  PlanIfReady();
}

void CoachSession::PlanIfReady() {
  if (params_done_ || !have_server_param_ || !have_player_param_) return;
  const brain::v1::PlayerParam& pp = params_.player_param();
  const int n = pp.has_player_types() ? static_cast<int>(pp.player_types()) : 0;
  if (n <= 0 || params_.player_types_size() < n) return;
  params_done_ = true;
  planned_.fill(-1);
  absl::StatusOr<MatchParams> match = MatchParamsFromProto(params_);
  if (!match.ok()) {
    Log(LogLevel::kWarning, absl::StrCat("no substitutions and no opponent types: bad parameters: ",
                                         match.status().message()));
    planned_ready_ = true;
    return;
  }
  analyzer_ = std::make_unique<OpponentTypeAnalyzer>(match->types, options_.analyzer);
  if (!options_.substitute) return;
  PlayerTypeAssignerOptions assigner = options_.assigner;
  if (pp.has_pt_max()) assigner.pt_max = static_cast<int>(pp.pt_max());
  planned_ = AssignPlayerTypes(match->types, assigner);
  planned_ready_ = true;
  // Without a stamina_capacity (< 0) nothing runs out: no late substitutions.
  if (options_.late_subs && match->server.stamina_capacity >= 0.0) {
    types_ = match->types;
    fatigue_ = std::make_unique<FatigueTracker>(match->types, match->server);
    half_stamina_ = match->server.stamina_capacity + match->server.stamina_max;
    if (pp.has_subs_max()) subs_max_ = static_cast<int>(pp.subs_max());
    for (int unum = 1; unum <= 11; ++unum) {
      const int type = std::max(0, planned_[static_cast<size_t>(unum)]);
      on_field_types_[static_cast<size_t>(unum)] = type;
      fatigue_->StartPlayer(unum, type);
    }
  }
  std::string plan;
  for (int unum = 1; unum <= 11; ++unum) absl::StrAppend(&plan, " ", unum, ":", planned_[unum]);
  Log(LogLevel::kInfo, absl::StrCat("player types planned:", plan));
}

void CoachSession::SubstituteTired(std::vector<std::string>* out) {
  if (!fatigue_ || !options_.late_subs || late_subs_sent_ >= subs_max_) return;
  if (time_ < options_.late_sub_min_time || time_ == last_late_sub_time_) return;
  if (play_mode_ == "play_on" || play_mode_ == "time_over" || play_mode_ == "before_kick_off" ||
      play_mode_.find("penalty") != std::string::npos) {
    return;
  }
  // The most tired field player not yet replaced.
  int tired = 0;
  for (int unum = 2; unum <= 11; ++unum) {
    if (late_subbed_[static_cast<size_t>(unum)]) continue;
    if (tired == 0 || fatigue_->Spent(unum) > fatigue_->Spent(tired)) tired = unum;
  }
  if (tired == 0 || fatigue_->Spent(tired) < options_.late_sub_spent_share * half_stamina_) return;
  // The fastest type nobody of ours plays (pt_max 1: one of each on the
  // field; a type used before is refused by the server, so it is not
  // taken again either).
  int best = -1;
  for (size_t id = 1; id < types_.size(); ++id) {
    bool used = false;
    for (size_t unum = 1; unum <= 11; ++unum) {
      used = used || on_field_types_[unum] == static_cast<int>(id) ||
             planned_[unum] == static_cast<int>(id);
    }
    if (used) continue;
    if (best < 0 || types_[id].real_speed_max > types_[static_cast<size_t>(best)].real_speed_max) {
      best = static_cast<int>(id);
    }
  }
  if (best < 0) return;
  out->push_back(absl::StrCat("(change_player_type ", tired, " ", best, ")"));
  Log(LogLevel::kInfo, absl::StrCat("late substitution at ", time_, ": ", tired, " (spent ",
                                    static_cast<int>(fatigue_->Spent(tired)), ") -> type ", best));
  on_field_types_[static_cast<size_t>(tired)] = best;
  late_subbed_[static_cast<size_t>(tired)] = true;
  fatigue_->StartPlayer(tired, best);
  last_late_sub_time_ = time_;
  ++late_subs_sent_;
}

void CoachSession::SendPending(std::vector<std::string>* out) {
  // Substitutions are free before the first kick-off only (after it they
  // count against subs_max and are refused in play_on).
  if (time_ > 0 || play_mode_ != "before_kick_off") return;
  if (thinks_since_send_ < options_.retry_cycles) return;
  thinks_since_send_ = 0;
  for (int unum = 1; unum <= 11; ++unum) {
    const int type = planned_[static_cast<size_t>(unum)];
    if (type < 0 || confirmed_[static_cast<size_t>(unum)]) continue;
    out->push_back(absl::StrCat("(change_player_type ", unum, " ", type, ")"));
  }
}

}  // namespace ss2d::agent
