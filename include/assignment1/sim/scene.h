// The world as Bullet collision geometry. It answers the two questions the simulator asks:
// where does a laser ray first hit, and how far can the robot's disc move before contact.
#pragma once

#include <memory>
#include <string>

#include "assignment1/common/geometry.h"
#include "assignment1/sim/world.h"

namespace assignment1::sim {

struct SweepResult {
  double fraction = 1.0;  // share of the motion that is free; 1 = no contact
  Vec2 normal;            // contact normal, pointing from the obstacle to the robot
  std::string obstacle;   // label of the obstacle hit, empty when free
};

/// One laser beam in the map frame.
struct Beam {
  Vec2 origin;
  Vec2 direction;  // unit vector
  double max_range = 0.0;
};

class Scene {
 public:
  /// Builds the Bullet world: a btBoxShape for every rectangle, a btCylinderShapeZ for every
  /// circle, each a static object in a btCollisionWorld with a dynamic-AABB-tree broadphase.
  explicit Scene(const World& world);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Distance from `origin` along `bearing` (map frame) to the first surface, at `height`
  /// above the floor, or +inf when nothing is within `max_range`.
  double castRay(Vec2 origin, double bearing, double max_range, double height) const;

  /// Casts many beams at `height`: ranges[i] is the first hit of beams[i], or +inf. Bullet's
  /// broadphase picks the candidate objects once for the whole fan; each beam then meets them
  /// nearest first in closed form (slab test for boxes, ray-circle for cylinders), which is
  /// exact where Bullet's GJK convex ray cast is off by millimetres at grazing incidence and
  /// stops at the first hit where a per-beam tree walk cannot.
  void castFan(const Beam* beams, size_t count, double height, double* ranges) const;

  /// Sweeps a disc of `radius` in a straight line from `from` to `to`.
  SweepResult sweepDisc(Vec2 from, Vec2 to, double radius) const;

  /// Label of an obstacle that a disc of `radius` at `center` overlaps, or "" when free.
  std::string discOverlap(Vec2 center, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace assignment1::sim
