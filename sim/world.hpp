// The simulated cell: grains, four walls, the kinematic intruder, and one velocity-Verlet
// step (as LIGGGHTS `nve/sphere`; docs/physics.md, section 6) with the basal rule applied
// at the velocity update. Threads (OpenMP) never change results: forces are written per
// contact, then gathered per grain in a fixed order.
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/basal_friction.hpp"
#include "sim/contact_lanes.hpp"
#include "sim/contact_law.hpp"
#include "sim/frame.hpp"
#include "sim/grain_file.hpp"
#include "sim/grain_store.hpp"
#include "sim/intruder_path.hpp"
#include "sim/neighbour_list.hpp"
#include "sim/scene.hpp"
#include "sim/work_split.hpp"

namespace chainscope::sim {

// Why a step could not be trusted (docs/cli.md, section 2): the first offending body,
// lowest index first.
struct BlowUp {
  bool detected = false;
  std::string what;  // "non-finite velocity", "overlap ..."
  std::int64_t body = -1;
  std::int64_t other = 0;   // an overlap's other body: a grain, the intruder (its body index) or a wall id
  bool non_finite = false;  // a non-finite position or velocity, not an overlap
};

class World {
 public:
  // Checks the grains against the cell (InputError naming the grain) and sets up the bodies.
  World(const Scene& scene, const std::vector<GrainInit>& grains, double dt);

  // Intruder at rest at its start (relaxation) or moving from start to end at V0.
  void set_intruder_moving(bool moving) {
    intruder_moving_ = moving;
    lists_dirty_ = true;
    update_intruder();
  }
  // Restart the clock: time 0, step 0 (the end of relaxation).
  void reset_clock();

  // First force evaluation (applies the basal rule, no kick); call once before step().
  void initialize(bool record = true);
  // One velocity-Verlet step. `record`: keep per-contact forces for make_frame().
  void step(bool record);
  // `steps` velocity-Verlet steps, the last one recorded when `record_last`: the same
  // results as as many calls of step(), but an all-awake world on several threads runs the
  // steps up to the next sleep check in one parallel region. Returns the steps done, and
  // step_records() holds one entry per step done. Stops after a step that detects a
  // blow-up (a first one: a world that had one steps on); after a non-finite grain on
  // several threads the grains have also taken the next step's first half kick
  // (step_index() and time() are those of the step that blew up).
  std::int64_t advance(std::int64_t steps, bool record_last);
  // What a step of the last advance() (or step()) left: its time, the drag on the
  // intruder, and where its events end in events().
  struct StepRecord {
    double time;
    double drag_x, drag_y;
    std::size_t events_end;
  };
  const std::vector<StepRecord>& step_records() const { return step_records_; }

  double time() const { return static_cast<double>(step_) * dt_; }
  std::int64_t step_index() const { return step_; }
  double dt() const { return dt_; }
  const BlowUp& blow_up() const { return blow_up_; }

  // The current state as stored in the run file (forces of the last recorded evaluation).
  Frame make_frame(std::size_t index) const;
  // Resultant force of the grains on the intruder at the last evaluation, N.
  double drag_x() const { return drag_x_; }
  double drag_y() const { return drag_y_; }

  // Contact events since the last clear, in a fixed order.
  const std::vector<ContactEvent>& events() const { return events_; }
  void clear_events() { events_.clear(); }

  // True when every awake grain is below v' (held by static friction, or stopped) and none
  // turns faster than `max_speed` (|omega| r, m/s) or, under "stop" and "creep", creeps
  // faster on average (|F_c| creep_time / m).
  bool at_rest(double max_speed) const;
  // A constant in-plane force on a grain (N), added to its contact force F_c on every step
  // from now on (for probes and tests: a grain pushed by a known force).
  void apply_force(std::size_t grain, double fx, double fy);

  const GrainStore& grains() const { return grains_; }
  GrainStore& grains() { return grains_; }
  const WallBox& walls() const { return walls_; }
  const IntruderState& intruder() const { return intruder_; }
  const NeighbourList& neighbours() const { return neighbours_; }
  Bodies bodies() const;
  std::size_t memory_bytes() const;
  double kinetic_energy() const;  // translational + rotational of the grains, J
  std::size_t contact_count() const;
  std::size_t held_count() const;
  // Sleeping (docs/performance.md, section 1.1): grains asleep now, and grain-steps
  // integrated since the start (awake grains summed over steps), for the awake fraction of
  // a run.
  std::size_t asleep_count() const;
  std::int64_t awake_grain_steps() const { return awake_grain_steps_; }
  std::int64_t wake_count() const { return wakes_; }
  // Below this many grains (or pairs) a loop runs on one thread: a parallel region with its
  // barrier costs more than a few thousand items of work (at 256 or 1,024, two threads are
  // slower than one on the sleeping base case; docs/performance.md, section 6). Results are
  // the same either way; tests lower it to run the parallel paths on small scenes.
  static void set_parallel_min(std::int64_t items) { parallel_min_ = items; }
  static std::int64_t parallel_min() { return parallel_min_; }

  // Wakes a sleeping grain (before its state is changed from outside, e.g. by a test).
  void wake(std::size_t grain);

  // The laws in force (for tests and reports).
  const PairLaw& grain_grain_law() const { return grain_grain_; }
  const PairLaw& grain_wall_law() const { return grain_wall_; }
  const PairLaw& grain_intruder_law() const { return grain_intruder_; }
  const BasalLaw& basal_law() const { return basal_; }
  double intruder_mass() const { return intruder_mass_; }

 private:
  void update_intruder();
  // The step in pieces. Each `*_range` does items [begin, end) of its loop (all grains or
  // pairs when All, else the index lists of what is awake) and is called by one thread;
  // the wrappers run one parallel region per loop; steps_in_one_region runs whole steps
  // of an all-awake world in a single region (two barriers a step instead of three regions).
  // The grain loops take the thread's number and the team's size: they walk the range as
  // WorkSplit::walk says.
  template <bool All>
  double kick_range(int tid, int threads, std::int64_t begin, std::int64_t end);
  template <bool All>
  double kick_drift();
  template <bool All>
  void pair_range(std::int64_t begin, std::int64_t end, bool record, std::vector<ContactEvent>& events, BlowUp& blow);
  // The pair loop over the threads it is worth; returns their number (slots to gather).
  template <bool All>
  int pair_forces(bool record);
  template <bool All>
  std::int64_t pair_count() const {
    return All ? static_cast<std::int64_t>(neighbours_.pairs().size()) : static_cast<std::int64_t>(active_pairs_.size());
  }
  void compute_forces(bool record);
  // Boundary pairs [begin, end) of their loop (all when the world is all awake, else the
  // active list); events and blow-ups go to the calling thread's slot. The drag on the
  // intruder is summed afterwards, in pair order, so it does not depend on the split.
  void boundary_range(std::size_t begin, std::size_t end, bool record, std::vector<ContactEvent>& events, BlowUp& blow);
  void sum_drag();
  template <bool All>
  std::int64_t finish_range(int tid, int threads, std::int64_t begin, std::int64_t end, double half_dt, std::int64_t& woke);
  // One piece of a finish range, walked down when Down.
  template <bool All, bool Down>
  std::int64_t finish_piece(std::int64_t begin, std::int64_t end, double half_dt, std::int64_t& woke);
  template <bool All>
  void finish_step(double half_dt);
  void finish(double half_dt);
  void after_finish(std::int64_t bad, std::int64_t woke);
  // One step with a parallel region per loop (any world).
  void step_apart(bool record);
  // Steps of an all-awake world on several threads, in one parallel region with two
  // spinning barriers a step; returns the steps done (fewer after a blow-up, unless the
  // world had one before).
  std::int64_t steps_in_one_region(std::int64_t steps, bool record_last, bool had_blow_up);
  // Per-thread slots for `threads` threads; the same with the pair and boundary loops'
  // outputs emptied; and their gathering (gather_pair_output) in thread order, the serial
  // order, every pair event before every boundary event.
  void reserve_thread_slots(int threads);
  void clear_pair_output(int threads);
  // Over the first `threads` slots: the largest grain displacement^2 of the kick, and the
  // lowest non-finite grain of the finish (the largest int64 if none).
  double largest_displacement2(int threads) const;
  std::int64_t lowest_non_finite(int threads) const;
  // Runs body(thread, begin, end) over items [0, n): one contiguous range per thread (cut by
  // `split`, in thread order) in a parallel region, or the whole range directly on this
  // thread when threads = 1 (an OpenMP region costs about 1.3 us even with one thread on
  // the benchmark machine, against a sleeping step of 30-50 us).
  template <class Body>
  void split_loop(WorkSplit& split, int threads, std::int64_t n, Body&& body);
  std::size_t gather_pair_output(int threads);  // returns where the boundary events start
  // One contact more or less for a grain (atomic: pairs of one grain may be on two threads).
  void count_contact(std::uint32_t grain, int change) {
    std::uint32_t& c = contacts_[grain];
#pragma omp atomic
    c += static_cast<std::uint32_t>(change);
  }
  // Sleeping: the index lists of what must be computed, the wake-ups of this step's
  // contact events, and the periodic decision of who falls asleep.
  void build_active_lists();
  void wake_from_events(std::size_t first_event);
  // Adds a grain that just woke, and what it makes active, to the lists (no full rebuild).
  void add_awake(std::uint32_t grain);
  void add_active(std::uint32_t grain);
  // Events of one step in the order of a run without sleeping (lists grown by add_awake
  // are not sorted).
  void sort_events(std::size_t first, std::size_t boundary_first);
  void fall_asleep();
  // Contacts per grain (grain pairs and boundaries), counted afresh at every neighbour build
  // and kept up where contacts are made and broken: a grain without any has zero contact force, and its
  // gather is skipped (exact: every force slot of a pair that does not touch is zero).
  void count_contacts();
  bool all_awake() const { return awake_.size() == grains_.size(); }
  // Threads for a loop of n items: one below parallel_min(). Every parallel loop gives each
  // of `threads` threads its range, so the team must have exactly that many: with OpenMP's
  // dynamic adjustment on (OMP_DYNAMIC=true) it could get fewer, and the loops run serially.
  static int thread_count(std::int64_t n) {
    return n >= parallel_min_ && !omp_get_dynamic() ? std::min(omp_get_max_threads(), omp_get_thread_limit()) : 1;
  }

  double dt_;
  std::int64_t step_ = 0;
  GrainStore grains_;
  WallBox walls_;
  IntruderState intruder_;
  double intruder_mass_ = 0.0;
  IntruderPath intruder_path_;
  bool intruder_moving_ = false;
  PairLaw grain_grain_, grain_wall_, grain_intruder_;
  BasalLaw basal_;
  inline static std::int64_t parallel_min_ = 4096;
  double max_overlap_ = 0.2;
  Scene::Speed speed_;
  std::int64_t sleep_delay_steps_ = 1;
  // Sleep decisions are taken every this many steps (on a recorded step, so the forces
  // frozen with a sleeping pair are the ones its records show).
  std::int64_t sleep_check_every_ = 128;
  std::vector<std::uint32_t> awake_;          // awake grains, increasing
  std::vector<std::uint32_t> active_;         // awake grains and sleepers with an active pair
  std::vector<std::uint32_t> active_pairs_;   // grain pairs with an awake grain
  std::vector<std::uint32_t> active_boundary_;  // boundary pairs of awake grains, and every intruder pair
  std::vector<std::uint32_t> spinners_;       // sleepers without contacts that still turn
  std::vector<std::uint32_t> contacts_;       // touching pairs and boundaries per grain
  std::vector<std::uint8_t> mark_;            // scratch per grain
  std::vector<std::uint8_t> in_awake_, in_active_;  // membership of awake_ and active_
  std::vector<std::uint8_t> in_active_pair_;        // membership of active_pairs_
  bool lists_dirty_ = true;
  bool lists_unsorted_ = false;  // grown by add_awake since the last full build
  std::int64_t awake_grain_steps_ = 0;
  std::int64_t wakes_ = 0;
  NeighbourList neighbours_;
  bool update_history_ = true;
  double drag_x_ = 0.0, drag_y_ = 0.0;
  std::vector<ContactEvent> events_;
  std::vector<StepRecord> step_records_;
  // What each thread of a parallel loop reports, on cache lines of its own: a line that
  // two cores write in turn crosses between them each time (0.07-0.27 us on the benchmark
  // machine).
  struct alignas(64) ThreadSlot {
    std::vector<ContactEvent> events;  // the pair loop's events, in pair order
    BlowUp blow;
    std::vector<ContactEvent> boundary_events;  // the boundary loop's, in pair order
    BlowUp boundary_blow;
    double max_disp2 = 0.0;  // largest grain displacement^2 of the thread's kick range
    std::int64_t bad = 0;    // lowest non-finite grain of the thread's finish range
    std::int64_t woke = 0;   // sleepers woken in the thread's finish range
    // Empties the pair outputs, writing only what is not empty already: then in a step
    // without events the lines that the other threads read stay in every cache.
    void clear_pair_output() {
      if (!events.empty()) events.clear();
      if (blow.detected) blow.detected = false;
      if (!boundary_events.empty()) boundary_events.clear();
      if (boundary_blow.detected) boundary_blow.detected = false;
    }
  };
  std::vector<ThreadSlot> slots_;
  std::vector<ContactLanes> lanes_;  // the pair loop's contact lanes, one block per thread
  // How the grain loops (kick and finish: the same ranges, so each core keeps its grains
  // in its cache) and the pair loop are split among threads, following their speed.
  enum { kGrainSplit, kPairSplit };
  WorkSplit split_[2];
  BlowUp blow_up_;
  std::vector<double> applied_fx_, applied_fy_;  // apply_force(); empty when none was applied
};

}  // namespace chainscope::sim
