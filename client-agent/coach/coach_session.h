// CoachSession: the online coach's side of rcssserver's coach protocol
// (v18), without the socket: it takes each datagram the server sends and
// returns the commands to answer with.
//
// What it does:
//  - after "(init SIDE ok)" it turns the eye on, so the server sends
//    see_global and (think) every cycle, and answers every (think) with
//    (done) (in synch mode the server waits for an eye-on coach's done);
//  - once server_param, player_param and every player_type have arrived,
//    it computes our types with AssignPlayerTypes and, while the match is
//    before its first kick-off (time 0, not play_on), sends a
//    (change_player_type UNUM TYPE) for each player the server has not yet
//    confirmed ("(ok change_player_type UNUM TYPE)"), again every
//    `retry_cycles` thinks (a player not yet connected gets
//    "(warning no_such_player)");
//  - it tells our players the opponents' types: every see_global feeds an
//    OpponentTypeAnalyzer (the exact positions and velocities give each
//    player's decay), and after a (think) it says the estimate as
//    (say (freeform "ot ...")) (opponent_types_message.h) when it changed
//    or `say_refresh_cycles` passed, and the server takes freeform
//    messages (outside play_on, or in play_on's 20-cycle window every
//    600 cycles), at most `max_says` times;
//  - with `late_subs`, from late_sub_min_time on and outside play_on, it
//    replaces the field player who has spent the most stamina this half
//    (FatigueTracker, from see_global), once that is late_sub_spent_share
//    of what the half gives (stamina_capacity + stamina_max), by a fresh
//    player of the fastest type not on the field, one a cycle, up to
//    subs_max: a player whose capacity is empty recovers nothing for the
//    rest of the half, and a substitute starts with all of it (none when
//    the server sets no stamina_capacity);
//  - it is finished at the first (think) after the referee's time_over
//    (answered: the server waits for that (done) too).
// A message it cannot parse is counted and logged, never fatal.
// Not thread-safe: one per coach process.
#ifndef SS2D_CLIENT_AGENT_COACH_COACH_SESSION_H_
#define SS2D_CLIENT_AGENT_COACH_COACH_SESSION_H_

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "client-agent/coach/fatigue_tracker.h"
#include "service/behavior/team/player_type_assigner.h"
#include "service/world/opponent_type_analyzer.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d::agent {

class SexpNode;

struct CoachOptions {
  // Our team's name as the players use it (tells ours from theirs).
  std::string team;
  // Substitute our players before the kick-off.
  bool substitute = true;
  PlayerTypeAssignerOptions assigner;
  // Thinks between two rounds of pending substitutions.
  int retry_cycles = 5;
  // Tell our players the opponents' types.
  bool tell_opponent_types = true;
  OpponentTypeAnalyzerOptions analyzer;
  int say_refresh_cycles = 300;
  int max_says = 100;
  // rcssserver's freeform windows in play_on (freeform_wait_period,
  // freeform_send_period).
  int freeform_wait_period = 600;
  int freeform_send_period = 20;
  // Late substitutions of tired players (see above). On since session 27
  // (docs/TEAM.md: with stamina.use_empty_capacity, 3 goals against in
  // the last 500 cycles of a half in 20 matches, 24 in 30 without both).
  bool late_subs = true;
  int late_sub_min_time = 4500;
  double late_sub_spent_share = 0.75;
};

class CoachSession {
 public:
  explicit CoachSession(const CoachOptions& options = {}) : options_(options) {}

  // The init command to send first.
  static std::string InitCommand(std::string_view team);

  // One datagram from the server -> the commands to send, in order.
  std::vector<std::string> OnMessage(std::string_view datagram);

  bool initialized() const { return side_ != 0; }
  char side() const { return side_; }  // 'l', 'r' or 0 before the init reply
  bool finished() const { return finished_; }
  int time() const { return time_; }
  const std::string& play_mode() const { return play_mode_; }
  // The types it asked for (index unum; -1 = none), once computed.
  const std::array<int, 12>& planned_types() const { return planned_; }
  bool planned() const { return planned_ready_; }
  // Substitutions the server confirmed.
  int confirmed() const;
  int parse_errors() const { return parse_errors_; }
  // The opponents' types as analysed so far (index unum; -1 = unknown);
  // all -1 before the parameters arrived.
  std::array<int, 12> opponent_types() const;
  int says() const { return says_; }
  // Late substitutions sent (each at most once a player).
  int late_subs() const { return late_subs_sent_; }
  // The estimated stamina our player `unum` spent this half (0 before the
  // parameters arrived).
  double spent(int unum) const { return fatigue_ ? fatigue_->Spent(unum) : 0.0; }

 private:
  void OnParams(const brain::v1::ServerMessage& m);
  void PlanIfReady();
  void SendPending(std::vector<std::string>* out);
  void OnSeeGlobal(const SexpNode& message);
  void SayOpponentTypes(std::vector<std::string>* out);
  void SubstituteTired(std::vector<std::string>* out);
  bool CanSayFreeform() const;

  CoachOptions options_;
  char side_ = 0;
  bool finished_ = false;
  bool time_over_ = false;
  int time_ = 0;
  std::string play_mode_ = "before_kick_off";
  brain::v1::InitParams params_;
  bool have_server_param_ = false;
  bool have_player_param_ = false;
  std::array<int, 12> planned_{};
  bool planned_ready_ = false;
  bool params_done_ = false;
  std::array<bool, 12> confirmed_{};
  int thinks_since_send_ = 1 << 20;
  int parse_errors_ = 0;
  std::unique_ptr<OpponentTypeAnalyzer> analyzer_;
  std::string last_said_;
  int last_say_time_ = -1;
  int says_ = 0;
  int play_on_start_ = 0;
  std::unique_ptr<FatigueTracker> fatigue_;
  std::vector<PlayerType> types_;
  double half_stamina_ = 0.0;  // stamina_capacity + stamina_max
  int subs_max_ = 3;
  int late_subs_sent_ = 0;
  int last_late_sub_time_ = -1;
  std::array<bool, 12> late_subbed_{};
  std::array<int, 12> on_field_types_{};
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_COACH_COACH_SESSION_H_
