#include "sim/world.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/contact_lanes.hpp"
#include "sim/errors.hpp"
#include "sim/half_kick_drift.hpp"
#include "sim/spin_barrier.hpp"
#include "sim/step_count.hpp"

namespace chainscope::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Lowest-index offender wins, so the report does not depend on the thread count.
void note_blow_up(BlowUp& b, std::string what, std::int64_t body, std::int64_t other, bool non_finite = false) {
  if (b.detected && b.body <= body) return;
  b.detected = true;
  b.what = std::move(what);
  b.body = body;
  b.other = other;
  b.non_finite = non_finite;
}

// Overlap of a grain (centre x, y, radius r) with a wall, and the unit normal from the
// grain towards the wall.
double wall_overlap(const WallBox& w, std::int32_t wall, double x, double y, double r, double& nx, double& ny) {
  switch (wall) {
    case kWallLeft: nx = -1.0; ny = 0.0; return r - (x - w.xmin);
    case kWallRight: nx = 1.0; ny = 0.0; return r - (w.xmax - x);
    case kWallBottom: nx = 0.0; ny = -1.0; return r - (y - w.ymin);
    default: nx = 0.0; ny = 1.0; return r - (w.ymax - y);
  }
}

}  // namespace

World::World(const Scene& scene, const std::vector<GrainInit>& grains, double dt)
    : dt_(dt), neighbours_(scene.run.skin) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InputError(fmt::format("run.dt = {} must be a positive number of seconds", dt));
  walls_ = {-0.5 * scene.cell.width, 0.5 * scene.cell.width, -0.5 * scene.cell.height, 0.5 * scene.cell.height};
  const Material& gm = scene.material(scene.grains.material);
  const Material& wm = scene.material(scene.walls.material);
  const Material& im = scene.material(scene.intruder.material);
  grain_grain_ = PairLaw::from(gm, gm, scene.contacts.grain_grain.restitution, scene.contacts.grain_grain.friction);
  grain_wall_ = PairLaw::from(gm, wm, scene.contacts.grain_wall.restitution, scene.contacts.grain_wall.friction);
  grain_intruder_ = PairLaw::from(gm, im, scene.contacts.grain_intruder.restitution, scene.contacts.grain_intruder.friction);
  const double s = scene.basal.scale;
  basal_.dynamic_force = s * scene.basal.grain_dynamic * scene.basal.gravity;
  basal_.static_force = s * scene.basal.grain_static * scene.basal.gravity;
  basal_.threshold_speed = scene.basal.threshold_speed;
  basal_.rule = scene.basal.rule;
  basal_.creep_time = scene.basal.rule == BasalRule::kStop ? dt : scene.basal.creep_time;
  max_overlap_ = scene.run.max_overlap;
  speed_ = scene.speed;
  grain_grain_.frictionless_skip = grain_wall_.frictionless_skip = grain_intruder_.frictionless_skip =
      speed_.frictionless_skip;
  sleep_delay_steps_ = interval_steps(speed_.sleep_delay, dt);

  const std::size_t n = grains.size();
  grains_.resize(n);
  const double h = scene.grains.thickness;
  for (std::size_t k = 0; k < n; ++k) {
    const GrainInit& gi = grains[k];
    if (!(gi.r > 0.0) || !std::isfinite(gi.x) || !std::isfinite(gi.y))
      throw InputError(fmt::format("grain {}: position ({}, {}) and radius {} must be finite with r > 0", k, gi.x, gi.y, gi.r));
    if (gi.x <= walls_.xmin || gi.x >= walls_.xmax || gi.y <= walls_.ymin || gi.y >= walls_.ymax)
      throw InputError(fmt::format("grain {} at ({}, {}) m lies outside the cell [{}, {}] x [{}, {}] m", k, gi.x, gi.y,
                                   walls_.xmin, walls_.xmax, walls_.ymin, walls_.ymax));
    grains_.x[k] = gi.x;
    grains_.y[k] = gi.y;
    grains_.vx[k] = gi.vx;
    grains_.vy[k] = gi.vy;
    grains_.omega[k] = gi.omega;
    grains_.radius[k] = gi.r;
    const double m = gm.density * kPi * gi.r * gi.r * h;  // disk, m = rho pi r^2 h
    grains_.mass[k] = m;
    grains_.inv_mass[k] = 1.0 / m;
    grains_.inv_inertia[k] = 2.0 / (m * gi.r * gi.r);  // I = m r^2 / 2
  }

  intruder_.present = scene.intruder.enabled;
  if (intruder_.present) {
    intruder_.body = static_cast<std::int32_t>(n);
    intruder_.radius = 0.5 * scene.intruder.diameter;
    intruder_mass_ = im.density * kPi * intruder_.radius * intruder_.radius * scene.intruder.thickness;
    intruder_path_ = IntruderPath::from(scene.intruder);
  }
  update_intruder();
}

void World::reset_clock() { step_ = 0; update_intruder(); }

void World::update_intruder() {
  if (!intruder_.present) return;
  const IntruderPath::State p = intruder_path_.at(intruder_moving_ ? time() : 0.0);
  const bool moving = intruder_moving_ && p.moving;
  intruder_.vx = moving ? intruder_path_.speed * intruder_path_.dir_x : 0.0;
  intruder_.vy = moving ? intruder_path_.speed * intruder_path_.dir_y : 0.0;
  intruder_.x = p.x;
  intruder_.y = p.y;
}

void World::initialize(bool record) {
  blow_up_ = {};
  update_intruder();
  neighbours_.build(grains_, walls_, intruder_);
  count_contacts();
  // Every grain starts awake.
  std::fill(grains_.asleep.begin(), grains_.asleep.end(), 0);
  std::fill(grains_.still_steps.begin(), grains_.still_steps.end(), 0);
  build_active_lists();
  // As LAMMPS' setup: forces of the initial state without advancing the shear history.
  update_history_ = false;
  compute_forces(record);
  update_history_ = true;
  finish(0.0);
}

template <bool All>
double World::kick_range(int tid, int threads, std::int64_t begin, std::int64_t end) {
  GrainStore& g = grains_;
  const HalfKickDriftArrays arrays{.x = g.x.data(),
                                   .y = g.y.data(),
                                   .vx = g.vx.data(),
                                   .vy = g.vy.data(),
                                   .omega = g.omega.data(),
                                   .angle = g.angle.data(),
                                   .fx = g.fx.data(),
                                   .fy = g.fy.data(),
                                   .torque = g.torque.data(),
                                   .inv_mass = g.inv_mass.data(),
                                   .inv_inertia = g.inv_inertia.data(),
                                   .x_ref = g.x_ref.data(),
                                   .y_ref = g.y_ref.data()};
  double max_disp2 = 0.0;
  WorkSplit::walk(tid, threads, begin, end, [&](std::int64_t b, std::int64_t e, bool down) {
    max_disp2 = std::max(max_disp2, half_kick_drift(arrays, All ? nullptr : awake_.data(), b, e, 0.5 * dt_, dt_, down));
  });
  return max_disp2;
}

template <bool All>
double World::kick_drift() {
  const std::int64_t n = All ? static_cast<std::int64_t>(grains_.size()) : static_cast<std::int64_t>(awake_.size());
  const int threads = thread_count(n);
  reserve_thread_slots(threads);
  split_loop(split_[kGrainSplit], threads, n, [&](int tid, std::int64_t begin, std::int64_t end) {
    slots_[static_cast<std::size_t>(tid)].max_disp2 = kick_range<All>(tid, threads, begin, end);
  });
  const double max_disp2 = largest_displacement2(threads);
  // Sleeping free spinners turn on: the same update as an awake held grain with no torque.
  if (!All)
    for (const std::uint32_t k : spinners_)
      if (grains_.asleep[k]) grains_.angle[k] += dt_ * grains_.omega[k];
  return max_disp2;
}

void World::step(bool record) { advance(1, record); }

std::int64_t World::advance(std::int64_t steps, bool record_last) {
  step_records_.clear();
  const auto n = static_cast<std::int64_t>(grains_.size());
  // Only a blow-up detected in this call stops it (step() steps on regardless).
  const bool had_blow_up = blow_up_.detected;
  const auto stopped = [&] { return blow_up_.detected && !had_blow_up; };
  std::int64_t done = 0;
  while (done < steps && !stopped()) {
    if (lists_dirty_) build_active_lists();
    // Steps up to and including the next sleep check go in one block.
    std::int64_t block = steps - done;
    if (speed_.sleep) block = std::min(block, sleep_check_every_ - step_ % sleep_check_every_);
    const bool check_sleep = speed_.sleep && (step_ + block) % sleep_check_every_ == 0;
    // A sleep decision freezes pairs with the forces of this step: record them.
    const bool record = (record_last && done + block == steps) || check_sleep;
    if (all_awake() && thread_count(n) > 1) {
      done += steps_in_one_region(block, record, had_blow_up);
    } else {
      for (std::int64_t k = 0; k < block && !stopped(); ++k, ++done) {
        step_apart(record && k + 1 == block);
        step_records_.push_back({time(), drag_x_, drag_y_, events_.size()});
      }
    }
    if (check_sleep && !stopped()) fall_asleep();
  }
  return done;
}

void World::step_apart(bool record) {
  if (lists_dirty_) build_active_lists();
  const double max_disp2 = all_awake() ? kick_drift<true>() : kick_drift<false>();
  awake_grain_steps_ += static_cast<std::int64_t>(awake_.size());
  ++step_;
  update_intruder();
  if (!speed_.skin_rebuild || neighbours_.needs_rebuild(grains_, intruder_, max_disp2)) {
    neighbours_.build(grains_, walls_, intruder_);
    count_contacts();
    build_active_lists();
  }
  compute_forces(record);
  finish(0.5 * dt_);
}

std::int64_t World::steps_in_one_region(std::int64_t steps, bool record_last, bool had_blow_up) {
  const auto n = static_cast<std::int64_t>(grains_.size());
  const int threads = thread_count(n);
  reserve_thread_slots(threads);
  WorkSplit& grain_split = split_[kGrainSplit];
  WorkSplit& pair_split = split_[kPairSplit];
  grain_split.start(threads);
  pair_split.start(threads);
  const double h = 0.5 * dt_;
  // Written by thread 0 before barrier B, read by every thread after it.
  bool rebuild_anyway = false;
  std::int64_t done = 0;
  SpinBarrier barrier(threads);
  // A step: [kick, bookkeeping] B [pairs] C [finish, next kick]. The finish and the next
  // kick of a thread take the same grains, and no thread reads another's grains between C
  // and B, so the step needs only two barriers.
#pragma omp parallel num_threads(threads)
  {
    const int tid = omp_get_thread_num();
    const auto t = static_cast<std::size_t>(tid);
    ThreadSlot& slot = slots_[t];
    std::int64_t begin, end;
    // The grain split balances what each thread does between barriers C and B: its finish
    // and kick, and on thread 0 the gathering and the bookkeeping too.
    double start = omp_get_wtime();
    grain_split.range(tid, n, begin, end);
    slot.max_disp2 = kick_range<true>(tid, threads, begin, end);
    for (std::int64_t s = 0; s < steps; ++s) {
      const bool record = record_last && s + 1 == steps;
      if (tid == 0) {
        awake_grain_steps_ += n;
        ++step_;
        update_intruder();
        // The first build, the intruder's motion, or rebuilds every step.
        rebuild_anyway = !speed_.skin_rebuild || neighbours_.needs_rebuild(grains_, intruder_, 0.0);
      }
      grain_split.record(tid, omp_get_wtime() - start);
      // Barrier B: every kick is done, so is the bookkeeping of the step.
      barrier.wait();
      if (s > 0 && !had_blow_up && lowest_non_finite(threads) != std::numeric_limits<std::int64_t>::max()) {
        // The last finish left a non-finite grain: that step is the last one. This step's
        // first half kick has run by now; only its count is taken back.
        if (tid == 0) {
          awake_grain_steps_ -= n;
          --step_;
          update_intruder();
        }
        break;
      }
      // Every thread has recorded its finish and kick, and nobody reads the split before C.
      if (tid == 0) grain_split.finish();
      if (rebuild_anyway || neighbours_.moved_too_far(largest_displacement2(threads))) {
#pragma omp single
        {
          neighbours_.build(grains_, walls_, intruder_);
          count_contacts();
          build_active_lists();
        }
      }
      // Pairs, then the boundary pairs of the thread's own grains. (Done on one thread, the
      // boundary pairs would make it read, in every step, the lines the other thread writes
      // in its kick, and that kick would take about 1.3x longer.)
      start = omp_get_wtime();
      slot.clear_pair_output();
      std::int64_t pb, pe;
      pair_split.range(tid, pair_count<true>(), pb, pe);
      pair_range<true>(pb, pe, record, slot.events, slot.blow);
      const HotArray<std::uint32_t>& own = neighbours_.boundary().grain_begin;
      boundary_range(own[static_cast<std::size_t>(begin)], own[static_cast<std::size_t>(end)], record,
                     slot.boundary_events, slot.boundary_blow);
      pair_split.record(tid, omp_get_wtime() - start);
      // Barrier C: every force is known. Every thread reaches the same verdict on a blow-up
      // in the pairs from the same slots: this step is then finished and the last one.
      barrier.wait();
      start = omp_get_wtime();
      bool blew = false;
      for (int q = 0; q < threads; ++q)
        blew = blew || slots_[static_cast<std::size_t>(q)].blow.detected || slots_[static_cast<std::size_t>(q)].boundary_blow.detected;
      blew = blew && !had_blow_up;
      if (tid == 0) {
        // Nobody reads the pair split or the slots' pair output before B.
        pair_split.finish();
        gather_pair_output(threads);
        sum_drag();
        step_records_.push_back({time(), drag_x_, drag_y_, events_.size()});
        ++done;
      }
      grain_split.range(tid, n, begin, end);
      std::int64_t woke = 0;  // nobody sleeps here
      slot.bad = finish_range<true>(tid, threads, begin, end, h, woke);
      if (blew || s + 1 == steps) {
        grain_split.record(tid, omp_get_wtime() - start);
        break;
      }
      slot.max_disp2 = kick_range<true>(tid, threads, begin, end);
    }
  }
  grain_split.finish();
  after_finish(lowest_non_finite(threads), 0);
  return done;
}

void World::compute_forces(bool record) {
  const std::size_t first_event = events_.size();
  const int threads = all_awake() ? pair_forces<true>(record) : pair_forces<false>(record);
  const std::size_t boundary_count = all_awake() ? neighbours_.boundary().size() : active_boundary_.size();
  boundary_range(0, boundary_count, record, slots_[0].boundary_events, slots_[0].boundary_blow);
  sum_drag();
  const std::size_t boundary_event = gather_pair_output(threads);
  if (!all_awake()) {
    if (lists_unsorted_) sort_events(first_event, boundary_event);
    wake_from_events(first_event);
  }
}

void World::count_contacts() {
  const GrainPairs& p = neighbours_.pairs();
  const BoundaryPairs& bp = neighbours_.boundary();
  contacts_.assign(grains_.size(), 0);
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.touching[k]) {
      ++contacts_[p.i[k]];
      ++contacts_[p.j[k]];
    }
  for (std::size_t k = 0; k < bp.size(); ++k)
    if (bp.touching[k]) ++contacts_[bp.grain[k]];
}

void World::sort_events(std::size_t first, std::size_t boundary_first) {
  const auto by_pair = [](const ContactEvent& a, const ContactEvent& b) {
    return a.body_a != b.body_a ? a.body_a < b.body_a : a.body_b < b.body_b;
  };
  std::sort(events_.begin() + static_cast<std::ptrdiff_t>(first),
            events_.begin() + static_cast<std::ptrdiff_t>(boundary_first), by_pair);
  std::sort(events_.begin() + static_cast<std::ptrdiff_t>(boundary_first), events_.end(), by_pair);
}

template <bool All>
void World::pair_range(std::int64_t begin, std::int64_t end, bool record, std::vector<ContactEvent>& ev, BlowUp& blow) {
  GrainStore& g = grains_;
  GrainPairs& p = neighbours_.pairs();
  const std::uint32_t* __restrict list = active_pairs_.data();
  const PairLaw law = grain_grain_;
  const double max_overlap = max_overlap_;
  const double now = time();
  const std::int64_t step_now = step_;
  const bool update_history = update_history_;
  // Setup evaluation (initialize): forces from the history as it is, not advanced.
  const double history_dt = update_history ? dt_ : 0.0;
  const double* __restrict x = g.x.data();
  const double* __restrict y = g.y.data();
  const double* __restrict vx = g.vx.data();
  const double* __restrict vy = g.vy.data();
  const double* __restrict om = g.omega.data();
  const double* __restrict rad = g.radius.data();
  const std::uint32_t* __restrict pi = p.i.data();
  const std::uint32_t* __restrict pj = p.j.data();
  const double* __restrict rstar = p.r_star.data();
  const double* __restrict mstar = p.m_star.data();
  std::uint8_t* __restrict touching = p.touching.data();
  ShearHistory* __restrict history = p.history.data();
  double* __restrict pfx = p.fx.data();
  double* __restrict pfy = p.fy.data();
  double* __restrict pti = p.torque_i.data();
  double* __restrict ptj = p.torque_j.data();
  // Blocks of pairs in three passes: (1) the distance test, contact events, and the
  // touching pairs' inputs gathered into lanes; (2) the contact law on the lanes;
  // (3) the results scattered to the pairs. Every pair gets the same operations, in the
  // same order, as in one scalar loop.
  ContactLanes& l = lanes_[static_cast<std::size_t>(omp_get_thread_num())];
  for (std::int64_t block = begin; block < end; block += ContactLanes::kSize) {
    const std::int64_t block_end = std::min<std::int64_t>(end, block + ContactLanes::kSize);
    int c = 0;
    for (std::int64_t q = block; q < block_end; ++q) {
      const std::int64_t k = All ? q : list[q];
      const std::uint32_t a = pi[k], b = pj[k];
      const double dx = x[b] - x[a], dy = y[b] - y[a];
      const double d2 = dx * dx + dy * dy;
      const double rs = rad[a] + rad[b];
      if (d2 >= rs * rs) {
        if (touching[k]) {
          ev.push_back({now, step_now, ContactEventKind::kBroken, a, static_cast<std::int32_t>(b)});
          count_contact(a, -1);
          count_contact(b, -1);
          touching[k] = 0;
          history[k] = {};
          pfx[k] = pfy[k] = pti[k] = ptj[k] = 0.0;
        }
        if (record) p.normal_force[k] = p.tangential_force[k] = 0.0f;
        continue;
      }
      if (!touching[k]) {
        ev.push_back({now, step_now, ContactEventKind::kMade, a, static_cast<std::int32_t>(b)});
        count_contact(a, 1);
        count_contact(b, 1);
        touching[k] = 1;
      }
      l.pair[c] = static_cast<std::uint32_t>(k);
      l.dx[c] = dx;
      l.dy[c] = dy;
      l.d2[c] = d2;
      l.r_sum[c] = rs;
      l.ra[c] = rad[a];
      l.rb[c] = rad[b];
      l.dvx[c] = vx[a] - vx[b];
      l.dvy[c] = vy[a] - vy[b];
      l.om_a[c] = om[a];
      l.om_b[c] = om[b];
      l.r_star[c] = rstar[k];
      l.m_star[c] = mstar[k];
      l.hx[c] = history[k].x;
      l.hy[c] = history[k].y;
      ++c;
    }
    if (c == 0) continue;
    l.count = c;
    contact_lanes(law, l, history_dt);
    for (c = 0; c < l.count; ++c) {
      const std::uint32_t k = l.pair[c];
      if (update_history) history[k] = {l.hx[c], l.hy[c]};
      pfx[k] = l.fx[c];
      pfy[k] = l.fy[c];
      pti[k] = l.torque_a[c];
      ptj[k] = l.torque_b[c];
      if (record) {
        p.normal_force[k] = static_cast<float>(std::max(0.0, l.fn[c]));
        p.tangential_force[k] = static_cast<float>(-l.ft[c]);
      }
      const double r_min = std::min(l.ra[c], l.rb[c]);
      if (l.overlap[c] > max_overlap * r_min) {
        const std::uint32_t a = pi[k], b = pj[k];
        note_blow_up(blow, fmt::format("overlap of grains {} and {} is {:.3g} of the smaller radius (limit run.max_overlap = {})",
                                       a, b, l.overlap[c] / r_min, max_overlap),
                     a, b);
      }
    }
  }
}

template <bool All>
int World::pair_forces(bool record) {
  const std::int64_t m = pair_count<All>();
  const int threads = thread_count(m);
  clear_pair_output(threads);
  // Contiguous ranges in thread order: concatenating the per-thread event lists gives the
  // serial order for any thread count and any split.
  split_loop(split_[kPairSplit], threads, m, [&](int tid, std::int64_t begin, std::int64_t end) {
    const auto t = static_cast<std::size_t>(tid);
    pair_range<All>(begin, end, record, slots_[t].events, slots_[t].blow);
  });
  return threads;
}

template <class Body>
void World::split_loop(WorkSplit& split, int threads, std::int64_t n, Body&& body) {
  if (threads == 1) {
    body(0, 0, n);
    return;
  }
  split.start(threads);
#pragma omp parallel num_threads(threads)
  {
    const int tid = omp_get_thread_num();
    const double start = omp_get_wtime();
    std::int64_t begin, end;
    split.range(tid, n, begin, end);
    body(tid, begin, end);
    split.record(tid, omp_get_wtime() - start);
  }
  split.finish();
}

void World::reserve_thread_slots(int threads) {
  if (slots_.size() < static_cast<std::size_t>(threads)) {
    slots_.resize(static_cast<std::size_t>(threads));
    lanes_.resize(static_cast<std::size_t>(threads));
  }
}

void World::clear_pair_output(int threads) {
  reserve_thread_slots(threads);
  for (int t = 0; t < threads; ++t) {
    slots_[static_cast<std::size_t>(t)].clear_pair_output();
  }
}

double World::largest_displacement2(int threads) const {
  double max_disp2 = 0.0;
  for (int t = 0; t < threads; ++t) max_disp2 = std::max(max_disp2, slots_[static_cast<std::size_t>(t)].max_disp2);
  return max_disp2;
}

std::int64_t World::lowest_non_finite(int threads) const {
  std::int64_t bad = std::numeric_limits<std::int64_t>::max();
  for (int t = 0; t < threads; ++t) bad = std::min(bad, slots_[static_cast<std::size_t>(t)].bad);
  return bad;
}

std::size_t World::gather_pair_output(int threads) {
  const auto gather = [&](const std::vector<ContactEvent>& e, const BlowUp& b) {
    events_.insert(events_.end(), e.begin(), e.end());
    if (b.detected) note_blow_up(blow_up_, b.what, b.body, b.other, b.non_finite);
  };
  for (int t = 0; t < threads; ++t) gather(slots_[static_cast<std::size_t>(t)].events, slots_[static_cast<std::size_t>(t)].blow);
  const std::size_t boundary_first = events_.size();
  for (int t = 0; t < threads; ++t)
    gather(slots_[static_cast<std::size_t>(t)].boundary_events, slots_[static_cast<std::size_t>(t)].boundary_blow);
  return boundary_first;
}

void World::sum_drag() {
  const BoundaryPairs& bp = neighbours_.boundary();
  const bool all = all_awake();
  const std::size_t count = all ? bp.size() : active_boundary_.size();
  drag_x_ = drag_y_ = 0.0;
  for (std::size_t q = 0; q < count; ++q) {
    const std::size_t k = all ? q : active_boundary_[q];
    if (bp.other[k] >= 0 && bp.touching[k]) {
      drag_x_ -= bp.fx[k];
      drag_y_ -= bp.fy[k];
    }
  }
}

void World::boundary_range(std::size_t begin, std::size_t end, bool record, std::vector<ContactEvent>& ev, BlowUp& blow) {
  GrainStore& g = grains_;
  BoundaryPairs& bp = neighbours_.boundary();
  const double now = time();
  const double inv_mass_intruder = intruder_mass_ > 0.0 ? 1.0 / intruder_mass_ : 0.0;
  const bool all = all_awake();
  for (std::size_t q = begin; q < end; ++q) {
    const std::size_t k = all ? q : active_boundary_[q];
    const std::uint32_t a = bp.grain[k];
    const std::int32_t other = bp.other[k];
    const double r = g.radius[a];
    double overlap, nx, ny, vbx = 0.0, vby = 0.0, r_star, m_star;
    const PairLaw* law;
    if (other >= 0) {  // the intruder
      const double dx = intruder_.x - g.x[a], dy = intruder_.y - g.y[a];
      const double d = std::sqrt(dx * dx + dy * dy);
      overlap = r + intruder_.radius - d;
      nx = dx / d;
      ny = dy / d;
      vbx = intruder_.vx;
      vby = intruder_.vy;
      r_star = r * intruder_.radius / (r + intruder_.radius);
      m_star = 1.0 / (g.inv_mass[a] + inv_mass_intruder);
      law = &grain_intruder_;
    } else {  // a wall: infinite radius and mass, R* = r, m* = m
      overlap = wall_overlap(walls_, other, g.x[a], g.y[a], r, nx, ny);
      r_star = r;
      m_star = g.mass[a];
      law = &grain_wall_;
    }
    if (overlap <= 0.0) {
      if (bp.touching[k]) {
        ev.push_back({now, step_, ContactEventKind::kBroken, a, other});
        count_contact(a, -1);
        bp.touching[k] = 0;
        bp.history[k] = {};
        bp.fx[k] = bp.fy[k] = bp.torque[k] = 0.0;
      }
      if (record) bp.normal_force[k] = bp.tangential_force[k] = 0.0f;
      continue;
    }
    if (!bp.touching[k]) {
      ev.push_back({now, step_, ContactEventKind::kMade, a, other});
      count_contact(a, 1);
      bp.touching[k] = 1;
    }
    const double dvx = g.vx[a] - vbx, dvy = g.vy[a] - vby;
    const double ca = r - 0.5 * overlap;
    ContactKinematics kin{overlap, nx, ny, dvx * nx + dvy * ny, -dvx * ny + dvy * nx + g.omega[a] * ca, r_star, m_star};
    ShearHistory hist = bp.history[k];
    const ContactForce f = evaluate_contact(*law, kin, hist, update_history_ ? dt_ : 0.0);
    if (update_history_) bp.history[k] = hist;
    const double fx = -f.normal * nx - f.tangential * ny;
    const double fy = -f.normal * ny + f.tangential * nx;
    bp.fx[k] = fx;
    bp.fy[k] = fy;
    bp.torque[k] = ca * f.tangential;
    if (record) {
      bp.normal_force[k] = static_cast<float>(std::max(0.0, f.normal));
      bp.tangential_force[k] = static_cast<float>(-f.tangential);
    }
    if (overlap > max_overlap_ * r)
      note_blow_up(blow, fmt::format("overlap of grain {} with {} is {:.3g} of its radius (limit run.max_overlap = {})", a,
                                         other >= 0 ? std::string("the intruder") : fmt::format("wall {}", other), overlap / r,
                                         max_overlap_),
                   a, other);
  }
}

void World::finish(double h) {
  if (all_awake())
    finish_step<true>(h);
  else
    finish_step<false>(h);
}

// Second half kick of grains [begin, end) of the list (with the basal rule and the sleep
// tests). Returns the lowest grain with a non-finite state (or the largest int64); adds
// the sleepers that woke to `woke`.
template <bool All>
std::int64_t World::finish_range(int tid, int threads, std::int64_t begin, std::int64_t end, double h, std::int64_t& woke) {
  std::int64_t bad = std::numeric_limits<std::int64_t>::max();
  WorkSplit::walk(tid, threads, begin, end, [&](std::int64_t b, std::int64_t e, bool down) {
    bad = std::min(bad, down ? finish_piece<All, true>(b, e, h, woke) : finish_piece<All, false>(b, e, h, woke));
  });
  return bad;
}

template <bool All, bool Down>
std::int64_t World::finish_piece(std::int64_t begin, std::int64_t end, double h, std::int64_t& woke) {
  GrainStore& g = grains_;
  const GrainPairs& p = neighbours_.pairs();
  const BoundaryPairs& bp = neighbours_.boundary();
  const std::uint32_t* __restrict list = active_.data();
  const BasalLaw basal = basal_;
  const bool basal_on = basal.enabled();
  const bool basal_work = basal_on || !speed_.basal_skip;
  const bool sleep_on = speed_.sleep;
  const double still_speed = speed_.sleep_speed;
  const double delay = speed_.sleep_delay;
  const bool coulomb = basal.rule == BasalRule::kCoulomb;
  // A grain below v' is still (and a sleeper stays asleep) while its contact force per unit
  // mass stays at or below this: "coulomb", mu_s g (it is held); "stop" and "creep", the
  // sleep creep speed over the creep time (docs/physics.md, section 6.4).
  const double still_load = coulomb ? basal.static_force : speed_.sleep_creep_speed / basal.creep_time;
  // Velocity of a grain below v' at the end of the step, per unit (F_c + F_b) / m.
  const double stop_kick = basal.stop_kick(dt_);
  const bool applied = !applied_fx_.empty();
  const double* __restrict afx = applied_fx_.data();
  const double* __restrict afy = applied_fy_.data();
  std::int64_t bad = std::numeric_limits<std::int64_t>::max();
  const std::uint32_t* __restrict first = p.first_begin.data();
  const std::uint32_t* __restrict second = p.second_begin.data();
  const std::uint32_t* __restrict second_pair = p.second_pair.data();
  const std::uint32_t* __restrict bbegin = bp.grain_begin.data();
  const std::uint32_t* __restrict touches = contacts_.data();
  const double* __restrict pfx = p.fx.data();
  const double* __restrict pfy = p.fy.data();
  const double* __restrict pti = p.torque_i.data();
  const double* __restrict ptj = p.torque_j.data();
  const double* __restrict bfx = bp.fx.data();
  const double* __restrict bfy = bp.fy.data();
  const double* __restrict btq = bp.torque.data();
  const double* __restrict mass = g.mass.data();
  const double* __restrict im = g.inv_mass.data();
  const double* __restrict ii = g.inv_inertia.data();
  const double* __restrict rad = g.radius.data();
  double* __restrict vx = g.vx.data();
  double* __restrict vy = g.vy.data();
  double* __restrict om = g.omega.data();
  double* __restrict gfx = g.fx.data();
  double* __restrict gfy = g.fy.data();
  double* __restrict cfx = g.cfx.data();
  double* __restrict cfy = g.cfy.data();
  double* __restrict torque = g.torque.data();
  std::uint8_t* __restrict held_flag = g.held.data();
  std::uint8_t* __restrict asleep = g.asleep.data();
  std::uint32_t* __restrict still_steps = g.still_steps.data();
  for (std::int64_t i = 0; i < end - begin; ++i) {
    const std::int64_t q = Down ? end - 1 - i : begin + i;
    const std::int64_t k = All ? q : list[q];
    // Gather in a fixed order: pairs where the grain is first, then second, then boundaries.
    // Sleeping pairs keep the forces they had when they fell asleep.
    double fx = 0.0, fy = 0.0, tq = 0.0;
    if (touches[k] != 0) {
      for (std::uint32_t s = first[k]; s < first[k + 1]; ++s) {
        fx += pfx[s];
        fy += pfy[s];
        tq += pti[s];
      }
      for (std::uint32_t s = second[k]; s < second[k + 1]; ++s) {
        const std::uint32_t c = second_pair[s];
        fx -= pfx[c];
        fy -= pfy[c];
        tq += ptj[c];
      }
      for (std::uint32_t s = bbegin[k]; s < bbegin[k + 1]; ++s) {
        fx += bfx[s];
        fy += bfy[s];
        tq += btq[s];
      }
    }
    if (applied) {
      fx += afx[k];
      fy += afy[k];
    }
    cfx[k] = fx;
    cfy[k] = fy;
    if (!All && asleep[k]) {
      // A sleeper next to awake grains stays asleep while its load stays below the still
      // load (static friction holds it, or it would creep slower than the sleep creep
      // speed) and its torque could not turn it past the still speed within the sleep
      // delay; else it wakes and takes this step as an awake grain (its v = omega = 0 are exact).
      const double limit = still_load * mass[k];
      const bool holds = basal_on && fx * fx + fy * fy <= limit * limit;
      const bool turns = std::fabs(tq) * ii[k] * rad[k] * delay > still_speed;
      if (holds && !turns) continue;
      asleep[k] = 0;
      still_steps[k] = 0;
      ++woke;
    }
    torque[k] = tq;
    bool held = false;
    if (basal_work) {
      const BasalOutcome o = apply_basal(basal, mass[k], vx[k], vy[k], fx, fy);
      fx = o.fx;
      fy = o.fy;
      held = basal_on && o.held;
    }
    gfx[k] = fx;
    gfy[k] = fy;
    held_flag[k] = held;
    if (held) {
      // "coulomb": F = 0 and stop_kick = 0, so v = 0 exactly; "stop", "creep": stopped, then
      // kicked so that the next half kick gives (F_c + F_b) creep_time / m.
      vx[k] = 0.0;
      vy[k] = 0.0;
      vx[k] += stop_kick * fx * im[k];
      vy[k] += stop_kick * fy * im[k];
    } else {
      vx[k] += h * fx * im[k];
      vy[k] += h * fy * im[k];
    }
    om[k] += h * tq * ii[k];
    if (sleep_on) {
      // Still: held, and neither turning nor pushed to turn faster than the still speed; or
      // held with no contact load at all (a free spinner: only its angle changes, exactly).
      // Under "stop" and "creep" a still grain's mean creep speed is at most the sleep creep
      // speed too ("coulomb": held grains do not move, and a held grain has F = 0).
      const double limit = still_load * mass[k];
      const bool creeps = !coulomb && cfx[k] * cfx[k] + cfy[k] * cfy[k] > limit * limit;
      const bool unloaded = tq == 0.0 && cfx[k] == 0.0 && cfy[k] == 0.0;
      const bool still = held && !creeps && (unloaded || (std::fabs(om[k]) * rad[k] <= still_speed &&
                                                          std::fabs(tq) * ii[k] * rad[k] * delay <= still_speed));
      still_steps[k] = still ? std::min<std::uint32_t>(still_steps[k] + 1, 0x7fffffffu) : 0u;
    }
    if (!std::isfinite(vx[k] + vy[k] + om[k])) bad = std::min(bad, k);
  }
  return bad;
}

template <bool All>
void World::finish_step(double h) {
  const std::int64_t n = All ? static_cast<std::int64_t>(grains_.size()) : static_cast<std::int64_t>(active_.size());
  const int threads = thread_count(n);
  reserve_thread_slots(threads);
  split_loop(split_[kGrainSplit], threads, n, [&](int tid, std::int64_t begin, std::int64_t end) {
    const auto t = static_cast<std::size_t>(tid);
    slots_[t].woke = 0;
    slots_[t].bad = finish_range<All>(tid, threads, begin, end, h, slots_[t].woke);
  });
  std::int64_t woke = 0;
  for (int t = 0; t < threads; ++t) woke += slots_[static_cast<std::size_t>(t)].woke;
  after_finish(lowest_non_finite(threads), woke);
}

void World::after_finish(std::int64_t bad, std::int64_t woke) {
  const GrainStore& g = grains_;
  if (woke > 0) {
    const auto n = static_cast<std::int64_t>(active_.size());
    wakes_ += woke;
    // add_awake appends to active_: index it afresh (no pointer into it survives).
    for (std::int64_t q = 0; q < n; ++q) {
      const std::uint32_t k = active_[static_cast<std::size_t>(q)];
      if (!g.asleep[k] && !in_awake_[k]) add_awake(k);
    }
  }
  if (bad != std::numeric_limits<std::int64_t>::max())
    note_blow_up(blow_up_, fmt::format("grain {} has a non-finite position or velocity", bad), bad, 0, true);
}

void World::build_active_lists() {
  const GrainStore& g = grains_;
  const GrainPairs& p = neighbours_.pairs();
  const BoundaryPairs& bp = neighbours_.boundary();
  const std::size_t n = g.size();
  lists_dirty_ = false;
  lists_unsorted_ = false;
  awake_.clear();
  for (std::size_t k = 0; k < n; ++k)
    if (!g.asleep[k]) awake_.push_back(static_cast<std::uint32_t>(k));
  active_pairs_.clear();
  active_boundary_.clear();
  active_.clear();
  if (all_awake()) return;  // the loops run over everything directly
  // Pairs with an awake grain are computed, and every intruder pair. A sleeper is finished
  // (its wake-up tested) while it touches an awake grain or the intruder: its load can only
  // change through those contacts (a new contact wakes it by its event). Pairs of two
  // sleepers and sleepers' wall pairs are frozen.
  in_awake_.assign(n, 0);
  in_active_.assign(n, 0);
  in_active_pair_.assign(p.size(), 0);
  for (const std::uint32_t k : awake_) in_awake_[k] = in_active_[k] = 1;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::uint32_t a = p.i[k], b = p.j[k];
    if (g.asleep[a] && g.asleep[b]) continue;
    active_pairs_.push_back(static_cast<std::uint32_t>(k));
    in_active_pair_[k] = 1;
    if (p.touching[k]) in_active_[a] = in_active_[b] = 1;
  }
  for (std::size_t k = 0; k < bp.size(); ++k) {
    const std::uint32_t a = bp.grain[k];
    if (g.asleep[a] && bp.other[k] < 0) continue;
    active_boundary_.push_back(static_cast<std::uint32_t>(k));
    in_active_[a] = 1;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (in_active_[k]) active_.push_back(static_cast<std::uint32_t>(k));
  spinners_.clear();
  for (std::size_t k = 0; k < n; ++k)
    if (g.asleep[k] && g.omega[k] != 0.0) spinners_.push_back(static_cast<std::uint32_t>(k));
}

void World::add_active(std::uint32_t k) {
  if (in_active_[k]) return;
  in_active_[k] = 1;
  active_.push_back(k);
}

void World::add_awake(std::uint32_t k) {
  const GrainPairs& p = neighbours_.pairs();
  const BoundaryPairs& bp = neighbours_.boundary();
  const GrainStore& g = grains_;
  if (lists_dirty_ || in_awake_.size() != g.size()) return;  // the next full build includes it
  in_awake_[k] = 1;
  awake_.push_back(k);
  add_active(k);
  lists_unsorted_ = true;
  // Its frozen pairs are computed from now on, and the sleepers it touches finished. (A
  // flag per pair, not the partner's state: two sleepers woken on the same step share a
  // pair that neither may skip.)
  const auto pair = [&](std::uint32_t s, std::uint32_t other) {
    if (!in_active_pair_[s]) {
      in_active_pair_[s] = 1;
      active_pairs_.push_back(s);
    }
    if (p.touching[s] && g.asleep[other]) add_active(other);
  };
  for (std::uint32_t s = p.first_begin[k]; s < p.first_begin[k + 1]; ++s) pair(s, p.j[s]);
  for (std::uint32_t s = p.second_begin[k]; s < p.second_begin[k + 1]; ++s) pair(p.second_pair[s], p.i[p.second_pair[s]]);
  for (std::uint32_t s = bp.grain_begin[k]; s < bp.grain_begin[k + 1]; ++s)
    if (bp.other[s] < 0) active_boundary_.push_back(s);
  if (all_awake()) lists_dirty_ = true;  // back to the direct loops
}

void World::wake_from_events(std::size_t first_event) {
  GrainStore& g = grains_;
  const std::size_t n = g.size();
  // A contact of a sleeper made or broken wakes it before its step is finished.
  for (std::size_t e = first_event; e < events_.size(); ++e) {
    for (const std::int64_t body : {static_cast<std::int64_t>(events_[e].body_a), static_cast<std::int64_t>(events_[e].body_b)}) {
      if (body < 0 || body >= static_cast<std::int64_t>(n) || !g.asleep[body]) continue;
      g.asleep[body] = 0;
      g.still_steps[body] = 0;
      ++wakes_;
      add_awake(static_cast<std::uint32_t>(body));
    }
  }
}

void World::wake(std::size_t grain) {
  if (!grains_.asleep.at(grain)) return;
  grains_.asleep[grain] = 0;
  grains_.still_steps[grain] = 0;
  ++wakes_;
  add_awake(static_cast<std::uint32_t>(grain));
}

void World::fall_asleep() {
  GrainStore& g = grains_;
  const GrainPairs& p = neighbours_.pairs();
  const BoundaryPairs& bp = neighbours_.boundary();
  const std::size_t n = g.size();
  const auto delay = static_cast<std::uint32_t>(std::min<std::int64_t>(sleep_delay_steps_, 0x7fffffff));
  // A touching neighbour must be still too (asleep, or still on this step).
  const auto still = [&](std::uint32_t k) { return g.asleep[k] || g.still_steps[k] > 0; };
  mark_.assign(n, 0);
  for (const std::uint32_t k : awake_) {
    if (g.still_steps[k] < delay) continue;
    bool ok = true;
    for (std::uint32_t s = p.first_begin[k]; ok && s < p.first_begin[k + 1]; ++s)
      ok = !p.touching[s] || still(p.j[s]);
    for (std::uint32_t s = p.second_begin[k]; ok && s < p.second_begin[k + 1]; ++s) {
      const std::uint32_t c = p.second_pair[s];
      ok = !p.touching[c] || still(p.i[c]);
    }
    // The moving intruder is never still.
    for (std::uint32_t s = bp.grain_begin[k]; ok && s < bp.grain_begin[k + 1]; ++s)
      ok = !(bp.touching[s] && bp.other[s] >= 0 && intruder_moving_);
    mark_[k] = ok;
  }
  bool any = false;
  for (const std::uint32_t k : awake_) {
    if (!mark_[k]) continue;
    // Asleep: v = 0 (held), omega and the torque that would turn it set to zero; a grain
    // without any contact load keeps spinning (its angle is still advanced every step).
    g.asleep[k] = 1;
    g.vx[k] = g.vy[k] = 0.0;
    g.fx[k] = g.fy[k] = 0.0;
    const bool free = g.cfx[k] == 0.0 && g.cfy[k] == 0.0 && g.torque[k] == 0.0;
    if (!free) g.omega[k] = 0.0;
    g.torque[k] = 0.0;
    any = true;
  }
  if (any) lists_dirty_ = true;
}

Frame World::make_frame(std::size_t index) const {
  const GrainStore& g = grains_;
  const std::size_t n = g.size();
  const std::size_t b = n + (intruder_.present ? 1 : 0);
  Frame f;
  f.index = index;
  f.time = time();
  f.step = step_;
  f.position.resize(2 * b);
  f.velocity.resize(2 * b);
  f.angle.resize(b);
  f.angular_velocity.resize(b);
  // A grain below v' is stored with the velocity it moves at over the next step, v + dt/2 F/m
  // (0 for a held grain under "coulomb", whose v and F are 0).
  const double h = 0.5 * dt_;
  for (std::size_t k = 0; k < n; ++k) {
    f.position[2 * k] = static_cast<float>(g.x[k]);
    f.position[2 * k + 1] = static_cast<float>(g.y[k]);
    const bool stopped = g.held[k] != 0;
    f.velocity[2 * k] = static_cast<float>(stopped ? g.vx[k] + h * g.fx[k] * g.inv_mass[k] : g.vx[k]);
    f.velocity[2 * k + 1] = static_cast<float>(stopped ? g.vy[k] + h * g.fy[k] * g.inv_mass[k] : g.vy[k]);
    f.angle[k] = static_cast<float>(g.angle[k]);
    f.angular_velocity[k] = static_cast<float>(g.omega[k]);
  }
  if (intruder_.present) {
    f.position[2 * n] = static_cast<float>(intruder_.x);
    f.position[2 * n + 1] = static_cast<float>(intruder_.y);
    f.velocity[2 * n] = static_cast<float>(intruder_.vx);
    f.velocity[2 * n + 1] = static_cast<float>(intruder_.vy);
  }
  // The contact point lies at lever = r_a - overlap / 2 from a's centre along n.
  auto add = [&](std::uint32_t a, std::int32_t other, float fn, float ft, double nx, double ny, double lever) {
    ContactRecord rec;
    rec.body_a = a;
    rec.body_b = other;
    rec.normal_force = fn;
    rec.tangential_force = ft;
    rec.normal[0] = static_cast<float>(nx);
    rec.normal[1] = static_cast<float>(ny);
    rec.point[0] = static_cast<float>(g.x[a] + lever * nx);
    rec.point[1] = static_cast<float>(g.y[a] + lever * ny);
    f.contacts.push_back(rec);
  };
  const GrainPairs& p = neighbours_.pairs();
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!p.touching[k]) continue;
    const std::uint32_t a = p.i[k], c = p.j[k];
    const double dx = g.x[c] - g.x[a], dy = g.y[c] - g.y[a];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double nx = dx / d, ny = dy / d;
    const double lever = g.radius[a] - 0.5 * (g.radius[a] + g.radius[c] - d);
    add(a, static_cast<std::int32_t>(c), p.normal_force[k], p.tangential_force[k], nx, ny, lever);
  }
  const BoundaryPairs& bp = neighbours_.boundary();
  for (std::size_t k = 0; k < bp.size(); ++k) {
    if (!bp.touching[k]) continue;
    const std::uint32_t a = bp.grain[k];
    const double r = g.radius[a];
    double nx, ny, overlap;
    if (bp.other[k] >= 0) {
      const double dx = intruder_.x - g.x[a], dy = intruder_.y - g.y[a];
      const double d = std::sqrt(dx * dx + dy * dy);
      nx = dx / d;
      ny = dy / d;
      overlap = r + intruder_.radius - d;
    } else {
      overlap = wall_overlap(walls_, bp.other[k], g.x[a], g.y[a], r, nx, ny);
    }
    const double lever = r - 0.5 * overlap;
    add(a, bp.other[k], bp.normal_force[k], bp.tangential_force[k], nx, ny, lever);
  }
  return f;
}

bool World::at_rest(double max_speed) const {
  const GrainStore& g = grains_;
  const bool coulomb = basal_.rule == BasalRule::kCoulomb;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (g.asleep[k]) continue;
    if (!g.held[k]) return false;
    if (std::fabs(g.omega[k]) * g.radius[k] > max_speed) return false;
    if (!coulomb && std::hypot(g.cfx[k], g.cfy[k]) * basal_.creep_time * g.inv_mass[k] > max_speed) return false;
  }
  return true;
}

void World::apply_force(std::size_t grain, double fx, double fy) {
  if (grain >= grains_.size()) throw InputError(fmt::format("apply_force: no grain {} ({} grains)", grain, grains_.size()));
  if (applied_fx_.empty()) {
    applied_fx_.assign(grains_.size(), 0.0);
    applied_fy_.assign(grains_.size(), 0.0);
  }
  wake(grain);
  applied_fx_[grain] = fx;
  applied_fy_[grain] = fy;
}

Bodies World::bodies() const {
  Bodies b;
  b.radius.assign(grains_.radius.begin(), grains_.radius.end());
  b.mass.assign(grains_.mass.begin(), grains_.mass.end());
  b.kind.assign(grains_.size(), static_cast<std::uint8_t>(BodyKind::kGrain));
  if (intruder_.present) {
    b.radius.push_back(intruder_.radius);
    b.mass.push_back(intruder_mass_);
    b.kind.push_back(static_cast<std::uint8_t>(BodyKind::kIntruder));
  }
  return b;
}

std::size_t World::memory_bytes() const {
  const GrainStore& g = grains_;
  std::size_t total = 0;
  for (const auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.omega, &g.fx, &g.fy, &g.torque, &g.cfx, &g.cfy, &g.radius,
                        &g.inv_mass, &g.inv_inertia, &g.angle, &g.mass, &g.x_ref, &g.y_ref})
    total += allocated_bytes(*v);
  total += allocated_bytes(g.held) + allocated_bytes(g.asleep) + allocated_bytes(g.still_steps);
  total += contacts_.capacity() * sizeof(std::uint32_t);
  total += (awake_.capacity() + active_.capacity() + active_pairs_.capacity() + active_boundary_.capacity()) *
               sizeof(std::uint32_t) + mark_.capacity() + in_awake_.capacity() + in_active_.capacity() + in_active_pair_.capacity() +
           spinners_.capacity() * sizeof(std::uint32_t);
  total += slots_.capacity() * sizeof(ThreadSlot) + lanes_.capacity() * sizeof(ContactLanes);
  for (const ThreadSlot& t : slots_) total += t.events.capacity() * sizeof(ContactEvent);
  return total + neighbours_.memory_bytes();
}

double World::kinetic_energy() const {
  const GrainStore& g = grains_;
  double e = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k)
    e += 0.5 * g.mass[k] * (g.vx[k] * g.vx[k] + g.vy[k] * g.vy[k]) +
         0.5 * g.omega[k] * g.omega[k] / g.inv_inertia[k];
  return e;
}

std::size_t World::contact_count() const {
  const auto& p = neighbours_.pairs();
  const auto& b = neighbours_.boundary();
  return static_cast<std::size_t>(std::count(p.touching.begin(), p.touching.end(), 1) +
                                  std::count(b.touching.begin(), b.touching.end(), 1));
}

std::size_t World::asleep_count() const {
  return static_cast<std::size_t>(std::count(grains_.asleep.begin(), grains_.asleep.end(), 1));
}

std::size_t World::held_count() const {
  return static_cast<std::size_t>(std::count(grains_.held.begin(), grains_.held.end(), 1));
}

}  // namespace chainscope::sim
