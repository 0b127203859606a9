// Grain state as a structure of arrays. Hot data (touched every step by the integrator
// and the force loop): x, y, vx, vy, omega, fx, fy, torque, held = 8 doubles + 1 byte;
// the force loop reads x, y, vx, vy, omega, radius, inv_mass (7 doubles = 56 B per grain).
// Cold data (angle, mass, inertia, reference positions) is kept apart.
// Storage index == grain id == body index in the run file (grains are stored in the
// order the packing or the grain file gives them).
#pragma once
#include <cstdint>
#include <vector>

namespace chainscope::sim {

struct GrainStore {
  // hot
  std::vector<double> x, y;      // centre, m
  std::vector<double> vx, vy;    // centre velocity, m/s
  std::vector<double> omega;     // angular velocity, rad/s
  std::vector<double> fx, fy;    // total in-plane force of the last evaluation (contact + basal), N
  std::vector<double> torque;    // N m
  std::vector<double> cfx, cfy;  // contact force only, N
  std::vector<std::uint8_t> held;  // 1 while static basal friction holds the grain
  std::vector<std::uint8_t> asleep;  // 1 while the grain sleeps (SPEC 7): not integrated
  std::vector<std::uint32_t> still_steps;  // consecutive steps the grain has been still
  // per-grain constants read in the hot loop
  std::vector<double> radius;    // m
  std::vector<double> inv_mass;  // 1/kg
  std::vector<double> inv_inertia;  // 1/(kg m^2), I = m r^2 / 2
  // cold
  std::vector<double> angle;     // rad
  std::vector<double> mass;      // kg
  std::vector<double> x_ref, y_ref;  // positions at the last neighbour-list build, m

  std::size_t size() const { return x.size(); }

  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &cfx, &cfy, &radius, &inv_mass,
                    &inv_inertia, &angle, &mass, &x_ref, &y_ref})
      v->assign(n, 0.0);
    held.assign(n, 0);
    asleep.assign(n, 0);
    still_steps.assign(n, 0);
  }
};

}  // namespace chainscope::sim
