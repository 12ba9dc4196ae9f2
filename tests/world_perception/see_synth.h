// SeeSynth: builds `see` messages the way rcssserver 19 does for a v18
// client (QuantizeObservation, default focus point), from a known global
// pose, for the perception tests. Source of the model: rcssserver
// src/visualsenderplayer.{h,cpp} (sendLine, calcQuantDist, calcVel,
// Rad2IDegRound); summarised in rcssserver.md §2 and §4.
#ifndef SS2D_TESTS_WORLD_PERCEPTION_SEE_SYNTH_H_
#define SS2D_TESTS_WORLD_PERCEPTION_SEE_SYNTH_H_

#include <cmath>
#include <string>
#include <vector>

#include "service/geom/angle.h"
#include "service/geom/vector2d.h"
#include "service/world/perception/landmarks.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d::testing {

inline constexpr double kEps = 1e-10;

inline double Quantize(double v, double q) { return std::rint(v / q) * q; }

// Reported distance: Quantize(exp(Quantize(ln(d + EPS), q)), 0.1).
inline double QuantDist(double d, double q) {
  return Quantize(std::exp(Quantize(std::log(d + kEps), q)), 0.1);
}
// With a v18 focus point at distance f from the object:
// Quantize(max(0, d - ((f - Q(f)) + (d - Q(d))) / 2), 0.1), Q(x) =
// exp(Quantize(ln(x + EPS), q)).
inline double QuantDistFocus(double d, double f, double q) {
  const double qd = std::exp(Quantize(std::log(d + kEps), q));
  const double qf = std::exp(Quantize(std::log(f + kEps), q));
  return Quantize(std::max(0.0, d - ((f - qf) + (d - qd)) / 2.0), 0.1);
}
inline double RoundDeg(double deg) { return std::rint(deg); }

struct Pose {
  Vector2D pos;  // global
  double body = 0.0;
  double neck = 0.0;
  Vector2D vel;
  double face() const { return NormalizeAngle(body + neck); }
};

struct Mover {
  Vector2D pos;
  Vector2D vel;
};

// DistChg / DirChg as the v18 quantizer computes them.
inline void RelVel(const Pose& self, const Mover& obj, double noisy_dist, double* dist_chg,
                   double* dir_chg) {
  const Vector2D rel = obj.pos - self.pos;
  const double d = rel.Length();
  const Vector2D v = obj.vel - self.vel;
  const Vector2D e = rel / d;
  const double dc = v.Dot(e);
  double ac = RadToDeg((v.y * e.x - v.x * e.y) / d);
  ac = ac == 0.0 ? 0.0 : Quantize(ac, 0.1);
  *dist_chg = noisy_dist * Quantize(dc / d, 0.02);
  *dir_chg = ac;
}

class SeeSynth {
 public:
  explicit SeeSynth(double view_angle = 120.0) : view_angle_(view_angle) {}

  brain::v1::See Make(const Pose& p, int time = 0) const {
    brain::v1::See see;
    see.set_time(time);
    const double face = p.face();
    for (const Landmark& l : AllLandmarks()) {
      const Vector2D rel = l.pos - p.pos;
      const double d = rel.Length();
      const double dir = AngleDiff(rel.Angle(), face);
      if (!(std::fabs(dir) < view_angle_ * 0.5)) continue;
      auto* m = see.add_markers();
      m->set_kind(l.name[0] == 'g' ? brain::v1::MARKER_KIND_GOAL : brain::v1::MARKER_KIND_FLAG);
      m->set_name(std::string(l.name));
      m->set_in_view(true);
      m->set_distance(QuantDist(d, 0.01));
      m->set_direction(RoundDeg(dir));
    }
    AddLines(p, &see);
    return see;
  }

  // Adds the ball if visible (in the cone, or within 3 m as "(B)"); its
  // distance quantized against `focus` (global) when given.
  bool AddBall(const Pose& p, const Mover& ball, brain::v1::See* see,
               const Vector2D* focus = nullptr) const {
    const Vector2D rel = ball.pos - p.pos;
    const double d = rel.Length();
    const double dir = AngleDiff(rel.Angle(), p.face());
    const bool in_view = std::fabs(dir) < view_angle_ * 0.5;
    if (!in_view && d > 3.0) return false;
    auto* b = see->mutable_ball();
    see->set_ball_seen(true);
    b->set_in_view(in_view);
    const double nd =
        focus != nullptr ? QuantDistFocus(d, ball.pos.Dist(*focus), 0.1) : QuantDist(d, 0.1);
    b->set_distance(nd);
    b->set_direction(RoundDeg(dir));
    if (in_view) {
      double dc = 0, ac = 0;
      RelVel(p, ball, nd, &dc, &ac);
      b->set_dist_change(dc);
      b->set_dir_change(ac);
    }
    return true;
  }

  // Adds a player (named when `with_unum`).
  void AddPlayer(const Pose& p, const Mover& who, const std::string& team, int unum, bool with_unum,
                 double body_global, brain::v1::See* see) const {
    const Vector2D rel = who.pos - p.pos;
    const double d = rel.Length();
    const double dir = AngleDiff(rel.Angle(), p.face());
    auto* pl = see->add_players();
    pl->set_in_view(true);
    pl->set_team(team);
    const double nd = QuantDist(d, 0.1);
    pl->set_distance(nd);
    pl->set_direction(RoundDeg(dir));
    if (with_unum) {
      pl->set_unum(unum);
      double dc = 0, ac = 0;
      RelVel(p, who, nd, &dc, &ac);
      pl->set_dist_change(dc);
      pl->set_dir_change(ac);
      pl->set_body_direction(RoundDeg(AngleDiff(body_global, p.face())));
      pl->set_head_direction(RoundDeg(AngleDiff(body_global, p.face())));
    }
  }

  bool InView(const Pose& p, const Vector2D& pos) const {
    return std::fabs(AngleDiff((pos - p.pos).Angle(), p.face())) < view_angle_ * 0.5;
  }

 private:
  // rcssserver VisualSenderPlayerV1::sendLines / sendLine.
  void AddLines(const Pose& p, brain::v1::See* see) const {
    const bool inside = std::fabs(p.pos.x) <= 52.5 && std::fabs(p.pos.y) <= 34.0;
    const int max_lines = inside ? 1 : 2;
    int count = 0;
    const char* names[4] = {"l", "r", "t", "b"};
    const double face = DegToRad(p.face());
    for (int i = 0; i < 4 && count < max_lines; ++i) {
      double normal = 0, p2l = 0, start = 0, stop = 0;
      bool vert = false;
      switch (i) {
        case 0:
          normal = p.pos.x < -52.5 ? 0.0 : kPi;
          p2l = -52.5 - p.pos.x, start = -34, stop = 34, vert = true;
          break;
        case 1:
          normal = p.pos.x > 52.5 ? kPi : 0.0;
          p2l = 52.5 - p.pos.x, start = -34, stop = 34, vert = true;
          break;
        case 2:
          normal = p.pos.y < -34 ? kPi * 0.5 : -kPi * 0.5;
          p2l = -34 - p.pos.y, start = -52.5, stop = 52.5;
          break;
        default:
          normal = p.pos.y > 34 ? -kPi * 0.5 : kPi * 0.5;
          p2l = 34 - p.pos.y, start = -52.5, stop = 52.5;
          break;
      }
      const double sight = DegToRad(NormalizeAngle(RadToDeg(normal - face)));
      if (std::fabs(sight) >= kPi * 0.5) continue;
      double inter = p2l * std::tan(sight);
      inter = vert ? p.pos.y - inter : inter + p.pos.x;
      if (inter < start || inter > stop) continue;
      auto* l = see->add_lines();
      l->set_name(names[i]);
      l->set_distance(QuantDist(std::fabs(p2l / std::cos(sight)), 0.01));
      const double dir = sight > 0 ? sight - kPi * 0.5 : sight + kPi * 0.5;
      l->set_direction(RoundDeg(RadToDeg(dir)));
      ++count;
    }
  }

  double view_angle_;
};

}  // namespace ss2d::testing

#endif  // SS2D_TESTS_WORLD_PERCEPTION_SEE_SYNTH_H_
