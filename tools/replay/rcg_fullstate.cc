#include "tools/replay/rcg_fullstate.h"

namespace ss2d::replay {

namespace pb = ::ss2d::brain::v1;

pb::FullState FullStateFromShow(const rcg::Show& show) {
  pb::FullState fs;
  fs.set_time(show.cycle);
  fs.set_play_mode(show.play_mode);
  pb::FullStateBall* ball = fs.mutable_ball();
  ball->set_x(show.ball.x);
  ball->set_y(show.ball.y);
  ball->set_vx(show.ball.vx);
  ball->set_vy(show.ball.vy);
  for (const rcg::Player& p : show.players) {
    if (!p.on_field()) continue;
    pb::FullStatePlayer* fp = fs.add_players();
    fp->set_side(p.side == 'l' ? pb::SIDE_LEFT : pb::SIDE_RIGHT);
    fp->set_unum(p.unum);
    fp->set_goalie(p.goalie());
    fp->set_type(p.type);
    fp->set_x(p.x);
    fp->set_y(p.y);
    fp->set_vx(p.vx);
    fp->set_vy(p.vy);
    fp->set_body(p.body);
    fp->set_neck(p.neck);
    fp->set_stamina(p.stamina);
    fp->set_effort(p.effort);
    fp->set_recovery(p.recovery);
    fp->set_stamina_capacity(p.capacity);
    fp->set_tackling((p.state & rcg::kStateTackle) != 0);
    fp->set_kicking((p.state & rcg::kStateKick) != 0);
    fp->set_foul_charged((p.state & rcg::kStateFoulCharged) != 0);
  }
  return fs;
}

}  // namespace ss2d::replay
