// Grain state as a structure of arrays. Hot data (touched every step by the integrator
// and the force loop): x, y, vx, vy, omega, fx, fy, torque, held = 8 doubles + 1 byte;
// the force loop reads x, y, vx, vy, omega, radius, inv_mass (7 doubles = 56 B per grain).
// Cold data (angle, mass, inertia, reference positions) is kept apart.
// Storage index == grain id == body index in the run file (grains are stored in the
// order the packing or the grain file gives them).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/parallel/hot_array.hpp"

namespace chainscope::sim {

struct GrainStore {
  // hot
  HotArray<double> x, y;      // centre, m
  HotArray<double> vx, vy;    // centre velocity, m/s
  HotArray<double> omega;     // angular velocity, rad/s
  HotArray<double> fx, fy;    // total in-plane force of the last evaluation (contact + basal), N
  HotArray<double> torque;    // N m
  HotArray<double> cfx, cfy;  // contact force only, N
  HotArray<std::uint8_t> held;  // 1 while static basal friction holds the grain
  HotArray<std::uint8_t> asleep;  // 1 while the grain sleeps (speed.sleep): not integrated
  HotArray<std::uint32_t> still_steps;  // consecutive steps the grain has been still
  // per-grain constants read in the hot loop
  HotArray<double> radius;    // m
  HotArray<double> inv_mass;  // 1/kg
  HotArray<double> inv_inertia;  // 1/(kg m^2), I = m r^2 / 2
  // cold
  HotArray<double> angle;     // rad
  HotArray<double> mass;      // kg
  HotArray<double> x_ref, y_ref;  // positions at the last neighbour-list build, m

  std::size_t size() const { return x.size(); }

  // Calls v(name, array) for every array, in a fixed order (sim/run_state.hpp).
  template <class V>
  void visit_state(V& v) {
    for (auto [name, a] : {std::pair{"x", &x}, {"y", &y}, {"vx", &vx}, {"vy", &vy}, {"omega", &omega}, {"fx", &fx},
                           {"fy", &fy}, {"torque", &torque}, {"cfx", &cfx}, {"cfy", &cfy}, {"radius", &radius},
                           {"inv_mass", &inv_mass}, {"inv_inertia", &inv_inertia}, {"angle", &angle},
                           {"mass", &mass}, {"x_ref", &x_ref}, {"y_ref", &y_ref}})
      v(name, *a);
    v("held", held);
    v("asleep", asleep);
    v("still_steps", still_steps);
  }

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
