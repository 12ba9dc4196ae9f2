#include "service/physics/collision.h"

#include <cmath>

namespace ss2d {
namespace {

constexpr double kEps = 1.0e-10;  // S:src/param.h EPS

struct Pending {
  Vector2D sum;
  int count = 0;
};

// S:src/stadium.cpp Stadium::calcCollisionPos.
void PushApart(const CollisionObject& a, const CollisionObject& b, Pending& pa, Pending& pb) {
  const Vector2D mid = (a.pos + b.pos) / 2.0;
  Vector2D mid2a = a.pos - mid;
  Vector2D mid2b = b.pos - mid;
  const double half = (a.size + b.size) / 2.0 + kEps;
  if (a.pos == b.pos || (mid2a.Length() < kEps && mid2b.Length() < kEps)) {
    mid2a = Vector2D(half, 0.0);
    mid2b = Vector2D(-half, 0.0);
  } else {
    mid2a = mid2a.WithLength(half);
    mid2b = mid2b.WithLength(half);
  }
  Vector2D apos = mid + mid2a;
  Vector2D bpos = mid + mid2b;
  const double coll2 = (a.size + b.size) * (a.size + b.size);
  for (int count = 0; apos.SquaredDist(bpos) < coll2 && count < 10; ++count) {
    mid2a *= 1.0001;
    mid2b *= 1.0001;
    apos = mid + mid2a;
    bpos = mid + mid2b;
  }
  pa.sum += apos;
  ++pa.count;
  pb.sum += bpos;
  ++pb.count;
}

// S:src/stadium.cpp Stadium::calcBallCollisionPos outside play_on.
void PushPlayerOffBall(const CollisionObject& ball, const CollisionObject& p, Pending& pball,
                       Pending& pp) {
  const double r = ball.size + p.size + kEps;
  const Vector2D b2p = ball.pos == p.pos ? Vector2D(r, 0.0) : (p.pos - ball.pos).WithLength(r);
  pball.sum += ball.pos;
  ++pball.count;
  pp.sum += ball.pos + b2p;
  ++pp.count;
}

}  // namespace

bool Overlaps(const CollisionObject& a, const CollisionObject& b) {
  const double r = a.size + b.size;
  return a.pos.SquaredDist(b.pos) < r * r;
}

bool ResolveCollisions(std::vector<CollisionObject>& objects, bool play_on) {
  const size_t n = objects.size();
  for (CollisionObject& o : objects) o.collided = false;
  std::vector<Pending> pending(n);
  bool any = false;
  for (int loop = 0; loop < 10; ++loop) {
    bool col = false;
    for (Pending& p : pending) p = Pending();
    // Ball-player pairs first, then player-player pairs, as in the server.
    for (size_t i = 0; i < n; ++i) {
      if (!objects[i].is_ball) continue;
      for (size_t j = 0; j < n; ++j) {
        if (objects[j].is_ball || !Overlaps(objects[i], objects[j])) continue;
        col = true;
        objects[i].collided = objects[j].collided = true;
        if (play_on) {
          PushApart(objects[i], objects[j], pending[i], pending[j]);
        } else {
          PushPlayerOffBall(objects[i], objects[j], pending[i], pending[j]);
        }
      }
    }
    for (size_t i = 0; i + 1 < n; ++i) {
      if (objects[i].is_ball) continue;
      for (size_t j = i + 1; j < n; ++j) {
        if (objects[j].is_ball || !Overlaps(objects[i], objects[j])) continue;
        col = true;
        objects[i].collided = objects[j].collided = true;
        PushApart(objects[i], objects[j], pending[i], pending[j]);
      }
    }
    for (size_t i = 0; i < n; ++i) {
      if (pending[i].count > 0) objects[i].pos = pending[i].sum / pending[i].count;
    }
    any = any || col;
    if (!col) break;
  }
  for (CollisionObject& o : objects) {
    if (o.collided) o.vel *= -0.1;
  }
  return any;
}

}  // namespace ss2d
