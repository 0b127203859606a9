// Verlet neighbour list with a skin, built by cell binning (docs/physics.md, "The step, in
// order"; docs/performance.md, section 1). Candidate pairs are grain pairs closer than
// r_i + r_j + skin, and grain-boundary pairs (the four walls and the intruder) closer than
// the skin. It is rebuilt only after some body has moved half the skin since the last build
// (LAMMPS `neighbor` check_distance); tangential history survives rebuilds: a pair present
// before and after keeps its shear displacement.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/contact_law.hpp"
#include "sim/model/frame.hpp"
#include "sim/grain_store.hpp"
#include "sim/parallel/hot_array.hpp"

namespace chainscope::sim {

// Grain-grain candidates, sorted by (i, j) with i < j. Per-pair state and outputs of the
// last force evaluation live here, so the force loop writes each pair's slot only.
struct GrainPairs {
  HotArray<std::uint32_t> i, j;
  HotArray<ShearHistory> history;
  HotArray<std::uint8_t> touching;
  HotArray<double> r_star, m_star;  // effective radius (m) and mass (kg), fixed per pair
  HotArray<double> fx, fy;          // contact force on i, N (j gets the opposite)
  HotArray<double> torque_i, torque_j;  // N m
  HotArray<float> normal_force, tangential_force;  // recorded on frame steps, N (force a on b)
  // Gather index: pairs with i == g are [first_begin[g], first_begin[g+1]); pairs with
  // j == g are second_pair[k] for k in [second_begin[g], second_begin[g+1]).
  HotArray<std::uint32_t> first_begin, second_begin, second_pair;
  std::size_t size() const { return i.size(); }
};

// Grain-boundary candidates, sorted by (grain, other). other: a WallId (< 0) or the intruder's
// body index.
struct BoundaryPairs {
  HotArray<std::uint32_t> grain;
  HotArray<std::int32_t> other;
  HotArray<ShearHistory> history;
  HotArray<std::uint8_t> touching;
  HotArray<double> fx, fy, torque;  // on the grain, N and N m
  HotArray<float> normal_force, tangential_force;
  // Pairs of grain g are [grain_begin[g], grain_begin[g+1]).
  HotArray<std::uint32_t> grain_begin;
  std::size_t size() const { return grain.size(); }
};

struct IntruderState {
  bool present = false;
  std::int32_t body = -1;  // body index (= number of grains)
  double x = 0.0, y = 0.0;  // m
  double vx = 0.0, vy = 0.0;  // m/s
  double radius = 0.0;  // m
};

class NeighbourList {
 public:
  NeighbourList() = default;
  explicit NeighbourList(double skin) : skin_(skin) {}

  double skin() const { return skin_; }
  // Rebuilds the candidate lists, carries history over, records reference positions.
  void build(GrainStore& grains, const WallBox& walls, const IntruderState& intruder);
  // True once some grain or the intruder has moved more than half the skin since the build.
  bool needs_rebuild(const GrainStore& grains, const IntruderState& intruder, double max_grain_disp2) const;
  // True when a grain displacement^2 (m^2) since the build exceeds (skin / 2)^2.
  bool moved_too_far(double max_grain_disp2) const { return max_grain_disp2 > 0.25 * skin_ * skin_; }

  GrainPairs& pairs() { return pairs_; }
  const GrainPairs& pairs() const { return pairs_; }
  BoundaryPairs& boundary() { return boundary_; }
  const BoundaryPairs& boundary() const { return boundary_; }
  std::int64_t build_count() const { return builds_; }
  std::size_t memory_bytes() const;

  // Calls v(name, member) for every member that carries over from step to step, in a fixed
  // order: what a checkpoint stores and restores (sim/run_state.hpp). The cell binning's
  // scratch is rebuilt by every build and left out.
  template <class V>
  void visit_state(V& v) {
    v("skin", skin_);
    v("intruder_ref_x", intruder_ref_x_);
    v("intruder_ref_y", intruder_ref_y_);
    v("builds", builds_);
    GrainPairs& p = pairs_;
    for (auto [name, a] : {std::pair{"pairs/i", &p.i}, {"pairs/j", &p.j}, {"pairs/first_begin", &p.first_begin},
                           {"pairs/second_begin", &p.second_begin}, {"pairs/second_pair", &p.second_pair}})
      v(name, *a);
    v("pairs/history", p.history);
    v("pairs/touching", p.touching);
    for (auto [name, a] : {std::pair{"pairs/r_star", &p.r_star}, {"pairs/m_star", &p.m_star}, {"pairs/fx", &p.fx},
                           {"pairs/fy", &p.fy}, {"pairs/torque_i", &p.torque_i}, {"pairs/torque_j", &p.torque_j}})
      v(name, *a);
    v("pairs/normal_force", p.normal_force);
    v("pairs/tangential_force", p.tangential_force);
    BoundaryPairs& b = boundary_;
    v("boundary/grain", b.grain);
    v("boundary/other", b.other);
    v("boundary/history", b.history);
    v("boundary/touching", b.touching);
    v("boundary/fx", b.fx);
    v("boundary/fy", b.fy);
    v("boundary/torque", b.torque);
    v("boundary/normal_force", b.normal_force);
    v("boundary/tangential_force", b.tangential_force);
    v("boundary/grain_begin", b.grain_begin);
  }

 private:
  double skin_ = 0.0;
  double intruder_ref_x_ = 0.0, intruder_ref_y_ = 0.0;
  std::int64_t builds_ = 0;
  GrainPairs pairs_;
  BoundaryPairs boundary_;
  // scratch for cell binning, kept to avoid reallocation
  std::vector<std::uint32_t> cell_start_, cell_grains_, cell_of_;
  std::vector<std::uint32_t> scratch_j_;
};

}  // namespace chainscope::sim
