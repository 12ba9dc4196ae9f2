#include "service/world/perception/player_tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "service/geom/angle.h"

namespace ss2d {
namespace {

constexpr size_t kCapacity = 32;

std::string_view Unquote(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

}  // namespace

void PlayerTracker::Reset(std::string_view our_team, int our_unum) {
  our_team_ = std::string(our_team);
  our_unum_ = our_unum;
  for (int t = 0; t < 2; ++t) {
    tracks_[t].clear();
    tracks_[t].reserve(kCapacity);
    matched_[t].clear();
    matched_[t].reserve(kCapacity);
    roles_[t].Reset();
    motion_[t].Reset();
    anchors_[t] = {};
  }
  ball_known_ = {};
  ball_head_ = 0;
}

void PlayerTracker::Predict(const ServerParam& sp, bool moving, const Vector2D* role_ball) {
  const bool pull = moving && role_ball != nullptr && options_.role_pull > 0.0;
  player_decay_ = sp.player_decay;
  if (options_.learned_motion) {
    ball_head_ = (ball_head_ + 1) % kBallHistory;
    ball_known_[static_cast<size_t>(ball_head_)] = role_ball != nullptr;
    if (role_ball != nullptr) ball_history_[static_cast<size_t>(ball_head_)] = *role_ball;
    for (auto& team : anchors_) {
      for (Anchor& a : team) {
        if (a.valid && ++a.age > options_.learned_motion_max) a.valid = false;
      }
    }
  }
  for (int t = 0; t < 2; ++t) {
    for (PlayerState& p : tracks_[t]) {
      if (moving && role_ball != nullptr && options_.learned_motion &&
          PredictByMotion(t, p, *role_ball)) {
        // placed by the fit
      } else if (!moving) {
        p.vel = Vector2D();
      } else if (p.vel_count < options_.sustain_vel_cycles && sp.player_decay > 0.0) {
        // A player dashing on at a steady speed: the seen velocity is the
        // decayed one, vel = (vel + accel) * decay, so each step moves
        // vel / decay and the velocity stays.
        p.pos += p.vel / sp.player_decay;
      } else {
        p.pos += p.vel;
        p.vel *= sp.player_decay;
      }
      if (pull && p.unum > 0 && p.pos_count >= options_.role_pull_after) {
        if (std::optional<Vector2D> role = roles_[t].Predict(p.unum, *role_ball)) {
          Vector2D step = (*role - p.pos) * options_.role_pull;
          const double len = step.Length();
          if (len > options_.role_pull_max_step) step *= options_.role_pull_max_step / len;
          p.pos += step;
        }
      }
      if (p.pos_count < 1000) ++p.pos_count;
      if (p.vel_count < 1000) ++p.vel_count;
      if (p.body_count < 1000) ++p.body_count;
    }
  }
}

bool PlayerTracker::PredictByMotion(int team, PlayerState& p, const Vector2D& ball) {
  if (p.unum < 1 || p.unum > 11) return false;
  const Anchor& a = anchors_[team][static_cast<size_t>(p.unum)];
  // The anchor is this track's last sighting when its age is the track's
  // count after this step.
  if (!a.valid || a.age != p.pos_count + 1 || a.age < options_.learned_motion_after) return false;
  const std::optional<Vector2D> pos = motion_[team].Predict(p.unum, a.sighting, ball, a.age);
  if (!pos) return false;
  p.vel = (*pos - p.pos) * player_decay_;
  p.pos = *pos;
  return true;
}

void PlayerTracker::LearnMotion(const Vector2D* ball) {
  for (int t = 0; t < 2; ++t) {
    for (const PlayerState& p : tracks_[t]) {
      if (p.pos_count != 0 || p.unum < 1 || p.unum > 11) continue;
      Anchor& a = anchors_[t][static_cast<size_t>(p.unum)];
      if (ball == nullptr) {
        a.valid = false;
        continue;
      }
      if (a.valid && a.age >= 2) motion_[t].Add(p.unum, a.sighting, *ball, a.age, p.pos);
      a.valid = true;
      a.age = 0;
      a.sighting.pos = p.pos;
      a.sighting.vel = p.vel_count == 0 ? p.vel : Vector2D();
      a.sighting.ball = *ball;
    }
  }
}

void PlayerTracker::LearnRoles(const Vector2D& ball) {
  for (int t = 0; t < 2; ++t) {
    for (const PlayerState& p : tracks_[t]) {
      if (p.pos_count == 0 && p.unum > 0) roles_[t].Add(p.unum, ball, p.pos);
    }
  }
}

int PlayerTracker::Nearest(int team, const Vector2D& pos, double dist, bool only_anonymous) const {
  int best = -1;
  double best_d = 0.0;
  const auto& tracks = tracks_[team];
  for (size_t i = 0; i < tracks.size(); ++i) {
    if (matched_[team][i]) continue;
    const PlayerState& t = tracks[i];
    if (only_anonymous && t.unum != 0) continue;
    const double gate = options_.gate_base +
                        options_.gate_per_count * std::min(t.pos_count, options_.gate_count_cap) +
                        options_.gate_dist_rate * dist;
    const double d = t.pos.Dist(pos);
    if (d > gate) continue;
    if (best < 0 || d < best_d) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

void PlayerTracker::Apply(PlayerState& track, const brain::v1::SeenPlayer& p, const Vector2D& pos,
                          double face, const Vector2D& self_vel, bool ours) {
  const double abs_dir = face + p.direction();
  track.ours = ours;
  track.pos = pos;
  track.pos_count = 0;
  if (p.unum() > 0) track.unum = p.unum();
  if (p.goalie()) track.goalie = true;
  if (p.has_dist_change() && p.has_dir_change()) {
    const Vector2D e = Vector2D::Polar(1.0, abs_dir);
    const Vector2D e_perp(-e.y, e.x);
    track.vel = self_vel + e * p.dist_change() + e_perp * (DegToRad(p.dir_change()) * p.distance());
    track.vel_count = 0;
  }
  if (p.has_body_direction()) {
    track.body = NormalizeAngle(face + p.body_direction());
    track.body_count = 0;
    if (p.has_head_direction()) track.neck = AngleDiff(p.head_direction(), p.body_direction());
  }
  track.tackling = p.tackling();
  track.kicking = p.kicking();
}

void PlayerTracker::OnHeardOpponent(int unum, const Vector2D& pos, int age) {
  OnHeard(1, unum, pos, age);
}

void PlayerTracker::OnHeardTeammate(int unum, const Vector2D& pos, int age) {
  if (unum == our_unum_) return;
  OnHeard(0, unum, pos, age);
}

void PlayerTracker::OnHeard(int team, int unum, const Vector2D& pos, int age) {
  if (unum < 1 || unum > 11) return;
  std::vector<PlayerState>& tracks = tracks_[team];
  matched_[team].assign(tracks.size(), 0);  // Nearest skips matched tracks: none here
  int idx = -1;
  for (size_t i = 0; i < tracks.size(); ++i) {
    if (tracks[i].unum == unum) idx = static_cast<int>(i);
  }
  if (idx < 0) idx = Nearest(team, pos, 0.0, /*only_anonymous=*/true);
  if (idx < 0) {
    if (tracks.size() >= (team == 0 ? 10u : 11u)) return;
    tracks.emplace_back();
    idx = static_cast<int>(tracks.size()) - 1;
  } else if (tracks[static_cast<size_t>(idx)].pos_count <= age) {
    return;  // what we have is as fresh
  }
  PlayerState& t = tracks[static_cast<size_t>(idx)];
  t.ours = team == 0;
  t.unum = unum;
  if (options_.learned_motion) {
    // The report is the anchor of the fit's runs from now on, with the ball
    // where it was `age` steps ago.
    Anchor& a = anchors_[team][static_cast<size_t>(unum)];
    const size_t at =
        static_cast<size_t>(((ball_head_ - age) % kBallHistory + kBallHistory) % kBallHistory);
    a.valid = age >= 0 && age < kBallHistory && ball_known_[at];
    a.age = age;
    a.sighting.pos = pos;
    a.sighting.vel = Vector2D();
    a.sighting.ball = ball_history_[at];
  }
  if (options_.heard_motion && t.vel_count < options_.sustain_vel_cycles && player_decay_ > 0.0) {
    // Where the report's player has run on since, at his seen velocity (as
    // Predict moves him).
    const Vector2D now = pos + t.vel / player_decay_ * static_cast<double>(age);
    if (now.Dist(t.pos) <= options_.heard_motion_gate) {
      t.pos = now;
      t.pos_count = age;
      return;
    }
  }
  t.pos = pos;
  t.pos_count = age;
  t.vel = Vector2D();
  t.vel_count = 1000;
}

void PlayerTracker::NameByRoles(const Vector2D& ball) {
  constexpr double kFar = 1e9;
  for (int t = 0; t < 2; ++t) {
    auto& tracks = tracks_[t];
    std::array<bool, 12> tracked{};
    for (const PlayerState& o : tracks) {
      if (o.unum >= 1 && o.unum <= 11) tracked[static_cast<size_t>(o.unum)] = true;
    }
    if (t == 0) tracked[static_cast<size_t>(our_unum_)] = true;
    for (PlayerState& tr : tracks) {
      if (tr.unum != 0 || tr.pos_count != 0) continue;
      int best = 0;
      double best_d = kFar, second_d = kFar;
      for (int unum = 1; unum <= 11; ++unum) {
        if (tracked[static_cast<size_t>(unum)]) continue;
        const std::optional<Vector2D> role = roles_[t].Predict(unum, ball);
        if (!role) continue;
        const double d = role->Dist(tr.pos);
        if (d < best_d) {
          second_d = best_d;
          best_d = d;
          best = unum;
        } else if (d < second_d) {
          second_d = d;
        }
      }
      if (best > 0 && best_d <= options_.role_name_gate &&
          second_d >= best_d + options_.role_name_margin) {
        tr.unum = best;
        tracked[static_cast<size_t>(best)] = true;
      }
    }
  }
}

void PlayerTracker::FillFromRoles(int team, const Vector2D& ball,
                                  std::vector<PlayerState>& players) const {
  if (options_.role_fill_count <= 0) return;
  const size_t max_players = team == 0 ? 10 : 11;
  std::array<bool, 12> tracked{};
  for (const PlayerState& p : tracks_[team]) {
    if (p.unum >= 1 && p.unum <= 11) tracked[static_cast<size_t>(p.unum)] = true;
  }
  if (team == 0 && our_unum_ >= 1 && our_unum_ <= 11) {
    tracked[static_cast<size_t>(our_unum_)] = true;
  }
  size_t count = tracks_[team].size();
  for (int unum = 1; unum <= 11 && count < max_players; ++unum) {
    if (tracked[static_cast<size_t>(unum)]) continue;
    const std::optional<Vector2D> role = roles_[team].Predict(unum, ball);
    if (!role) continue;
    bool stood_for = false;
    for (const PlayerState& p : tracks_[team]) {
      if (p.unum == 0 && p.pos.Dist(*role) < options_.role_fill_gate) stood_for = true;
    }
    if (stood_for) continue;
    PlayerState ghost;
    ghost.unum = unum;
    ghost.ours = team == 0;
    ghost.pos = *role;
    ghost.pos_count = options_.role_fill_count;
    players.push_back(ghost);
    ++count;
  }
}

void PlayerTracker::OnSee(const brain::v1::See& see, const Vector2D& self_pos, double face,
                          const Vector2D& self_vel, double view_angle, const ServerParam& sp,
                          const Vector2D* role_ball) {
  for (int t = 0; t < 2; ++t) matched_[t].assign(tracks_[t].size(), 0);

  auto team_of = [&](const brain::v1::SeenPlayer& p) -> int {
    if (p.team().empty()) return -1;
    return Unquote(p.team()) == our_team_ ? 0 : 1;
  };
  auto add = [&](int team, const brain::v1::SeenPlayer& p, const Vector2D& pos) {
    PlayerState s;
    Apply(s, p, pos, face, self_vel, team == 0);
    tracks_[team].push_back(s);
    matched_[team].push_back(1);
  };

  // Pass 1: named players.
  for (const brain::v1::SeenPlayer& p : see.players()) {
    const int team = team_of(p);
    if (team < 0 || p.unum() <= 0) continue;
    if (team == 0 && p.unum() == our_unum_) continue;
    const Vector2D pos = self_pos + Vector2D::Polar(p.distance(), face + p.direction());
    int idx = -1;
    for (size_t i = 0; i < tracks_[team].size(); ++i) {
      if (tracks_[team][i].unum == p.unum()) idx = static_cast<int>(i);
    }
    if (idx < 0) idx = Nearest(team, pos, p.distance(), /*only_anonymous=*/true);
    if (idx < 0) {
      add(team, p, pos);
    } else {
      Apply(tracks_[team][static_cast<size_t>(idx)], p, pos, face, self_vel, team == 0);
      matched_[team][static_cast<size_t>(idx)] = 1;
    }
  }
  // Pass 2: unnamed players of a known team; pass 3: unknown team.
  for (int pass = 2; pass <= 3; ++pass) {
    for (const brain::v1::SeenPlayer& p : see.players()) {
      const int team = team_of(p);
      if (p.unum() > 0 && team >= 0) continue;
      if ((pass == 2) != (team >= 0)) continue;
      const Vector2D pos = self_pos + Vector2D::Polar(p.distance(), face + p.direction());
      if (pass == 2) {
        const int idx = Nearest(team, pos, p.distance(), false);
        if (idx < 0) {
          add(team, p, pos);
        } else {
          Apply(tracks_[team][static_cast<size_t>(idx)], p, pos, face, self_vel, team == 0);
          matched_[team][static_cast<size_t>(idx)] = 1;
        }
      } else {
        const int i0 = Nearest(0, pos, p.distance(), false);
        const int i1 = Nearest(1, pos, p.distance(), false);
        int team_best = -1, idx = -1;
        if (i0 >= 0) {
          team_best = 0;
          idx = i0;
        }
        if (i1 >= 0 && (idx < 0 || tracks_[1][static_cast<size_t>(i1)].pos.Dist(pos) <
                                       tracks_[0][static_cast<size_t>(i0)].pos.Dist(pos))) {
          team_best = 1;
          idx = i1;
        }
        if (idx < 0) continue;
        PlayerState& tr = tracks_[team_best][static_cast<size_t>(idx)];
        tr.pos = pos;
        tr.pos_count = 0;
        matched_[team_best][static_cast<size_t>(idx)] = 1;
      }
    }
  }

  if (role_ball != nullptr && options_.role_name_gate > 0.0) NameByRoles(*role_ball);
  if (options_.learned_motion) LearnMotion(role_ball);

  // Drop stale tracks and tracks the see should have shown.
  const double half_view = view_angle * 0.5;
  for (int t = 0; t < 2; ++t) {
    auto& tracks = tracks_[t];
    size_t out = 0;
    for (size_t i = 0; i < tracks.size(); ++i) {
      const PlayerState& tr = tracks[i];
      bool keep = true;
      if (!matched_[t][i]) {
        const int max_count = tr.unum > 0 ? options_.max_count_named : options_.max_count_anonymous;
        const double uncertainty =
            options_.gate_per_count * std::min(tr.pos_count, options_.gate_count_cap) * 0.5;
        const Vector2D rel = tr.pos - self_pos;
        const double dist = rel.Length();
        if (tr.pos_count > max_count) {
          keep = false;
        } else if (dist + uncertainty < sp.visible_distance - 0.5) {
          keep = false;  // within visible_distance everyone is reported
        } else if (dist < options_.cone_drop_max_dist && dist > uncertainty) {
          const double margin = options_.view_margin_deg + RadToDeg(std::atan2(uncertainty, dist));
          if (std::fabs(AngleDiff(rel.Angle(), face)) < half_view - margin) keep = false;
        }
      }
      if (keep) tracks[out++] = tr;
    }
    tracks.resize(out);
    // A team has 11 players (10 besides us): over that, some tracks are
    // duplicates; drop the stalest, anonymous ones first.
    const size_t max_tracks = t == 0 ? 10 : 11;
    while (tracks.size() > max_tracks) {
      size_t worst = 0;
      auto worse = [](const PlayerState& a, const PlayerState& b) {
        if ((a.unum == 0) != (b.unum == 0)) return a.unum == 0;
        return a.pos_count > b.pos_count;
      };
      for (size_t i = 1; i < tracks.size(); ++i) {
        if (worse(tracks[i], tracks[worst])) worst = i;
      }
      tracks.erase(tracks.begin() + static_cast<std::ptrdiff_t>(worst));
    }
  }
}

}  // namespace ss2d
