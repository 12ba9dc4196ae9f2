// BaselineStrategy ("baseline"): the first strategy that plays a match.
//
// Rules, in order:
//  - time over: stand (turn 0).
//  - before kick-off and after a goal: `move` to the kick-off formation,
//    then face the ball.
//  - the goalie catches a catchable ball inside our penalty area in
//    play_on, kicks it long up-field after a catch (or when it can kick in
//    our set play), fetches a ball in the penalty area it reaches first,
//    and otherwise stands between ball and goal centre.
//  - a field player with the ball kickable: in play_on it shoots within
//    `shoot_dist` of the goal and otherwise kicks it forward toward the
//    goal; in our set play it passes to the most advanced teammate in range
//    (and then keeps off the ball for a while, so as not to commit a
//    free_kick_fault).
//  - in play_on the player of ours that reaches the ball first chases it;
//    in our set play the nearest goes to the ball; everyone else goes to
//    the formation home (outside 9.15 m of the ball in their set play).
// Every decision carries a body command valid in the play mode (move only
// where allowed, kick only with a kickable ball where kicks count, catch
// only for the goalie in play_on). One instance per player; keeps a little
// memory (last catch, last set-play kick).
#ifndef SS2D_SERVICE_BEHAVIOR_BASELINE_STRATEGY_H_
#define SS2D_SERVICE_BEHAVIOR_BASELINE_STRATEGY_H_

#include <memory>
#include <string>

#include "service/behavior/basic_skills.h"
#include "service/behavior/formation.h"
#include "service/behavior/strategy.h"

namespace ss2d {

struct BaselineOptions {
  FormationOptions formation;
  // Chasing the ball: full power, tight arrival.
  GoToOptions chase{/*dist_thr=*/0.3, /*angle_thr=*/15.0, /*dash_power=*/100.0,
                    /*min_stamina_share=*/0.3};
  // Going to the formation home: saves stamina.
  GoToOptions position{/*dist_thr=*/1.5, /*angle_thr=*/20.0, /*dash_power=*/70.0,
                       /*min_stamina_share=*/0.5};
  // Moves before kick-off: re-move when further than this from the spot.
  double move_tolerance = 0.5;  // metres

  // Shooting: within this distance of the goal centre, aim this far inside
  // the post farther from their goalie, at full speed.
  double shoot_dist = 20.0;
  double shoot_post_inset = 1.0;
  // Forward kick in play: toward a point this far ahead, at this speed.
  double advance_ahead = 10.0;
  double advance_speed = 1.2;  // m/cycle right after the kick
  // Set-play passes: to a teammate within [min, max] metres, arriving with
  // `pass_end_speed`.
  double pass_min_dist = 4.0;
  double pass_max_dist = 30.0;
  double pass_end_speed = 0.8;
  // After taking a set play, keep off the ball (the server calls a
  // free_kick_fault on a second touch) until another player touches it or
  // play restarts, for at most this many cycles.
  int set_play_cooldown_cycles = 100;

  // Intercept estimate: look ahead at most this many cycles; add this many
  // cycles when the body must turn more than `turn_angle` first.
  int intercept_max_cycles = 50;
  int intercept_turn_cycles = 1;
  double intercept_turn_angle = 30.0;

  // Goalie: guard spot this far from the goal centre toward the ball; a
  // long clearance toward (clear_x, +-clear_y); catch (aimed straight at
  // the ball) only where the success probability is at least this. It is 1
  // within l_min = l*(2 - stretch) and falls to 0 at l_max = l*stretch.
  double goalie_guard_dist = 3.0;
  double goalie_clear_x = 10.0;
  double goalie_clear_y = 20.0;
  double min_catch_probability = 0.5;

  // Their set play: stay this far from the ball.
  double set_play_clear_dist = 9.65;
};

class BaselineStrategy : public Strategy {
 public:
  explicit BaselineStrategy(BaselineOptions options = {});

  std::string name() const override { return "baseline"; }
  PlayerCommands Decide(const WorldState& world, const MatchParams& params,
                        const DecisionBudget& budget, DecisionStats* stats) override;

  const BaselineOptions& options() const { return options_; }

 private:
  BodyCmd DecideBody(const WorldState& w, const MatchParams& mp);
  BodyCmd GoalieBody(const WorldState& w, const MatchParams& mp);
  BodyCmd KickBody(const WorldState& w, const MatchParams& mp);
  BodyCmd ChaseBall(const WorldState& w, const MatchParams& mp);
  BodyCmd GoHome(const WorldState& w, const MatchParams& mp);
  // Cycles `self`/a teammate needs to reach the ball (simple estimate).
  int InterceptCycles(const Vector2D& pos, double body, bool body_known, const PlayerType& type,
                      const WorldState& w, const ServerParam& sp) const;
  // True when no field teammate (the goalie counts when `with_goalie`)
  // reaches the ball sooner than self.
  bool SelfIsFastest(const WorldState& w, const MatchParams& mp, bool with_goalie) const;
  // True when no teammate is nearer the ball than self.
  bool SelfIsNearest(const WorldState& w, bool with_goalie) const;
  bool OurKickOff(const WorldState& w, const ServerParam& sp) const;
  bool CooldownActive(const WorldState& w);

  BaselineOptions options_;
  Formation formation_;
  int last_catch_cycle_ = -1000;
  // The cycle and mode of our last set-play kick (-1: none pending).
  int last_set_play_kick_cycle_ = -1;
  PlayMode set_play_mode_;
};

std::unique_ptr<Strategy> MakeBaselineStrategy();

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_BASELINE_STRATEGY_H_
