#include "sim/stage_boundary_contacts.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <string>

#include "sim/contact_geometry.hpp"
#include "sim/stage_pair_contacts.hpp"

namespace chainscope::sim {

void sum_drag(WorldState& s, bool all) {
  const BoundaryPairs& bp = s.neighbours.boundary();
  const std::size_t count = all ? bp.size() : s.sets.active_boundary().size();
  s.drag_x = s.drag_y = 0.0;
  for (std::size_t q = 0; q < count; ++q) {
    const std::size_t k = all ? q : s.sets.active_boundary()[q];
    if (bp.other[k] >= 0 && bp.touching[k]) {
      s.drag_x -= bp.fx[k];
      s.drag_y -= bp.fy[k];
    }
  }
}

void boundary_contacts_range(WorldState& s, bool all, std::size_t begin, std::size_t end, bool record, ThreadSlot& slot) {
  std::vector<ContactEvent>& ev = slot.boundary_events;
  BlowUp& blow = slot.boundary_blow;
  GrainStore& g = s.grains;
  BoundaryPairs& bp = s.neighbours.boundary();
  const double now = s.time();
  const double inv_mass_intruder = s.intruder_mass > 0.0 ? 1.0 / s.intruder_mass : 0.0;
  for (std::size_t q = begin; q < end; ++q) {
    const std::size_t k = all ? q : s.sets.active_boundary()[q];
    const std::uint32_t a = bp.grain[k];
    const std::int32_t other = bp.other[k];
    const double r = g.radius[a];
    const BoundaryGeometry geo = boundary_geometry(s.walls, s.intruder, other, g.x[a], g.y[a], r);
    const double overlap = geo.overlap, nx = geo.nx, ny = geo.ny;
    double vbx = 0.0, vby = 0.0, r_star, m_star;
    const PairLaw* law;
    if (other >= 0) {  // the intruder
      vbx = s.intruder.vx;
      vby = s.intruder.vy;
      r_star = r * s.intruder.radius / (r + s.intruder.radius);
      m_star = 1.0 / (g.inv_mass[a] + inv_mass_intruder);
      law = &s.grain_intruder;
    } else {  // a wall: infinite radius and mass, R* = r, m* = m
      r_star = r;
      m_star = g.mass[a];
      law = &s.grain_wall;
    }
    if (overlap <= 0.0) {
      if (bp.touching[k]) {
        ev.push_back({now, s.step, ContactEventKind::kBroken, a, other});
        count_contact(s, a, -1);
        bp.touching[k] = 0;
        bp.history[k] = {};
        bp.fx[k] = bp.fy[k] = bp.torque[k] = 0.0;
      }
      if (record) bp.normal_force[k] = bp.tangential_force[k] = 0.0f;
      continue;
    }
    if (!bp.touching[k]) {
      ev.push_back({now, s.step, ContactEventKind::kMade, a, other});
      count_contact(s, a, 1);
      bp.touching[k] = 1;
    }
    const double dvx = g.vx[a] - vbx, dvy = g.vy[a] - vby;
    const double ca = geo.lever;
    ContactKinematics kin{overlap, nx, ny, dvx * nx + dvy * ny, -dvx * ny + dvy * nx + g.omega[a] * ca, r_star, m_star};
    ShearHistory hist = bp.history[k];
    const ContactForce f = evaluate_contact(*law, kin, hist, s.update_history ? s.dt : 0.0);
    if (s.update_history) bp.history[k] = hist;
    const double fx = -f.normal * nx - f.tangential * ny;
    const double fy = -f.normal * ny + f.tangential * nx;
    bp.fx[k] = fx;
    bp.fy[k] = fy;
    bp.torque[k] = ca * f.tangential;
    if (record) {
      bp.normal_force[k] = static_cast<float>(std::max(0.0, f.normal));
      bp.tangential_force[k] = static_cast<float>(-f.tangential);
    }
    if (overlap > s.max_overlap * r)
      note_blow_up(blow, fmt::format("overlap of grain {} with {} is {:.3g} of its radius (limit run.max_overlap = {})", a,
                                         other >= 0 ? std::string("the intruder") : fmt::format("the {} wall ({})", wall_name(other), other), overlap / r,
                                         s.max_overlap),
                   a, other);
  }
}

}  // namespace chainscope::sim
