// The vectorised contact law (sim/contact_lanes.hpp) against the scalar law it replaces:
// the same bits on every lane, for sticking, sliding and frictionless contacts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "sim/contact_lanes.hpp"
#include "sim/scene/scene.hpp"

using namespace chainscope;

namespace {

sim::PairLaw polyurethane_pair(double mu, bool frictionless_skip) {
  sim::Scene s;
  sim::PairLaw law = sim::PairLaw::from(s.material("polyurethane"), s.material("polyurethane"), 0.3, mu);
  law.frictionless_skip = frictionless_skip;
  return law;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// `count` touching pairs of grains of radii 2 and 2.5 mm at random angles, overlaps up
// to 2 % of a radius, speeds up to 5 cm/s, and shear histories from zero to ten times what
// static friction could hold (so that both branches of the Coulomb limit are taken).
sim::ContactLanes random_lanes(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sim::ContactLanes l;
  l.count = count;
  for (int c = 0; c < count; ++c) {
    l.ra[c] = u(rng) < 0.5 ? 2e-3 : 2.5e-3;
    l.rb[c] = u(rng) < 0.5 ? 2e-3 : 2.5e-3;
    l.r_sum[c] = l.ra[c] + l.rb[c];
    const double d = l.r_sum[c] - 4e-5 * u(rng);
    const double angle = 2.0 * M_PI * u(rng);
    l.dx[c] = d * std::cos(angle);
    l.dy[c] = d * std::sin(angle);
    l.d2[c] = l.dx[c] * l.dx[c] + l.dy[c] * l.dy[c];
    l.dvx[c] = 0.1 * (u(rng) - 0.5);
    l.dvy[c] = 0.1 * (u(rng) - 0.5);
    l.om_a[c] = 20.0 * (u(rng) - 0.5);
    l.om_b[c] = 20.0 * (u(rng) - 0.5);
    l.r_star[c] = l.ra[c] * l.rb[c] / l.r_sum[c];
    l.m_star[c] = 2e-5 * (0.5 + u(rng));
    const double xi = c % 4 == 0 ? 0.0 : 1e-5 * (u(rng) - 0.5) * (c % 4 == 1 ? 10.0 : 1.0);
    l.hx[c] = -xi * l.dy[c] / d;  // along the tangent
    l.hy[c] = xi * l.dx[c] / d;
    if (c % 7 == 0) l.dvx[c] = l.dvy[c] = l.om_a[c] = l.om_b[c] = 0.0;  // at rest
  }
  return l;
}

// Every lane against evaluate_contact with the kinematics of the pair loop.
void expect_lanes_match_the_scalar_law(const sim::PairLaw& law, int count, std::uint64_t seed, double dt) {
  const sim::ContactLanes in = random_lanes(count, seed);
  sim::ContactLanes out = in;
  sim::contact_lanes(law, out, dt);
  int sliding = 0;
  for (int c = 0; c < count; ++c) {
    const double d = std::sqrt(in.d2[c]);
    const double inv_d = 1.0 / d;
    const double nx = in.dx[c] * inv_d, ny = in.dy[c] * inv_d;
    const double overlap = in.r_sum[c] - d;
    const double ca = in.ra[c] - 0.5 * overlap, cb = in.rb[c] - 0.5 * overlap;
    const sim::ContactKinematics kin{overlap,
                                     nx,
                                     ny,
                                     in.dvx[c] * nx + in.dvy[c] * ny,
                                     -in.dvx[c] * ny + in.dvy[c] * nx + in.om_a[c] * ca + in.om_b[c] * cb,
                                     in.r_star[c],
                                     in.m_star[c]};
    sim::ShearHistory h{in.hx[c], in.hy[c]};
    const sim::ContactForce f = sim::evaluate_contact(law, kin, h, dt);
    sliding += f.sliding;
    SCOPED_TRACE(::testing::Message() << "lane " << c << " of " << count);
    EXPECT_TRUE(same_bits(out.fn[c], f.normal)) << out.fn[c] << " vs " << f.normal;
    EXPECT_TRUE(same_bits(out.ft[c], f.tangential)) << out.ft[c] << " vs " << f.tangential;
    EXPECT_TRUE(same_bits(out.fx[c], -f.normal * nx - f.tangential * ny));
    EXPECT_TRUE(same_bits(out.fy[c], -f.normal * ny + f.tangential * nx));
    EXPECT_TRUE(same_bits(out.torque_a[c], ca * f.tangential));
    EXPECT_TRUE(same_bits(out.torque_b[c], cb * f.tangential));
    EXPECT_TRUE(same_bits(out.overlap[c], overlap));
    EXPECT_TRUE(same_bits(out.hx[c], h.x));
    EXPECT_TRUE(same_bits(out.hy[c], h.y));
  }
  // The sample takes both branches of the Coulomb limit (unless the law has no tangential part).
  if (!law.frictionless() && law.friction > 0.0) {
    EXPECT_GT(sliding, 0);
    EXPECT_LT(sliding, count);
  }
}

}  // namespace

TEST(ContactLanes, FrictionalLanesGiveTheScalarLawsBits) {
  // A full block, and a count that leaves a remainder for any vector width.
  expect_lanes_match_the_scalar_law(polyurethane_pair(1.2, true), sim::ContactLanes::kSize, 1, 3.2e-6);
  expect_lanes_match_the_scalar_law(polyurethane_pair(0.5, true), 77, 2, 3.2e-6);
  expect_lanes_match_the_scalar_law(polyurethane_pair(1.8, true), 3, 3, 3.2e-6);
}

TEST(ContactLanes, FrictionlessLanesGiveTheScalarLawsBits) {
  // Skipped tangential work, and the same law computed in full (Coulomb limit 0).
  expect_lanes_match_the_scalar_law(polyurethane_pair(0.0, true), 101, 4, 3.2e-6);
  expect_lanes_match_the_scalar_law(polyurethane_pair(0.0, false), 101, 5, 3.2e-6);
}

TEST(ContactLanes, SetupEvaluationLeavesTheHistoryAsItIs) {
  // dt = 0 (World::initialize): the history is projected, not advanced by the slip.
  expect_lanes_match_the_scalar_law(polyurethane_pair(1.2, true), 64, 6, 0.0);
}
