// The awake and asleep sets of sleeping (docs/performance.md, section 1.1): which grains are
// integrated, which pairs are computed, which sleepers must be finished (their wake-up
// tested), and the decisions that move grains between the sets. A world with every grain
// awake keeps the lists empty and its loops run over everything directly.
#pragma once
#include <cstdint>
#include <vector>

#include "sim/model/frame.hpp"
#include "sim/grain_store.hpp"
#include "sim/neighbour_list.hpp"

namespace chainscope::sim {

class ActiveSets {
 public:
  bool all_awake(std::size_t grains) const { return awake_.size() == grains; }
  const std::vector<std::uint32_t>& awake() const { return awake_; }            // increasing after a rebuild
  const std::vector<std::uint32_t>& active() const { return active_; }          // awake grains and sleepers they touch
  const std::vector<std::uint32_t>& active_pairs() const { return active_pairs_; }  // grain pairs with an awake grain
  // Boundary pairs of awake grains, and every intruder pair.
  const std::vector<std::uint32_t>& active_boundary() const { return active_boundary_; }
  const std::vector<std::uint32_t>& spinners() const { return spinners_; }      // sleepers without contacts that still turn

  // A full rebuild is due before the next step (a grain fell asleep, the neighbour list or
  // the intruder's motion changed).
  bool dirty() const { return dirty_; }
  void mark_dirty() { dirty_ = true; }
  // Grown by add_awake since the last rebuild: the lists are not in increasing order, so a
  // step's events must be sorted to the order of a run without sleeping.
  bool unsorted() const { return unsorted_; }

  // The lists afresh from the grains' asleep flags. Pairs with an awake grain are computed,
  // and every intruder pair. A sleeper is finished (its wake-up tested) while it touches an
  // awake grain or the intruder: its load can only change through those contacts (a new
  // contact wakes it by its event). Pairs of two sleepers and sleepers' wall pairs are frozen.
  void rebuild(const GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp);
  // Adds grain k, which just woke, and what it makes active, to the lists (no rebuild).
  void add_awake(std::uint32_t k, const GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp);
  // Wakes the sleepers named by events [first, end) (a contact made or broken) and adds them;
  // returns how many woke.
  std::int64_t wake_from_events(GrainStore& g, const std::vector<ContactEvent>& events, std::size_t first,
                                const GrainPairs& p, const BoundaryPairs& bp);
  // Wakes grain k if it sleeps; returns whether it did.
  bool wake(std::uint32_t k, GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp);
  // The sleepers the last finish woke (asleep flag cleared there) join the awake list.
  void add_woken(const GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp);
  // The sleep decision: every awake grain still for at least `delay_steps` steps whose
  // touching neighbours are still too (and that does not touch the moving intruder) falls
  // asleep: v = 0, F = 0, omega and torque 0 unless it is a free spinner. Marks the lists dirty.
  void fall_asleep(GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp, std::uint32_t delay_steps,
                   bool intruder_moving);

  std::size_t memory_bytes() const;

  // Calls v(name, member) for every member, in a fixed order: what a checkpoint stores and
  // restores (sim/run_state.hpp). Membership and order both shape later steps.
  template <class V>
  void visit_state(V& v) {
    v("awake", awake_);
    v("active", active_);
    v("active_pairs", active_pairs_);
    v("active_boundary", active_boundary_);
    v("spinners", spinners_);
    v("mark", mark_);
    v("in_awake", in_awake_);
    v("in_active", in_active_);
    v("in_active_pair", in_active_pair_);
    v("dirty", dirty_);
    v("unsorted", unsorted_);
  }

 private:
  void add_active(std::uint32_t k);

  std::vector<std::uint32_t> awake_, active_, active_pairs_, active_boundary_, spinners_;
  std::vector<std::uint8_t> mark_;                  // scratch per grain
  std::vector<std::uint8_t> in_awake_, in_active_;  // membership of awake_ and active_
  std::vector<std::uint8_t> in_active_pair_;        // membership of active_pairs_
  bool dirty_ = true;
  bool unsorted_ = false;
};

}  // namespace chainscope::sim
