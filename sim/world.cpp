#include "sim/world.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "sim/contact_geometry.hpp"
#include "sim/model/errors.hpp"
#include "sim/stage_neighbours.hpp"
#include "sim/step_count.hpp"
#include "sim/step_runner.hpp"

namespace chainscope::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

World::World(const Scene& scene, const std::vector<GrainInit>& grains, double dt) {
  s_.dt = dt;
  s_.neighbours = NeighbourList(scene.run.skin);
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InputError(fmt::format("run.dt = {} must be a positive number of seconds", dt));
  s_.walls = {-0.5 * scene.cell.width, 0.5 * scene.cell.width, -0.5 * scene.cell.height, 0.5 * scene.cell.height};
  const Material& gm = scene.material(scene.grains.material);
  const Material& wm = scene.material(scene.walls.material);
  const Material& im = scene.material(scene.intruder.material);
  s_.grain_grain = PairLaw::from(gm, gm, scene.contacts.grain_grain.restitution, scene.contacts.grain_grain.friction);
  s_.grain_wall = PairLaw::from(gm, wm, scene.contacts.grain_wall.restitution, scene.contacts.grain_wall.friction);
  s_.grain_intruder = PairLaw::from(gm, im, scene.contacts.grain_intruder.restitution, scene.contacts.grain_intruder.friction);
  const double scale = scene.basal.scale;
  s_.basal.dynamic_force = scale * scene.basal.grain_dynamic * scene.basal.gravity;
  s_.basal.static_force = scale * scene.basal.grain_static * scene.basal.gravity;
  s_.basal.threshold_speed = scene.basal.threshold_speed;
  s_.basal.rule = scene.basal.rule;
  s_.basal.creep_time = scene.basal.rule == BasalRule::kStop ? dt : scene.basal.creep_time;
  s_.basal.along_path =
      s_.basal.enabled() && scene.basal.rule == BasalRule::kCreep && scene.basal.creep_crossing == CreepCrossing::kPath;
  s_.max_overlap = scene.run.max_overlap;
  s_.speed = scene.speed;
  s_.grain_grain.frictionless_skip = s_.grain_wall.frictionless_skip = s_.grain_intruder.frictionless_skip =
      s_.speed.frictionless_skip;
  s_.sleep_delay_steps = interval_steps(s_.speed.sleep_delay, dt);

  const std::size_t n = grains.size();
  s_.grains.resize(n);
  const double h = scene.grains.thickness;
  for (std::size_t k = 0; k < n; ++k) {
    const GrainInit& gi = grains[k];
    if (!(gi.r > 0.0) || !std::isfinite(gi.x) || !std::isfinite(gi.y))
      throw InputError(fmt::format("grain {}: position ({}, {}) and radius {} must be finite with r > 0", k, gi.x, gi.y, gi.r));
    if (gi.x <= s_.walls.xmin || gi.x >= s_.walls.xmax || gi.y <= s_.walls.ymin || gi.y >= s_.walls.ymax)
      throw InputError(fmt::format("grain {} at ({}, {}) m lies outside the cell [{}, {}] x [{}, {}] m", k, gi.x, gi.y,
                                   s_.walls.xmin, s_.walls.xmax, s_.walls.ymin, s_.walls.ymax));
    s_.grains.x[k] = gi.x;
    s_.grains.y[k] = gi.y;
    s_.grains.vx[k] = gi.vx;
    s_.grains.vy[k] = gi.vy;
    s_.grains.omega[k] = gi.omega;
    s_.grains.radius[k] = gi.r;
    const double m = gm.density * kPi * gi.r * gi.r * h;  // disk, m = rho pi r^2 h
    s_.grains.mass[k] = m;
    s_.grains.inv_mass[k] = 1.0 / m;
    s_.grains.inv_inertia[k] = 2.0 / (m * gi.r * gi.r);  // I = m r^2 / 2
  }

  s_.intruder.present = scene.intruder.enabled;
  if (s_.intruder.present) {
    s_.intruder.body = static_cast<std::int32_t>(n);
    s_.intruder.radius = 0.5 * scene.intruder.diameter;
    s_.intruder_mass = im.density * kPi * s_.intruder.radius * s_.intruder.radius * scene.intruder.thickness;
    s_.intruder_path = IntruderPath::from(scene.intruder);
    s_.drive = scene.intruder.drive;
    s_.spring_stiffness = scene.intruder.spring_stiffness;
    s_.drive_constant_force = scene.intruder.force;
    // mu_iw for sliding and for holding alike, by the "coulomb" rule.
    const double mu_g = scale * scene.basal.intruder_dynamic * scene.basal.gravity;
    s_.intruder_floor.dynamic_force = s_.intruder_floor.static_force = mu_g;
    s_.intruder_floor.threshold_speed = scene.basal.threshold_speed;
    s_.intruder_floor.rule = BasalRule::kCoulomb;
  }
  s_.update_intruder();
}

void World::initialize(bool record) {
  s_.blow_up = {};
  s_.update_intruder();
  // Every grain starts awake.
  std::fill(s_.grains.asleep.begin(), s_.grains.asleep.end(), 0);
  std::fill(s_.grains.still_steps.begin(), s_.grains.still_steps.end(), 0);
  rebuild_neighbours(s_);
  evaluate_first_forces(s_, record);
}

std::int64_t World::advance(std::int64_t steps, bool record_last) { return advance_steps(s_, steps, record_last); }

void World::wake(std::size_t grain) {
  if (!s_.grains.asleep.at(grain)) return;
  if (s_.sets.wake(static_cast<std::uint32_t>(grain), s_.grains, s_.neighbours.pairs(), s_.neighbours.boundary())) ++s_.wakes;
}

Frame World::make_frame(std::size_t index) const {
  const GrainStore& g = s_.grains;
  const std::size_t n = g.size();
  const std::size_t b = n + (s_.intruder.present ? 1 : 0);
  Frame f;
  f.index = index;
  f.time = s_.time();
  f.step = s_.step;
  f.position.resize(2 * b);
  f.velocity.resize(2 * b);
  f.angle.resize(b);
  f.angular_velocity.resize(b);
  // A grain below v' is stored with the velocity it moves at over the next step, v + dt/2 F/m
  // (0 for a held grain under "coulomb", whose v and F are 0).
  const double h = 0.5 * s_.dt;
  for (std::size_t k = 0; k < n; ++k) {
    f.position[2 * k] = static_cast<float>(g.x[k]);
    f.position[2 * k + 1] = static_cast<float>(g.y[k]);
    const bool stopped = g.held[k] != 0;
    f.velocity[2 * k] = static_cast<float>(stopped ? g.vx[k] + h * g.fx[k] * g.inv_mass[k] : g.vx[k]);
    f.velocity[2 * k + 1] = static_cast<float>(stopped ? g.vy[k] + h * g.fy[k] * g.inv_mass[k] : g.vy[k]);
    f.angle[k] = static_cast<float>(g.angle[k]);
    f.angular_velocity[k] = static_cast<float>(g.omega[k]);
  }
  if (s_.intruder.present) {
    f.intruder_position = {s_.intruder.x, s_.intruder.y};
    f.intruder_velocity = {s_.intruder.vx, s_.intruder.vy};
    f.intruder_drive_force = s_.drive_force;
    f.position[2 * n] = static_cast<float>(s_.intruder.x);
    f.position[2 * n + 1] = static_cast<float>(s_.intruder.y);
    f.velocity[2 * n] = static_cast<float>(s_.intruder.vx);
    f.velocity[2 * n + 1] = static_cast<float>(s_.intruder.vy);
  }
  // The contact point lies at lever = r_a - overlap / 2 from a's centre along n.
  auto add = [&](std::uint32_t a, std::int32_t other, float fn, float ft, double nx, double ny, double lever) {
    ContactRecord rec;
    rec.body_a = a;
    rec.body_b = other;
    rec.normal_force = fn;
    rec.tangential_force = ft;
    rec.normal[0] = static_cast<float>(nx);
    rec.normal[1] = static_cast<float>(ny);
    rec.point[0] = static_cast<float>(g.x[a] + lever * nx);
    rec.point[1] = static_cast<float>(g.y[a] + lever * ny);
    f.contacts.push_back(rec);
  };
  const GrainPairs& p = s_.neighbours.pairs();
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!p.touching[k]) continue;
    const std::uint32_t a = p.i[k], c = p.j[k];
    const double dx = g.x[c] - g.x[a], dy = g.y[c] - g.y[a];
    const PairGeometry geo = grain_pair_geometry(dx, dy, dx * dx + dy * dy, g.radius[a] + g.radius[c], g.radius[a], g.radius[c]);
    add(a, static_cast<std::int32_t>(c), p.normal_force[k], p.tangential_force[k], geo.nx, geo.ny, geo.lever_a);
  }
  const BoundaryPairs& bp = s_.neighbours.boundary();
  for (std::size_t k = 0; k < bp.size(); ++k) {
    if (!bp.touching[k]) continue;
    const std::uint32_t a = bp.grain[k];
    const BoundaryGeometry geo = boundary_geometry(s_.walls, s_.intruder, bp.other[k], g.x[a], g.y[a], g.radius[a]);
    add(a, bp.other[k], bp.normal_force[k], bp.tangential_force[k], geo.nx, geo.ny, geo.lever);
  }
  return f;
}

bool World::at_rest(double max_speed) const {
  const GrainStore& g = s_.grains;
  const bool coulomb = s_.basal.rule == BasalRule::kCoulomb;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (g.asleep[k]) continue;
    if (!g.held[k]) return false;
    if (std::fabs(g.omega[k]) * g.radius[k] > max_speed) return false;
    if (!coulomb && std::hypot(g.cfx[k], g.cfy[k]) * s_.basal.creep_time * g.inv_mass[k] > max_speed) return false;
  }
  return true;
}

void World::apply_force(std::size_t grain, double fx, double fy) {
  if (grain >= s_.grains.size()) throw InputError(fmt::format("apply_force: no grain {} ({} grains)", grain, s_.grains.size()));
  if (s_.applied_fx.empty()) {
    s_.applied_fx.assign(s_.grains.size(), 0.0);
    s_.applied_fy.assign(s_.grains.size(), 0.0);
  }
  wake(grain);
  s_.applied_fx[grain] = fx;
  s_.applied_fy[grain] = fy;
}

Bodies World::bodies() const {
  Bodies b;
  b.radius.assign(s_.grains.radius.begin(), s_.grains.radius.end());
  b.mass.assign(s_.grains.mass.begin(), s_.grains.mass.end());
  b.kind.assign(s_.grains.size(), static_cast<std::uint8_t>(BodyKind::kGrain));
  if (s_.intruder.present) {
    b.radius.push_back(s_.intruder.radius);
    b.mass.push_back(s_.intruder_mass);
    b.kind.push_back(static_cast<std::uint8_t>(BodyKind::kIntruder));
  }
  return b;
}

std::size_t World::memory_bytes() const {
  const GrainStore& g = s_.grains;
  std::size_t total = 0;
  for (const auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.omega, &g.fx, &g.fy, &g.torque, &g.cfx, &g.cfy, &g.radius,
                        &g.inv_mass, &g.inv_inertia, &g.angle, &g.mass, &g.x_ref, &g.y_ref})
    total += allocated_bytes(*v);
  total += allocated_bytes(g.held) + allocated_bytes(g.asleep) + allocated_bytes(g.still_steps);
  total += s_.contacts.capacity() * sizeof(std::uint32_t);
  total += s_.sets.memory_bytes();
  total += s_.slots.capacity() * sizeof(ThreadSlot) + s_.lanes.capacity() * sizeof(ContactLanes);
  for (const ThreadSlot& t : s_.slots) total += t.events.capacity() * sizeof(ContactEvent);
  return total + s_.neighbours.memory_bytes();
}

double World::kinetic_energy() const {
  const GrainStore& g = s_.grains;
  double e = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k)
    e += 0.5 * g.mass[k] * (g.vx[k] * g.vx[k] + g.vy[k] * g.vy[k]) +
         0.5 * g.omega[k] * g.omega[k] / g.inv_inertia[k];
  return e;
}

std::size_t World::contact_count() const {
  const auto& p = s_.neighbours.pairs();
  const auto& b = s_.neighbours.boundary();
  return static_cast<std::size_t>(std::count(p.touching.begin(), p.touching.end(), 1) +
                                  std::count(b.touching.begin(), b.touching.end(), 1));
}

std::size_t World::asleep_count() const {
  return static_cast<std::size_t>(std::count(s_.grains.asleep.begin(), s_.grains.asleep.end(), 1));
}

std::size_t World::held_count() const {
  return static_cast<std::size_t>(std::count(s_.grains.held.begin(), s_.grains.held.end(), 1));
}

}  // namespace chainscope::sim
