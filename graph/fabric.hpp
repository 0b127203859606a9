// Fabric tensor of a set of contacts (docs/analyses.md, section 3):
//   R = (1/N) sum_i sum_{j in c(i)} n_ij (x) n_ij
// over the grains i with at least two contacts in the set (non-rattlers; N counts them),
// n_ij the unit vector from i's centre to the contact point. Each contact counts once for
// each of its grains; a contact with a wall or the intruder counts for its grain only
// (walls and the intruder are not grains). Z = R1 + R2 is the mean number of contacts
// of a non-rattler, rho = R1 - R2 the anisotropy, R1 >= R2 the eigenvalues (Eigen's
// SelfAdjointEigenSolver), and the principal direction of R1 is reported as an angle in
// degrees in (-90, 90] from +x. A set with no non-rattler reports n = 0 and zeros, never NaN;
// an isotropic tensor (rho = 0) reports angle 0.
#pragma once
#include <cstdint>
#include <vector>

#include "graph/contact_graph.hpp"
#include "graph/regions.hpp"

namespace chainscope::graph {

struct Fabric {
  std::size_t n = 0;  // non-rattlers
  double z = 0.0, rho = 0.0, r1 = 0.0, r2 = 0.0;
  double angle_deg = 0.0;
};

// Z, rho, R1, R2 and angle from the sum S = sum over n non-rattlers of their n (x) n.
Fabric fabric_from_sum(std::size_t n, double sxx, double sxy, double syy);

class FabricCalculator {
 public:
  // Grains with fewer contacts than this in the set are rattlers (2 by default).
  explicit FabricCalculator(unsigned min_contacts = 2) : min_contacts_(min_contacts) {}

  // Fabric of one network over each report region (cell, roi, grid regions; see
  // Regions) of the frame `graph` was built from; out gets regions.size() entries.
  void compute(const ContactGraph& graph, Network network, const sim::Frame& frame, const Regions& regions,
               const RegionAssignment& assignment, std::vector<Fabric>& out);

  // Fabric of one network over all grains of the frame.
  Fabric compute(const ContactGraph& graph, Network network, const sim::Frame& frame);

 private:
  void accumulate(const ContactGraph& graph, Network network, const sim::Frame& frame);

  unsigned min_contacts_;
  // Per grain, reused frame to frame: contact count and sum of n (x) n.
  std::vector<std::uint32_t> count_;
  std::vector<double> xx_, xy_, yy_;
  std::vector<double> sums_;  // per region: n, xx, xy, yy
};

}  // namespace chainscope::graph
