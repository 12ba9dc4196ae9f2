// Collision: the server's push-apart of overlapping ball and players at
// the end of each step (S:src/stadium.cpp Stadium::collisions,
// calcCollisionPos, calcBallCollisionPos; S:src/object.h collide,
// updateCollisionVel).
//
// Two objects overlap when their centre distance < size_a + size_b. Each
// overlapping pair is pushed apart symmetrically about its midpoint to
// distance (size_a + size_b) + 2 EPS (each moves to mid +/- (sum/2 + EPS)).
// An object in several overlaps moves to the mean of its pushed positions.
// Outside play_on a ball-player overlap moves only the player (to ball +
// (sum + EPS) along ball->player). Up to 10 passes run; afterwards every
// object that collided in any pass gets vel *= -0.1.
// Pure functions on plain values; thread-safe.
#ifndef SS2D_SERVICE_PHYSICS_COLLISION_H_
#define SS2D_SERVICE_PHYSICS_COLLISION_H_

#include <vector>

#include "service/geom/vector2d.h"

namespace ss2d {

struct CollisionObject {
  Vector2D pos;
  Vector2D vel;
  double size = 0.3;
  bool is_ball = false;
  // Set by ResolveCollisions when the object collided this step.
  bool collided = false;
};

// True if `a` and `b` overlap.
bool Overlaps(const CollisionObject& a, const CollisionObject& b);

// Resolves all overlaps among `objects` in place, as the server does after
// moving everything. `play_on` selects the symmetric ball push. Identical
// centres (a random direction in the server) are separated along +x.
// Returns true if any collision happened.
bool ResolveCollisions(std::vector<CollisionObject>& objects, bool play_on);

}  // namespace ss2d

#endif  // SS2D_SERVICE_PHYSICS_COLLISION_H_
