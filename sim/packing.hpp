// Packing generator (docs/scene.md, section 5): grain counts from the packing fraction,
// random placement without overlap at reduced radii, then compression by growing the radii
// to their final size while overlaps are removed geometrically. Seeded and deterministic.
// The result is relaxed afterwards with the full dynamics (Simulation::prepare).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "sim/io/grain_file.hpp"
#include "sim/scene/scene.hpp"

namespace chainscope::sim {

// Random close packing of the 2D bidisperse mixture is about 0.84: above it no packing exists.
inline constexpr double kMaxPackingFraction = 0.84;

struct GrainCounts {
  std::int64_t small = 0, large = 0;
  double packing_fraction = 0.0;  // realised
};

// phi = (pi/4)(N_s d_s^2 + N_l d_l^2) / (L_x L_y - (pi/4) d_int^2), N_l / N_s = number_ratio;
// the integer counts whose realised phi is closest to the target. Throws InputError for a
// phi that cannot be packed.
GrainCounts grain_counts(const Scene& scene);

struct PackingReport {
  GrainCounts counts;
  double max_overlap = 0.0;  // largest remaining overlap over the small radius
  int sweeps = 0;
};

// Grains in a deterministic order (spatially sorted, so neighbours are near in memory).
// `progress(fraction)` is called now and then.
std::vector<GrainInit> generate_packing(const Scene& scene, PackingReport* report = nullptr,
                                        const std::function<void(double)>& progress = {});

// Realised packing fraction of a set of grains in the scene's cell (intruder area excluded).
double packing_fraction(const Scene& scene, const std::vector<GrainInit>& grains);

}  // namespace chainscope::sim
