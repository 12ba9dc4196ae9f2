#include "service/world/perception/ball_tracker.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "service/geom/angle.h"

namespace ss2d {

void BallTracker::Predict(const ServerParam& sp, bool moving) {
  if (moving) {
    state_.pos += state_.vel;
    state_.vel *= sp.ball_decay;
  } else {
    state_.vel = Vector2D();
  }
  for (Sample& s : samples_) {
    if (moving) {
      s.pos += s.vel;
      s.vel *= sp.ball_decay;
    } else {
      s.vel = Vector2D();
    }
  }
  if (state_.pos_count < 1000) ++state_.pos_count;
  if (state_.vel_count < 1000) ++state_.vel_count;
  if (last_seen_age_ < 1000) ++last_seen_age_;
  heard_valid_ = false;
}

void BallTracker::OnOwnKick(const KickModel& model, const Vector2D& self_pos, double body,
                            const KickCommand& cmd) {
  if (state_.pos_count >= 1000) return;
  if (!model.Kickable(self_pos, state_.pos)) return;
  KickGeometry g{self_pos, body, state_.pos, state_.vel};
  state_.vel = model.BallVelAfterKick(g, cmd);
  for (Sample& s : samples_) {
    g.ball_pos = s.pos;
    g.ball_vel = s.vel;
    s.vel = model.BallVelAfterKick(g, cmd);
  }
}

void BallTracker::OnCollision(const Vector2D& self_pos, double radius) {
  if (state_.pos_count >= 1000) return;
  const auto push = [&](Vector2D& pos, Vector2D& vel) {
    const Vector2D away = pos - self_pos;
    pos = self_pos + (away.Length() > 1e-6 ? away.WithLength(radius) : Vector2D(radius, 0.0));
    vel *= -0.1;
  };
  push(state_.pos, state_.vel);
  for (Sample& s : samples_) push(s.pos, s.vel);
}

void BallTracker::QuantDistInterval(double reported, double step, double* lo, double* hi) {
  // The log-quantized value exp(k * step) must round (0.1) to `reported`:
  // exp(k * step) in [reported - 0.05, reported + 0.05].
  constexpr double kTiny = 1e-9;
  const double k_max = std::floor(std::log(reported + 0.05) / step + kTiny);
  double k_min = reported > 0.05 ? std::ceil(std::log(reported - 0.05) / step - kTiny) : -1e9;
  if (k_min > k_max) k_min = k_max;  // not a server value; keep the nearest step
  *lo = reported > 0.05 ? std::exp((k_min - 0.5) * step) : 0.0;
  *hi = std::exp((k_max + 0.5) * step);
}

double BallTracker::ObservedDist(double d, double f, double step) {
  // rcssserver visualsenderplayer.cpp QuantizeObservation::calcDistImpl.
  const double qd = LogQuantizer::Reference(d, step);
  const double qf = LogQuantizer::Reference(f, step);
  return std::max(0.0, d - ((f - qf) + (d - qd)) / 2.0);
}

void BallTracker::OnSee(const brain::v1::SeenBall& ball, const Vector2D& self_pos, double face,
                        const Vector2D& self_vel, const ServerParam& sp,
                        const std::optional<Vector2D>& focus_point) {
  const double abs_dir = face + ball.direction();
  const Vector2D pos = self_pos + Vector2D::Polar(ball.distance(), abs_dir);
  const bool had_estimate = state_.pos_count < 1000;
  const double gate = options_.reset_gate + 0.1 * ball.distance();
  const bool contradicts = had_estimate && pos.Dist(state_.pos) > gate;
  const bool has_vel = ball.has_dist_change() && ball.has_dir_change();

  if (has_vel) {
    const Vector2D e = Vector2D::Polar(1.0, abs_dir);
    const Vector2D e_perp(-e.y, e.x);
    state_.vel = self_vel + e * ball.dist_change() +
                 e_perp * (DegToRad(ball.dir_change()) * ball.distance());
    state_.vel_count = 0;
  } else if (contradicts || !had_estimate) {
    const double gap_speed =
        last_seen_age_ >= 1 ? pos.Dist(last_seen_pos_) / static_cast<double>(last_seen_age_) : 0.0;
    // Faster than any ball can move: the referee moved it (kick-off after a
    // goal, free kick), it did not roll there.
    if (last_seen_age_ >= 1 && last_seen_age_ <= 3 && gap_speed <= sp.ball_speed_max) {
      // Mean velocity over the gap, taken to the current step's decay.
      state_.vel = (pos - last_seen_pos_) / static_cast<double>(last_seen_age_) * sp.ball_decay;
      state_.vel_count = last_seen_age_;
    } else {
      state_.vel = Vector2D();
      state_.vel_count = 1000;
    }
  }
  state_.pos = pos;
  if (options_.range_filter)
    Narrow(ball, self_pos, abs_dir, self_vel, focus_point.value_or(self_pos),
           had_estimate && !contradicts);
  state_.pos_count = 0;
  last_seen_pos_ = state_.pos;
  last_seen_age_ = 0;
}

void BallTracker::Narrow(const brain::v1::SeenBall& ball, const Vector2D& self_pos, double abs_dir,
                         const Vector2D& self_vel, const Vector2D& focus, bool keep) {
  const bool has_vel = ball.has_dist_change() && ball.has_dir_change() && ball.distance() > 0.05;
  const double step = options_.dist_quant_step;
  const double reported = ball.distance();
  // A focus point away from the observer: the set is tested per hypothesis
  // with ObservedDist; [lo, hi] is a superset of the distances (|x - Q(x)|
  // <= (e^(step/2) - 1) x for d and f) for re-seeding and DistChg.
  const bool focused = focus.Dist(self_pos) > 1e-3;
  double lo = 0.0, hi = 0.0;
  if (focused) {
    const double r = std::exp(step / 2.0) - 1.0;
    const Vector2D raw = self_pos + Vector2D::Polar(reported, abs_dir);
    const double f_max = raw.Dist(focus) + (r + 0.05) * reported + 1.0;
    lo = std::max(0.0, (reported - 0.05 - r * f_max / 2.0) / (1.0 + r / 2.0));
    hi = (reported + 0.05 + r * f_max / 2.0) / (1.0 - r / 2.0);
  } else {
    QuantDistInterval(reported, step, &lo, &hi);
  }
  lo *= 1.0 - options_.dist_slack;
  hi *= 1.0 + options_.dist_slack;
  auto dist_consistent = [&](const Vector2D& pos, double d) {
    if (d < lo || d > hi) return false;
    if (!focused) return true;
    // ObservedDist(dd, f, step) for the three dd below, with f's
    // quantization error taken once (the same arithmetic, in the same order).
    const double f = pos.Dist(focus);
    const double f_err = f - dist_quant_.Quantize(f);
    auto fits = [&](double dd) {
      const double qd = dist_quant_.Quantize(dd);
      constexpr double kHalfRound = 0.05 + 1e-6;
      return std::fabs(std::max(0.0, dd - (f_err + (dd - qd)) / 2.0) - reported) <= kHalfRound;
    };
    // Our own pose error: the true distance may be a little off ours.
    return fits(d) || fits(d * (1.0 - options_.dist_slack)) ||
           fits(d * (1.0 + options_.dist_slack));
  };
  const double dir_tol = 0.5 + options_.dir_slack;
  // |angle(rel) - abs_dir| <= dir_tol  <=>  rel . e >= |rel| cos(dir_tol).
  const double cos_dir_tol = std::cos(DegToRad(dir_tol));
  const Vector2D e = Vector2D::Polar(1.0, abs_dir);
  const Vector2D e_perp(-e.y, e.x);
  // DistChg = dist * Quantize(v_r / d, 0.02); DirChg = Quantize(v_t / d in
  // degrees, 0.1); d anywhere in [lo, hi].
  double vr_lo = 0, vr_hi = 0, vt_lo = 0, vt_hi = 0;
  if (has_vel) {
    const double q = ball.dist_change() / ball.distance();
    vr_lo = std::min((q - 0.01) * lo, (q - 0.01) * hi);
    vr_hi = std::max((q + 0.01) * lo, (q + 0.01) * hi);
    const double a_lo = DegToRad(ball.dir_change() - 0.05);
    const double a_hi = DegToRad(ball.dir_change() + 0.05);
    vt_lo = std::min(a_lo * lo, a_lo * hi);
    vt_hi = std::max(a_hi * lo, a_hi * hi);
  }
  constexpr double kVelSlack = 0.01;  // the self velocity's 0.01 rounding
  auto consistent = [&](const Sample& s) {
    const Vector2D rel = s.pos - self_pos;
    const double d = rel.Length();
    if (!dist_consistent(s.pos, d)) return false;
    if (rel.Dot(e) < d * cos_dir_tol) return false;
    if (!has_vel) return true;
    const Vector2D v = s.vel - self_vel;
    const double vr = v.Dot(e), vt = v.Dot(e_perp);
    return vr >= vr_lo - kVelSlack && vr <= vr_hi + kVelSlack && vt >= vt_lo - kVelSlack &&
           vt <= vt_hi + kVelSlack;
  };

  std::vector<Sample> alive;
  if (keep) {
    for (const Sample& s : samples_) {
      if (consistent(s)) alive.push_back(s);
    }
  }
  const size_t n = static_cast<size_t>(std::max(1, options_.samples));
  const size_t min_alive = static_cast<size_t>(std::max(1, options_.min_survivors));
  auto u01 = [](FastRandom& r) { return r.Uniform01(); };
  auto sample_vel = [&](const Vector2D& around, double spread) {
    if (has_vel) {
      return self_vel + e * (vr_lo + (vr_hi - vr_lo) * u01(rng_)) +
             e_perp * (vt_lo + (vt_hi - vt_lo) * u01(rng_));
    }
    return around + Vector2D(spread * (2.0 * u01(rng_) - 1.0), spread * (2.0 * u01(rng_) - 1.0));
  };
  // New hypotheses come from a polar grid over the see's sector ([lo, hi] x
  // abs_dir +- dir_tol): only the cells that can hold the ball (a focus
  // point leaves part of [lo, hi]; a heard disk a smaller patch) are drawn
  // from, weighted by their area, so almost every draw is accepted and the
  // work stays near `n` checks whatever the see (no open-ended rejection).
  const int kd = std::max(1, options_.seed_dist_cells);
  const int ka = std::max(1, options_.seed_dir_cells);
  const double cell_d = (hi - lo) / kd;
  const double cell_a = 2.0 * dir_tol / ka;
  struct Cell {
    double d0;
    double a0;
  };
  auto candidate_cells = [&](bool in_disk, std::vector<Cell>* cells, std::vector<double>* weights) {
    cells->clear();
    weights->clear();
    for (int i = 0; i < kd; ++i) {
      const double d0 = lo + i * cell_d;
      const double dc = d0 + 0.5 * cell_d;
      const double half_diag = 0.5 * std::hypot(cell_d, DegToRad(cell_a) * (d0 + cell_d));
      bool dist_ok = !focused;
      if (focused) {
        // The cell can hold the ball when its inner edge, centre or outer
        // edge fits on the central ray (the set's gaps are wider than a cell
        // only where the test is strict enough to see them).
        for (double d : {d0, dc, d0 + cell_d}) {
          if (dist_consistent(self_pos + Vector2D::Polar(d, abs_dir), d)) {
            dist_ok = true;
            break;
          }
        }
      }
      if (!dist_ok) continue;
      for (int j = 0; j < ka; ++j) {
        const double a0 = abs_dir - dir_tol + j * cell_a;
        if (in_disk) {
          const Vector2D c = self_pos + Vector2D::Polar(dc, a0 + 0.5 * cell_a);
          if (c.Dist(heard_pos_) > heard_radius_ + half_diag) continue;
        }
        cells->push_back({d0, a0});
        weights->push_back(dc);
      }
    }
  };
  // Draws up to `want` hypotheses from the cells; each is tested with
  // `accept` within a budget of tries_per_sample * want draws. With
  // `fill_unchecked` the rest (budget spent) are taken from the cells
  // untested: they are in the sector, close to the set.
  auto draw = [&](const std::vector<Cell>& cells, const std::vector<double>& weights, size_t want,
                  const Vector2D& vel_around, double vel_spread, bool in_disk, bool fill_unchecked,
                  std::vector<Sample>* out) {
    if (cells.empty()) return;
    std::discrete_distribution<size_t> pick_cell(weights.begin(), weights.end());
    const size_t budget = static_cast<size_t>(std::max(1, options_.seed_tries_per_sample)) * want;
    size_t tries = 0;
    while (out->size() < want) {
      const Cell& c = cells[pick_cell(rng_)];
      const double d = c.d0 + cell_d * u01(rng_);
      Sample s;
      s.pos = self_pos + Vector2D::Polar(d, c.a0 + cell_a * u01(rng_));
      s.vel = sample_vel(vel_around, vel_spread);
      if (tries < budget) {
        ++tries;
        const bool ok =
            dist_consistent(s.pos, d) && (!in_disk || s.pos.Dist(heard_pos_) <= heard_radius_);
        if (!ok) continue;
      } else if (!fill_unchecked) {
        return;
      }
      out->push_back(s);
    }
  };
  std::vector<Cell> cells;
  std::vector<double> weights;
  last_see_used_heard_ = false;
  if (heard_valid_) {
    // The heard disk: keep the hypotheses inside it, or sample the disk's
    // part of the see's set; neither: the report is stale, ignore it.
    std::vector<Sample> inside;
    for (const Sample& s : alive) {
      if (s.pos.Dist(heard_pos_) <= heard_radius_) inside.push_back(s);
    }
    if (inside.size() < min_alive) {
      inside.clear();
      candidate_cells(/*in_disk=*/true, &cells, &weights);
      draw(cells, weights, n, heard_vel_, options_.vel_jitter, /*in_disk=*/true,
           /*fill_unchecked=*/false, &inside);
    }
    if (inside.size() >= min_alive) {
      alive = std::move(inside);
      last_see_used_heard_ = true;
    }
  }
  if (alive.size() < min_alive) {
    // Re-seed uniformly over the see's set; the estimate stays raw.
    samples_.clear();
    candidate_cells(/*in_disk=*/false, &cells, &weights);
    if (cells.empty()) {
      // Nothing on the ray fits (our pose is off): the whole sector.
      for (int i = 0; i < kd; ++i) {
        for (int j = 0; j < ka; ++j) {
          cells.push_back({lo + i * cell_d, abs_dir - dir_tol + j * cell_a});
          weights.push_back(lo + (i + 0.5) * cell_d);
        }
      }
    }
    draw(cells, weights, n, state_.vel, options_.vel_spread, /*in_disk=*/false,
         /*fill_unchecked=*/true, &samples_);
    return;
  }
  // Refill from the survivors with a jitter that stays in the set.
  samples_ = alive;
  const int refill_budget = std::max(1, options_.refill_tries_per_sample) * static_cast<int>(n);
  for (int tries = 0; samples_.size() < n && tries < refill_budget; ++tries) {
    Sample s = alive[rng_.Below(alive.size())];
    s.pos += Vector2D(options_.pos_jitter * (2.0 * u01(rng_) - 1.0),
                      options_.pos_jitter * (2.0 * u01(rng_) - 1.0));
    s.vel += Vector2D(options_.vel_jitter * (2.0 * u01(rng_) - 1.0),
                      options_.vel_jitter * (2.0 * u01(rng_) - 1.0));
    if (consistent(s)) samples_.push_back(s);
  }
  Vector2D mp, mv;
  for (const Sample& s : alive) {
    mp += s.pos;
    mv += s.vel;
  }
  state_.pos = mp / static_cast<double>(alive.size());
  state_.vel = mv / static_cast<double>(alive.size());
}

void BallTracker::OnHeard(const Vector2D& pos, const Vector2D& vel, int age, const ServerParam& sp,
                          double sender_dist, bool kick) {
  const int count = kick ? std::max(1, age) : std::max(options_.heard_count, age);
  Vector2D p = pos, v = vel;
  for (int i = 0; i < age; ++i) {
    p += v;
    v *= sp.ball_decay;
  }
  if (options_.heard_fusion && sender_dist >= 0.0) {
    heard_valid_ = true;
    heard_pos_ = p;
    heard_vel_ = v;
    heard_radius_ = options_.heard_radius_base + options_.heard_radius_per_m * sender_dist +
                    options_.heard_radius_per_speed * vel.Length() * std::max(1, age);
  }
  // Ours is at least as fresh (a kick report: ours was seen this cycle).
  if (kick ? state_.pos_count == 0 : state_.pos_count <= count) return;
  state_.pos = p;
  state_.vel = v;
  samples_.clear();  // re-seeded by our next see
  state_.pos_count = count;
  state_.vel_count = count;
}

}  // namespace ss2d
