// The tangential part of the contact law (docs/physics.md, section 3), called directly and
// inside a world.
#include <gtest/gtest.h>

#include <cmath>

#include "common/test_scenes.hpp"
#include "common/tolerance.hpp"
#include "sim/contact_law.hpp"

using namespace chainscope;
using chainscope::testing::isolated_scene;

namespace {

sim::PairLaw polyurethane_pair(double e, double mu) {
  sim::Scene s;
  return sim::PairLaw::from(s.material("polyurethane"), s.material("polyurethane"), e, mu);
}

}  // namespace

TEST(ContactLaw, EffectiveModuliMatchTheFormulas) {
  // E = 4.14e6, nu = 0.5: 1/E* = 2 (1 - 0.25) / 4.14e6 -> E* = 2.76e6 Pa;
  // 1/G* = 2 * 2 (2 - 0.5)(1 + 0.5) / 4.14e6 = 9 / 4.14e6 -> G* = 4.6e5 Pa.
  const auto law = polyurethane_pair(0.3, 1.2);
  EXPECT_REL(law.e_star, 2.76e6, 1e-12);
  EXPECT_REL(law.g_star, 4.6e5, 1e-12);
  // beta = ln 0.3 / sqrt(ln^2 0.3 + pi^2) = -1.20397280 / 3.36439518 = -0.35785713
  EXPECT_REL(law.beta, -0.35785713, 1e-7);
}

TEST(ContactLaw, NormalForceIsHertzPlusDamping) {
  const auto law = polyurethane_pair(0.3, 0.0);
  sim::ShearHistory h;
  const double delta = 1e-5, rs = 1e-3, ms = 2.5e-5, rate = 0.01;
  const auto f = sim::evaluate_contact(law, {delta, 1, 0, rate, 0.0, rs, ms}, h, 1e-6);
  const double root = std::sqrt(rs * delta);
  const double kn = 4.0 / 3.0 * law.e_star * root;
  const double gn = -2.0 * std::sqrt(5.0 / 6.0) * law.beta * std::sqrt(2.0 * law.e_star * root * ms);
  EXPECT_REL(f.normal, kn * delta + gn * rate, 1e-12);
  EXPECT_EQ(f.tangential, 0.0);  // frictionless: no tangential work
  EXPECT_EQ(h.x, 0.0);
  EXPECT_EQ(h.y, 0.0);
}

TEST(ContactLaw, StickingContactIsASpringOfStiffnessKt) {
  const auto law = polyurethane_pair(0.3, 1.2);
  const double delta = 2e-5, rs = 1e-3, ms = 2.5e-5, dt = 1e-6, slip = 1e-4;
  const double root = std::sqrt(rs * delta);
  const double kt = 8.0 * law.g_star * root;
  const double gt = -2.0 * std::sqrt(5.0 / 6.0) * law.beta * std::sqrt(kt * ms);
  sim::ShearHistory h;
  sim::ContactForce f{};
  const int steps = 50;
  for (int k = 0; k < steps; ++k) f = sim::evaluate_contact(law, {delta, 0, 1, 0.0, slip, rs, ms}, h, dt);
  // n = (0, 1), t = (-1, 0): xi = slip * t * steps * dt.
  const double xi = slip * steps * dt;
  EXPECT_REL(h.x, -xi, 1e-12);
  EXPECT_NEAR(h.y, 0.0, 1e-20);
  EXPECT_FALSE(f.sliding);
  EXPECT_REL(f.tangential, -kt * xi - gt * slip, 1e-10);
  EXPECT_LT(std::fabs(f.tangential), law.friction * std::fabs(f.normal));
}

TEST(ContactLaw, SlidingContactStaysOnTheCoulombLimit) {
  const auto law = polyurethane_pair(0.3, 0.4);
  const double delta = 2e-5, rs = 1e-3, ms = 2.5e-5, dt = 1e-6;
  const double root = std::sqrt(rs * delta);
  const double kt = 8.0 * law.g_star * root;
  sim::ShearHistory h;
  bool slid = false;
  for (int k = 0; k < 2000; ++k) {
    const double slip = 0.05 * std::sin(0.01 * k);  // back and forth, fast enough to slide
    const auto f = sim::evaluate_contact(law, {delta, 0.6, 0.8, 0.0, slip, rs, ms}, h, dt);
    const double limit = law.friction * std::fabs(f.normal);
    // Sticking: the elastic part is within Coulomb (the damping may add to it, as in LIGGGHTS).
    if (!f.sliding) {
      EXPECT_LE(kt * std::hypot(h.x, h.y), limit * (1 + 1e-12)) << "step " << k;
    }
    if (f.sliding) {
      slid = true;
      EXPECT_REL(kt * std::hypot(h.x, h.y), limit, 1e-12);
      EXPECT_REL(std::fabs(f.tangential), limit, 1e-12);  // no damping while sliding
    }
    // The history stays in the tangent plane.
    EXPECT_NEAR(h.x * 0.6 + h.y * 0.8, 0.0, 1e-18);
  }
  EXPECT_TRUE(slid);
}

TEST(ContactLaw, HistoryIsProjectedOntoTheNewTangent) {
  const auto law = polyurethane_pair(0.3, 10.0);
  sim::ShearHistory h{1e-7, 0.0};  // along t of n = (0, 1)... now the normal turns to (0.6, 0.8)
  sim::evaluate_contact(law, {2e-5, 0.6, 0.8, 0.0, 0.0, 1e-3, 2.5e-5}, h, 1e-6);
  // xi - (xi.n) n = (1e-7, 0) - 0.6e-7 (0.6, 0.8) = (0.64e-7, -0.48e-7): length not restored.
  EXPECT_REL(h.x, 0.64e-7, 1e-12);
  EXPECT_REL(h.y, -0.48e-7, 1e-12);
}

// In a world: a grain sliding up past its neighbour feels a downward tangential force and
// both grains get the torque c_i F_t with the same sign (docs/physics.md, section 3.3).
TEST(ContactLaw, TorquesOnBothGrainsAreLeverTimesTangentialForce) {
  sim::Scene s = isolated_scene();
  const double ra = 0.002, rb = 0.0025, overlap = 1e-5;
  const double xb = ra + rb - overlap;
  sim::World w(s, {{0.0, 0.0, ra, 0.0, 0.01}, {xb, 0.0, rb, 0.0, 0.0}}, 1e-6);
  w.initialize();
  const auto& g = w.grains();
  // n = (1, 0), t = (0, 1): the force on a along y is its tangential force.
  const double ft = g.cfy[0];
  EXPECT_LT(ft, 0.0);  // opposes a's upward slip
  EXPECT_REL(g.cfy[1], -ft, 1e-12);
  EXPECT_REL(g.torque[0], (ra - 0.5 * overlap) * ft, 1e-12);
  EXPECT_REL(g.torque[1], (rb - 0.5 * overlap) * ft, 1e-12);
  // The contact record stores the force a exerts on b along t: +|ft|.
  const sim::Frame f = w.make_frame(0);
  ASSERT_EQ(f.contacts.size(), 1u);
  EXPECT_REL(f.contacts[0].tangential_force, -ft, 1e-6);
  EXPECT_REL(f.contacts[0].point[0], ra - 0.5 * overlap, 1e-6);
  EXPECT_GT(f.contacts[0].normal_force, 0.0f);
}

// Rolling without slip produces no tangential force: slip = v_t + omega_a c_a + omega_b c_b.
TEST(ContactLaw, RollingContactHasNoSlip) {
  sim::Scene s = isolated_scene();
  const double r = 0.002, overlap = 1e-5, c = r - 0.5 * overlap;
  // a moves up at v, b is still; a spinning with omega = -v / c cancels the slip at the contact.
  const double v = 0.01;
  sim::World w(s, {{0.0, 0.0, r, 0.0, v, -v / c}, {2 * r - overlap, 0.0, r, 0.0, 0.0, 0.0}}, 1e-6);
  w.initialize();
  EXPECT_NEAR(w.grains().cfy[0], 0.0, 1e-15);
  EXPECT_NEAR(w.grains().torque[0], 0.0, 1e-18);
}
