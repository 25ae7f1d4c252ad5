#include "assignment1/sim/scene.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace assignment1::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// The robot is a sphere whose equator (the disc) sits this high: under every obstacle's top,
// so the equator is what touches an obstacle first.
constexpr double kDiscHeight = 0.05;
// Bullet rounds convex shapes by their margin (4 cm by default); 1 mm keeps box corners sharp.
constexpr btScalar kShapeMargin = btScalar(0.001);

btVector3 at(Vec2 p, double z) { return {btScalar(p.x), btScalar(p.y), btScalar(z)}; }

// Collects the obstacles whose bounds a query box touches.
struct CandidateCallback : btBroadphaseAabbCallback {
  std::vector<int> obstacles;
  bool process(const btBroadphaseProxy* proxy) override {
    obstacles.push_back(static_cast<const btCollisionObject*>(proxy->m_clientObject)->getUserIndex());
    return true;
  }
};

// A footprint prepared for ray tests: the rectangle's rotation computed once.
struct RayTarget {
  Vec2 center;
  bool circle = false;
  double radius = 0.0;
  double cos_yaw = 1.0, sin_yaw = 0.0, half[2] = {0.0, 0.0};
  double height = 0.0;
  Vec2 lo, hi;  // bounds

  explicit RayTarget(const Obstacle& o)
      : center(o.footprint.center),
        circle(o.footprint.kind == Footprint::Kind::kCircle),
        radius(o.footprint.radius),
        cos_yaw(std::cos(o.footprint.yaw)),
        sin_yaw(std::sin(o.footprint.yaw)),
        half{o.footprint.half_x, o.footprint.half_y},
        height(o.height) {
    o.footprint.bounds(&lo, &hi);
  }
};

// First crossing at t >= 0 of the ray o + t d (|d| = 1) with a footprint's boundary, or +inf.
// A ray starting inside gives 0.
double rayFootprint(Vec2 o, Vec2 d, const RayTarget& f) {
  const Vec2 rel = o - f.center;
  if (f.circle) {
    const double b = dot(rel, d), c = dot(rel, rel) - f.radius * f.radius;
    if (c <= 0.0) return 0.0;
    const double disc = b * b - c;
    if (disc < 0.0 || b > 0.0) return kInf;
    return -b - std::sqrt(disc);
  }
  // Slab test in the rectangle's own axes.
  const double cs = f.cos_yaw, sn = f.sin_yaw;
  const double lo[2] = {cs * rel.x + sn * rel.y, -sn * rel.x + cs * rel.y};
  const double ld[2] = {cs * d.x + sn * d.y, -sn * d.x + cs * d.y};
  const double* half = f.half;
  double enter = 0.0, leave = kInf;
  for (int k = 0; k < 2; ++k) {
    if (ld[k] == 0.0) {
      if (std::abs(lo[k]) > half[k]) return kInf;
      continue;
    }
    double t0 = (-half[k] - lo[k]) / ld[k], t1 = (half[k] - lo[k]) / ld[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return kInf;
  }
  return enter;
}

// Closest hit of a sweep.
struct SweepCallback : btCollisionWorld::ClosestConvexResultCallback {
  using ClosestConvexResultCallback::ClosestConvexResultCallback;
};

// The first penetrating contact of a probe object, and whom it touches.
struct OverlapCallback : btCollisionWorld::ContactResultCallback {
  explicit OverlapCallback(const btCollisionObject* probe) : probe_(probe) {}
  const btCollisionObject* other = nullptr;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    if (other == nullptr && cp.getDistance() < 0)
      other = a->getCollisionObject() == probe_ ? b->getCollisionObject() : a->getCollisionObject();
    return 0;
  }

 private:
  const btCollisionObject* probe_;
};
}  // namespace

struct Scene::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};

  std::vector<std::string> labels;  // by obstacle index
  std::vector<RayTarget> targets;   // by obstacle index
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;

  ~Impl() {
    for (auto& o : objects) world.removeCollisionObject(o.get());
  }

  std::string labelOf(const btCollisionObject* obj) const {
    return obj != nullptr && obj->getUserIndex() >= 0 ? labels[size_t(obj->getUserIndex())] : "";
  }
};

Scene::Scene(const World& world) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  for (size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& o = world.obstacles[i];
    const Footprint& f = o.footprint;
    m.labels.push_back(o.label);
    m.targets.emplace_back(o);
    const btScalar half_z = btScalar(0.5 * o.height);
    std::unique_ptr<btConvexInternalShape> shape;
    if (f.kind == Footprint::Kind::kRectangle)
      shape = std::make_unique<btBoxShape>(btVector3(btScalar(f.half_x), btScalar(f.half_y), half_z));
    else
      shape = std::make_unique<btCylinderShapeZ>(btVector3(btScalar(f.radius), btScalar(f.radius), half_z));
    // The margin must fit inside the shape: thin desk legs and low boxes get a smaller one.
    const double thinnest =
        std::min(f.kind == Footprint::Kind::kRectangle ? std::min(f.half_x, f.half_y) : f.radius, 0.5 * o.height);
    shape->setMargin(std::min(kShapeMargin, btScalar(0.5 * thinnest)));
    btTransform pose(btQuaternion(btVector3(0, 0, 1), btScalar(f.yaw)), at(f.center, 0.5 * o.height));
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(shape.get());
    obj->setWorldTransform(pose);
    obj->setCollisionFlags(obj->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    obj->setUserIndex(int(i));
    m.world.addCollisionObject(obj.get());
    m.shapes.push_back(std::move(shape));
    m.objects.push_back(std::move(obj));
  }
  m.world.updateAabbs();
}

Scene::~Scene() = default;

double Scene::castRay(Vec2 origin, double bearing, double max_range, double height) const {
  const Beam beam{origin, {std::cos(bearing), std::sin(bearing)}, max_range};
  double range = 0.0;
  castFan(&beam, 1, height, &range);
  return range;
}

void Scene::castFan(const Beam* beams, size_t count, double height, double* ranges) const {
  if (count == 0) return;
  const Impl& m = *impl_;
  // One broadphase query for the whole fan: the obstacles any beam can reach.
  const Vec2 ref = beams[0].origin;
  double spread = 0.0;  // how far any beam's origin is from ref
  btVector3 lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, btScalar(height)),
      hi(-BT_LARGE_FLOAT, -BT_LARGE_FLOAT, btScalar(height));
  for (size_t i = 0; i < count; ++i) {
    const Beam& b = beams[i];
    for (const Vec2& p : {b.origin, b.origin + b.max_range * b.direction}) {
      lo.setMin(at(p, height));
      hi.setMax(at(p, height));
    }
    spread = std::max(spread, norm(b.origin - ref));
  }
  CandidateCallback found;
  const_cast<btDbvtBroadphase&>(m.broadphase).aabbTest(lo, hi, found);

  // Nearest first, with a lower bound on each one's distance, so a beam stops testing as
  // soon as no remaining obstacle can be closer than its hit.
  struct Candidate {
    double lower_bound;
    const RayTarget* target;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(found.obstacles.size());
  for (int index : found.obstacles) {
    const RayTarget& t = m.targets[size_t(index)];
    if (t.height < height) continue;  // the beam passes over it
    const double dx = std::max({0.0, t.lo.x - ref.x, ref.x - t.hi.x});
    const double dy = std::max({0.0, t.lo.y - ref.y, ref.y - t.hi.y});
    candidates.push_back({std::hypot(dx, dy) - spread, &t});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& x, const Candidate& y) { return x.lower_bound < y.lower_bound; });

  for (size_t i = 0; i < count; ++i) {
    const Beam& b = beams[i];
    double range = b.max_range;
    for (const Candidate& c : candidates) {
      if (c.lower_bound >= range) break;
      range = std::min(range, rayFootprint(b.origin, b.direction, *c.target));
    }
    ranges[i] = range < b.max_range ? range : kInf;
  }
}

SweepResult Scene::sweepDisc(Vec2 from, Vec2 to, double radius) const {
  SweepResult out;
  if (norm(to - from) <= 0.0) return out;
  btSphereShape sphere{btScalar(radius)};
  btTransform a = btTransform::getIdentity(), b = btTransform::getIdentity();
  a.setOrigin(at(from, kDiscHeight));
  b.setOrigin(at(to, kDiscHeight));
  SweepCallback cb(a.getOrigin(), b.getOrigin());
  impl_->world.convexSweepTest(&sphere, a, b, cb);
  if (!cb.hasHit()) return out;
  out.fraction = std::clamp(double(cb.m_closestHitFraction), 0.0, 1.0);
  const Vec2 center = from + out.fraction * (to - from);
  const Vec2 away = center - Vec2{cb.m_hitPointWorld.x(), cb.m_hitPointWorld.y()};
  const double len = norm(away);
  out.normal = len > 1e-9 ? (1.0 / len) * away : (-1.0 / norm(to - from)) * (to - from);
  out.obstacle = impl_->labelOf(cb.m_hitCollisionObject);
  return out;
}

std::string Scene::discOverlap(Vec2 center, double radius) const {
  btSphereShape sphere{btScalar(radius)};
  btCollisionObject probe;
  probe.setCollisionShape(&sphere);
  btTransform pose = btTransform::getIdentity();
  pose.setOrigin(at(center, kDiscHeight));
  probe.setWorldTransform(pose);
  OverlapCallback cb(&probe);
  impl_->world.contactTest(&probe, cb);
  return impl_->labelOf(cb.other);
}

}  // namespace assignment1::sim
