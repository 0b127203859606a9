#include "sim/step_runner.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <limits>

#include "sim/parallel/spin_barrier.hpp"
#include "sim/stage_boundary_contacts.hpp"
#include "sim/stage_finish.hpp"
#include "sim/stage_kick_drift.hpp"
#include "sim/stage_neighbours.hpp"
#include "sim/stage_pair_contacts.hpp"

namespace chainscope::sim {

namespace {

constexpr std::int64_t kNoBad = std::numeric_limits<std::int64_t>::max();

// The barriers of a team: a spinning barrier inside a parallel region; nothing on one thread.
struct TeamSync {
  SpinBarrier* barrier = nullptr;
  void wait() const {
    if (barrier) barrier->wait();
  }
};

// What thread 0 decides between barriers for the whole team.
struct BlockShared {
  bool rebuild = false;  // the neighbour list is due for a rebuild (before the grains' own displacement)
  bool stop = false;     // a blow-up ended the block
  std::int64_t done = 0;
  StepWork work;         // thread 0's counts of the block (the contacts: each thread's slot)
};

// Over the first `threads` slots: the largest grain displacement^2 of the kick, the lowest
// non-finite grain of the finish, a blow-up in the pairs.
double largest_displacement2(const WorldState& s, int threads) {
  double d = 0.0;
  for (int t = 0; t < threads; ++t) d = std::max(d, s.slots[static_cast<std::size_t>(t)].max_disp2);
  return d;
}
std::int64_t lowest_non_finite(const WorldState& s, int threads) {
  std::int64_t bad = kNoBad;
  for (int t = 0; t < threads; ++t) bad = std::min(bad, s.slots[static_cast<std::size_t>(t)].bad);
  return bad;
}
bool any_pair_blow_up(const WorldState& s, int threads) {
  for (int t = 0; t < threads; ++t) {
    const ThreadSlot& slot = s.slots[static_cast<std::size_t>(t)];
    if (slot.blow.detected || slot.boundary_blow.detected) return true;
  }
  return false;
}

// The slots' events and blow-ups in thread order, the serial order: every pair event before
// every boundary event. Returns where the boundary events start.
std::size_t gather_pair_output(WorldState& s, int threads) {
  const auto gather = [&](const std::vector<ContactEvent>& e, const BlowUp& b) {
    s.events.insert(s.events.end(), e.begin(), e.end());
    if (b.detected) note_blow_up(s.blow_up, b.what, b.body, b.other, b.non_finite);
  };
  for (int t = 0; t < threads; ++t) gather(s.slots[static_cast<std::size_t>(t)].events, s.slots[static_cast<std::size_t>(t)].blow);
  const std::size_t boundary_first = s.events.size();
  for (int t = 0; t < threads; ++t)
    gather(s.slots[static_cast<std::size_t>(t)].boundary_events, s.slots[static_cast<std::size_t>(t)].boundary_blow);
  return boundary_first;
}

// The events of one step in the order of a run without sleeping (lists grown by
// ActiveSets::add_awake are not sorted).
void sort_events(WorldState& s, std::size_t first, std::size_t boundary_first) {
  const auto by_pair = [](const ContactEvent& a, const ContactEvent& b) {
    return a.body_a != b.body_a ? a.body_a < b.body_a : a.body_b < b.body_b;
  };
  std::sort(s.events.begin() + static_cast<std::ptrdiff_t>(first), s.events.begin() + static_cast<std::ptrdiff_t>(boundary_first),
            by_pair);
  std::sort(s.events.begin() + static_cast<std::ptrdiff_t>(boundary_first), s.events.end(), by_pair);
}

// A non-finite grain of the last finish is a blow-up.
void note_non_finite(WorldState& s, std::int64_t bad) {
  if (bad != kNoBad) note_blow_up(s.blow_up, fmt::format("grain {} has a non-finite position or velocity", bad), bad, 0, true);
}

// Thread tid's range of a loop of n items run by `loop_threads` threads of the team: the
// split's range when the whole team takes part, else everything on thread 0.
void loop_range(const WorkSplit& split, int tid, int loop_threads, std::int64_t n, std::int64_t& begin, std::int64_t& end) {
  if (loop_threads == 1) {
    begin = 0;
    end = tid == 0 ? n : 0;
    return;
  }
  split.range(tid, n, begin, end);
}

// An equal contiguous range per thread (the boundary pairs of a world with sleepers).
void even_range(int tid, int threads, std::int64_t n, std::int64_t& begin, std::int64_t& end) {
  begin = n * tid / threads;
  end = n * (tid + 1) / threads;
}

// The whole team, or one thread, for a loop of n items.
int loop_threads(const WorldState& s, int team, std::int64_t n) { return s.threading.for_items(n) > 1 ? team : 1; }

// The steps of one block on thread `tid` of a team of `team` threads. `walk`: the loops run
// over every grain although some sleep (walk_every_grain). `fused`: the loops run over every
// grain and the team has several threads; then each thread keeps one range of grains for
// its finish and its next kick, which run back to back with no barrier between them, so a
// step passes two barriers: [kick, bookkeeping] B [neighbours, pairs, boundaries] C
// [gathering, finish, next kick], and a third, D after the gathering, while some grain
// sleeps (the wake-ups of the step's events clear asleep flags the finish reads).
// Otherwise a step passes up to four: B, C, D (the wake-ups also grow the lists the finish
// walks), and E after the finish (its wake-ups grow the list the next kick walks).
void block_on_thread(WorldState& s, const TeamSync& sync, int tid, int team, std::int64_t steps, bool record_last,
                     bool had_blow_up, bool walk, bool fused, BlockShared& shared) {
  const auto t = static_cast<std::size_t>(tid);
  ThreadSlot& slot = s.slots[t];
  ContactLanes& lanes = s.lanes[t];
  const auto n_all = static_cast<std::int64_t>(s.grains.size());
  const double h = 0.5 * s.dt;
  std::int64_t begin = 0, end = 0;  // this thread's grains of its last kick or finish
  bool kicked = false;              // the kick of this step ran after the last finish
  StepWork work;                    // kept here, written once at the end of the block
  double start = omp_get_wtime();
  for (std::int64_t k = 0; k < steps; ++k) {
    const bool record = record_last && k + 1 == steps;
    // The loops run over every grain; some grain sleeps (its bookkeeping runs).
    const bool all = walk || s.all_awake();
    const bool sleepers = walk || !all;
    const auto n_awake = sleepers ? static_cast<std::int64_t>(s.sets.awake().size()) : n_all;
    const std::int64_t n_kick = all ? n_all : n_awake;
    if (!kicked) {
      const int kt = fused ? team : loop_threads(s, team, n_kick);
      loop_range(s.grain_split, tid, kt, n_kick, begin, end);
      slot.max_disp2 = kick_drift_range(s, all, tid, kt, begin, end);
    }
    kicked = false;
    if (tid == 0) {
      if (!all) turn_spinners(s);  // over every grain, the kick turns them
      s.awake_grain_steps += n_awake;
      if (walk) ++s.walked_steps;
      ++s.step;
      s.kick_drift_intruder();
      shared.rebuild = neighbour_rebuild_due(s);
    }
    if (fused) s.grain_split.record(tid, omp_get_wtime() - start);
    sync.wait();  // B: every kick is done, so is the bookkeeping of the step
    if (fused && k > 0 && !had_blow_up && lowest_non_finite(s, team) != kNoBad) {
      // The last finish left a non-finite grain: that step is the last one. This step's
      // first half kick has run by now; only its count is taken back.
      if (tid == 0) {
        s.awake_grain_steps -= n_awake;
        if (walk) --s.walked_steps;
        --s.step;
        s.undo_kick_drift_intruder();
      }
      break;
    }
    // Every thread has recorded its finish and kick, and nobody reads the split before C.
    if (fused && tid == 0) s.grain_split.finish();
    if (shared.rebuild || s.neighbours.moved_too_far(largest_displacement2(s, team))) {
      if (tid == 0) rebuild_neighbours(s);
      sync.wait();
    }
    // Pairs, then boundary pairs. With every grain awake each thread takes the boundary
    // pairs of its own grains (done on one thread, they made it read, in every step, the
    // lines the other thread writes in its kick: that thread's kick took 1.3x longer).
    start = omp_get_wtime();
    slot.clear_pair_output();
    const std::int64_t n_pairs = pair_count(s, all);
    const int pt = fused ? team : loop_threads(s, team, n_pairs);
    std::int64_t pb, pe;
    loop_range(s.pair_split, tid, pt, n_pairs, pb, pe);
    work.contacts_evaluated += all ? pair_contacts_range<true>(s, pb, pe, record, slot, lanes)
                                   : pair_contacts_range<false>(s, pb, pe, record, slot, lanes);
    std::int64_t bb, be;
    if (fused) {
      const HotArray<std::uint32_t>& own = s.neighbours.boundary().grain_begin;
      bb = own[static_cast<std::size_t>(begin)];
      be = own[static_cast<std::size_t>(end)];
    } else {
      const auto n_boundary = static_cast<std::int64_t>(boundary_count(s, all));
      const int bt = loop_threads(s, team, n_boundary);
      if (bt == 1) {
        bb = 0;
        be = tid == 0 ? n_boundary : 0;
      } else {
        even_range(tid, bt, n_boundary, bb, be);
      }
    }
    boundary_contacts_range(s, all, static_cast<std::size_t>(bb), static_cast<std::size_t>(be), record, slot);
    if (fused) s.pair_split.record(tid, omp_get_wtime() - start);
    sync.wait();  // C: every force is known
    // Every thread reaches the same verdict on a blow-up in the pairs from the same slots:
    // this step is then finished and the last one.
    const bool blew = any_pair_blow_up(s, team) && !had_blow_up;
    start = omp_get_wtime();
    if (tid == 0) {
      // Nobody reads the pair split or the slots' pair output before B.
      if (fused) s.pair_split.finish();
      const std::size_t first_event = s.events.size();
      const std::size_t boundary_first = gather_pair_output(s, team);
      sum_drag(s, all);
      s.finish_intruder(h);
      if (sleepers) {
        if (!all && s.sets.unsorted()) sort_events(s, first_event, boundary_first);
        s.wakes += s.sets.wake_from_events(s.grains, s.events, first_event, s.neighbours.pairs(), s.neighbours.boundary());
      }
      s.step_records.push_back({s.time(), s.drag_x, s.drag_y, s.events.size()});
      ++shared.done;
    }
    if (sleepers) sync.wait();  // D: the sleepers these events woke are awake and in the lists
    const std::int64_t n_finish = all ? n_all : static_cast<std::int64_t>(s.sets.active().size());
    const int ft = fused ? team : loop_threads(s, team, n_finish);
    if (tid == 0) {
      ++work.steps;
      work.pairs_tested += n_pairs;
      work.grains_finished += n_finish;
    }
    loop_range(s.grain_split, tid, ft, n_finish, begin, end);
    slot.woke = 0;
    slot.bad = all ? finish_range<true>(s, tid, ft, begin, end, h, slot.woke)
                   : finish_range<false>(s, tid, ft, begin, end, h, slot.woke);
    if (fused) {
      if (blew || k + 1 == steps) {
        s.grain_split.record(tid, omp_get_wtime() - start);
        break;
      }
      slot.max_disp2 = kick_drift_range(s, true, tid, team, begin, end);
      kicked = true;
      continue;
    }
    sync.wait();  // E: every finish is done
    if (tid == 0) {
      std::int64_t woke = 0;
      for (int q = 0; q < team; ++q) woke += s.slots[static_cast<std::size_t>(q)].woke;
      if (woke > 0) {
        s.wakes += woke;
        s.sets.add_woken(s.grains, s.neighbours.pairs(), s.neighbours.boundary());
      }
      note_non_finite(s, lowest_non_finite(s, team));
      shared.stop = s.blow_up.detected && !had_blow_up;
      // The last sleeper woke: back to the loops over every grain.
      if (s.sets.dirty()) s.sets.rebuild(s.grains, s.neighbours.pairs(), s.neighbours.boundary());
    }
    sync.wait();  // the lists of the next step are in place
    if (shared.stop) break;
  }
  slot.contacts = work.contacts_evaluated;
  if (tid == 0) shared.work = work;
}

// Above this share of the grains awake over T, the threads a loop over every grain runs on,
// a step with sleepers is faster over every grain than over the lists (docs/performance.md,
// section 4.2: the crossing is near 0.52 on one thread, 0.15-0.25 on two, where the lists'
// loops of fewer than 4,096 items run on one thread).
constexpr double kWalkAllAboveOnOneThread = 0.5;

// Whether a block with sleepers runs its loops over every grain (docs/performance.md,
// section 1.2): `speed.walk_all` is on, more than kWalkAllAboveOnOneThread / T of the grains
// are awake, no sleeper touches anything and no force is applied. A sleeper then has v = 0,
// F = 0 and torque 0, so the kick leaves it where it is (and turns a free spinner as
// turn_spinners does), its pairs and wall contacts do not touch and stay so, and the finish
// passes it over: the run is the run of the lists to the last bit, on the plain loops of
// the all-awake step.
bool walk_every_grain(const WorldState& s) {
  if (!s.speed.walk_all || s.all_awake() || !s.applied_fx.empty()) return false;
  const std::size_t n = s.grains.size();
  const int threads = s.threading.for_items(static_cast<std::int64_t>(n));
  if (static_cast<double>(s.sets.awake().size()) * threads <= kWalkAllAboveOnOneThread * static_cast<double>(n)) return false;
  for (std::size_t k = 0; k < n; ++k)
    if (s.grains.asleep[k] && s.contacts[k] != 0) return false;
  return true;
}

// Steps of one block (up to the next sleep check) on the threads the world's size is worth.
std::int64_t run_block(WorldState& s, std::int64_t steps, bool record_last, bool had_blow_up) {
  const bool walk = walk_every_grain(s);
  const bool all = walk || s.all_awake();
  const std::int64_t biggest =
      all ? static_cast<std::int64_t>(s.grains.size())
          : static_cast<std::int64_t>(std::max({s.sets.awake().size(), s.sets.active().size(), s.sets.active_pairs().size(),
                                                s.sets.active_boundary().size()}));
  const int team = s.threading.for_items(biggest);
  const bool fused = all && team > 1;
  s.reserve_thread_slots(team);
  s.grain_split.start(team);
  s.pair_split.start(team);
  BlockShared shared;
  if (team == 1) {
    block_on_thread(s, TeamSync{}, 0, 1, steps, record_last, had_blow_up, walk, fused, shared);
  } else {
    SpinBarrier barrier(team);
    const TeamSync sync{&barrier};
#pragma omp parallel num_threads(team)
    block_on_thread(s, sync, omp_get_thread_num(), team, steps, record_last, had_blow_up, walk, fused, shared);
  }
  if (fused) {
    s.grain_split.finish();
    note_non_finite(s, lowest_non_finite(s, team));
  }
  shared.work.contacts_evaluated = 0;
  for (int t = 0; t < team; ++t) shared.work.contacts_evaluated += s.slots[static_cast<std::size_t>(t)].contacts;
  s.work += shared.work;
  return shared.done;
}

}  // namespace

std::int64_t advance_steps(WorldState& s, std::int64_t steps, bool record_last) {
  s.step_records.clear();
  // Only a blow-up detected in this call stops it (a world that had one steps on).
  const bool had_blow_up = s.blow_up.detected;
  const auto stopped = [&] { return s.blow_up.detected && !had_blow_up; };
  std::int64_t done = 0;
  while (done < steps && !stopped()) {
    if (s.sets.dirty()) s.sets.rebuild(s.grains, s.neighbours.pairs(), s.neighbours.boundary());
    // Steps up to and including the next sleep check go in one block.
    std::int64_t block = steps - done;
    if (s.speed.sleep) block = std::min(block, s.sleep_check_every - s.step % s.sleep_check_every);
    const bool check_sleep = s.speed.sleep && (s.step + block) % s.sleep_check_every == 0;
    // A sleep decision freezes pairs with the forces of this step: record them.
    const bool record = (record_last && done + block == steps) || check_sleep;
    done += run_block(s, block, record, had_blow_up);
    if (check_sleep && !stopped())
      s.sets.fall_asleep(s.grains, s.neighbours.pairs(), s.neighbours.boundary(),
                         static_cast<std::uint32_t>(std::min<std::int64_t>(s.sleep_delay_steps, 0x7fffffff)),
                         s.intruder_moving);
  }
  return done;
}

void evaluate_first_forces(WorldState& s, bool record) {
  s.reserve_thread_slots(1);
  ThreadSlot& slot = s.slots[0];
  const bool all = s.all_awake();
  const std::size_t first_event = s.events.size();
  s.update_history = false;
  slot.clear_pair_output();
  const std::int64_t n_pairs = pair_count(s, all);
  if (all)
    pair_contacts_range<true>(s, 0, n_pairs, record, slot, s.lanes[0]);
  else
    pair_contacts_range<false>(s, 0, n_pairs, record, slot, s.lanes[0]);
  boundary_contacts_range(s, all, 0, boundary_count(s, all), record, slot);
  s.update_history = true;
  sum_drag(s, all);
  s.finish_intruder(0.0);
  const std::size_t boundary_first = gather_pair_output(s, 1);
  if (!all) {
    if (s.sets.unsorted()) sort_events(s, first_event, boundary_first);
    s.wakes += s.sets.wake_from_events(s.grains, s.events, first_event, s.neighbours.pairs(), s.neighbours.boundary());
  }
  const auto n = static_cast<std::int64_t>(all ? s.grains.size() : s.sets.active().size());
  slot.woke = 0;
  const std::int64_t bad = all ? finish_range<true>(s, 0, 1, 0, n, 0.0, slot.woke) : finish_range<false>(s, 0, 1, 0, n, 0.0, slot.woke);
  if (slot.woke > 0) {
    s.wakes += slot.woke;
    s.sets.add_woken(s.grains, s.neighbours.pairs(), s.neighbours.boundary());
  }
  note_non_finite(s, bad);
}

}  // namespace chainscope::sim
