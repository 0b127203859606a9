// Whether a set of grains can start a run (docs/physics.md, sections 5 and 7): every centre
// inside the cell; no grain crossing a wall, or the intruder at its start, by more than
// run.max_overlap of its radius; no two grains coinciding or overlapping by more than
// run.max_overlap of the smaller radius (any of these stops the run at its first step, as
// a blow-up); and no grain moving or turning (rim speed |omega| r) as fast as the Rayleigh
// wave of its material, where the contact law does not hold. Grains are checked in order:
// the problem reported is that of the first grain that has one.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/io/grain_file.hpp"
#include "sim/scene/scene.hpp"

namespace chainscope::sim {

struct StartProblem {
  std::string what;    // names grains with the caller's `name`, e.g. "grains.csv:4 overlaps grains.csv:9 by ..."
  std::string remedy;  // what to change in a grain file, e.g. "move them apart"
};

// `name(k)` names grain k in the text (its line in a grain file, or "grain k").
std::optional<StartProblem> find_start_problem(const Scene& scene, const std::vector<GrainInit>& grains,
                                               const std::function<std::string(std::size_t)>& name);

}  // namespace chainscope::sim
