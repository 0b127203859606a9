// Hertz-Mindlin contact with tangential history, as LIGGGHTS `model hertz` +
// `tangential history` (derivation and sources: docs/physics.md, sections 2-3).
//
// A pure evaluator: it sees one contact (overlap, relative velocities, effective radius
// and mass, the shear history) and returns the forces; the world does the bookkeeping
// around it. It is called by the step loop and by tests, never written twice.
//
// Conventions: n is the unit normal from body a to body b, t = (-n_y, n_x). The returned
// forces act on body a: -normal * n + tangential * t; body b gets the opposite. The torque
// about each body's centre from the tangential force is c * tangential with the contact
// lever c = r - overlap / 2, the same sign for both bodies.
#pragma once
#include <cmath>

#include "sim/scene/material.hpp"

namespace chainscope::sim {

// Coefficients of one kind of pair (grain-grain, grain-wall, grain-intruder).
struct PairLaw {
  double e_star = 0.0;     // effective Young modulus E*, Pa
  double g_star = 0.0;     // effective shear modulus G*, Pa
  double beta = 0.0;       // ln(e) / sqrt(ln(e)^2 + pi^2), < 0
  double friction = 0.0;   // Coulomb mu
  double shear_damping_ratio = 0.0;  // sqrt(S_t / S_n) = sqrt(4 G* / E*)
  bool frictionless_skip = true;     // skip the tangential work when friction = 0 (speed.frictionless_skip)
  // No tangential work: with mu = 0 the Coulomb limit is 0, so the force and history are 0 anyway.
  bool frictionless() const { return friction == 0.0 && frictionless_skip; }

  // 1/E* = (1-nu_a^2)/E_a + (1-nu_b^2)/E_b; 1/G* = 2(2-nu_a)(1+nu_a)/E_a + 2(2-nu_b)(1+nu_b)/E_b.
  static PairLaw from(const Material& a, const Material& b, double restitution, double friction) {
    PairLaw law;
    law.e_star = 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                        (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
    law.g_star = 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                        2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
    const double log_e = std::log(restitution);
    law.beta = log_e / std::sqrt(log_e * log_e + M_PI * M_PI);
    law.friction = friction;
    law.shear_damping_ratio = std::sqrt(4.0 * law.g_star / law.e_star);
    return law;
  }
};

// Shear history of one contact: the tangential displacement xi, m. Created at first
// touch (zero), erased when the contact opens.
struct ShearHistory {
  double x = 0.0;
  double y = 0.0;
};

struct ContactKinematics {
  double overlap;        // delta_n = r_a + r_b - |x_b - x_a| > 0, m
  double nx, ny;         // unit normal a -> b
  double approach_rate;  // d(delta_n)/dt = (v_a - v_b) . n, > 0 while approaching, m/s
  double slip_rate;      // slip velocity of a relative to b at the contact, along t, m/s
  double r_star;         // effective radius, m
  double m_star;         // effective mass, kg
};

struct ContactForce {
  double normal;      // F_n (not clamped at zero), N; pushes the bodies apart
  double tangential;  // F_t on body a along t, N
  bool sliding;       // Coulomb limit reached this step
};

// One step of the law. `history` is advanced by slip_rate * dt and projected onto the
// current tangent, then rescaled if the contact slides. Tangential = false: the law of a
// frictionless pair with its tangential work skipped (law.frictionless()); a loop over
// contacts of one law calls this form directly, so that nothing in it branches.
template <bool Tangential>
inline ContactForce contact_force(const PairLaw& law, const ContactKinematics& k, ShearHistory& history, double dt) {
  constexpr double kDampingFactor = -1.8257418583505538;  // -2 sqrt(5/6)
  const double root = std::sqrt(k.r_star * k.overlap);    // sqrt(R* delta_n), m
  const double s_n = 2.0 * law.e_star * root;             // S_n, N/m
  const double k_n = (4.0 / 3.0) * law.e_star * root;     // k_n, N/m
  const double damp_root = std::sqrt(s_n * k.m_star);     // sqrt(S_n m*), kg/s
  const double gamma_n = kDampingFactor * law.beta * damp_root;
  ContactForce f;
  f.normal = k_n * k.overlap + gamma_n * k.approach_rate;
  f.tangential = 0.0;
  f.sliding = false;
  if constexpr (!Tangential) return f;

  // xi += v_t dt, then remove the normal part (length not restored).
  const double tx = -k.ny, ty = k.nx;
  double xi_x = history.x + k.slip_rate * tx * dt;
  double xi_y = history.y + k.slip_rate * ty * dt;
  const double xn = xi_x * k.nx + xi_y * k.ny;
  xi_x -= xn * k.nx;
  xi_y -= xn * k.ny;

  const double k_t = 8.0 * law.g_star * root;  // k_t = S_t, N/m
  const double gamma_t = gamma_n * law.shear_damping_ratio;  // uses sqrt(S_t m*) = sqrt(S_n m*) sqrt(S_t/S_n)
  const double xi_t = xi_x * tx + xi_y * ty;
  // In 2D xi is along t after the projection, so |xi| = |xi . t| (no square root needed).
  const double elastic = k_t * std::fabs(xi_t);
  const double limit = law.friction * std::fabs(f.normal);
  // limit = 0 (mu = 0, or F_n = 0 exactly): Coulomb allows no tangential force at all,
  // not even the damping term; so a frictionless pair gives the same zero force whether
  // its tangential work is skipped or done.
  // Selections, not branches, so that a loop over contacts vectorises: each contact gets
  // the same operations as a branch would give it (the division is guarded, not skipped).
  const bool slides = (elastic > limit) | (limit == 0.0);
  const double ratio = limit / (elastic > 0.0 ? elastic : 1.0);
  const double scale = elastic > 0.0 ? ratio : 0.0;
  const double sliding_force = -k_t * xi_t * scale;
  const double sticking_force = -k_t * xi_t - gamma_t * k.slip_rate;
  const double xi_x_sliding = xi_x * scale, xi_y_sliding = xi_y * scale;
  f.sliding = slides;
  f.tangential = slides ? sliding_force : sticking_force;
  history.x = slides ? xi_x_sliding : xi_x;
  history.y = slides ? xi_y_sliding : xi_y;
  return f;
}

inline ContactForce evaluate_contact(const PairLaw& law, const ContactKinematics& k, ShearHistory& history, double dt) {
  return law.frictionless() ? contact_force<false>(law, k, history, dt) : contact_force<true>(law, k, history, dt);
}

}  // namespace chainscope::sim
