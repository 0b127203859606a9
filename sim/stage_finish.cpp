#include "sim/stage_finish.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace chainscope::sim {

namespace {

// "creep" along the path for grain k: the kicks since the last step's half-step velocity
// are those of the last step's force, dt F / m (still in gfx, gfy).
[[gnu::always_inline]] inline CreepPathOutcome creep_along_path(const BasalLaw& basal, std::int64_t k, double cx,
                                                                double cy, const std::uint8_t* __restrict held,
                                                                const double* __restrict vx,
                                                                const double* __restrict vy,
                                                                const double* __restrict gfx,
                                                                const double* __restrict gfy,
                                                                const double* __restrict im,
                                                                const double* __restrict mass, double dt) {
  return apply_creep_along_path(basal, mass[k], vx[k], vy[k], dt * gfx[k] * im[k], dt * gfy[k] * im[k], held[k] != 0,
                                cx, cy, dt);
}

// One piece of a finish range, walked down when Down. Sleep: speed.sleep (the stillness
// test); BasalWork: the basal rule is evaluated (on, or its skip turned off); Path: it is
// "creep" along the path (BasalLaw::along_path). Each combination is its own loop, so that
// one without sleeping, basal work or the path keeps no state of theirs live.
template <bool All, bool Down, bool Sleep, bool BasalWork, bool Path>
std::int64_t finish_piece(WorldState& s, std::int64_t begin, std::int64_t end, double h, std::int64_t& woke) {
  GrainStore& g = s.grains;
  const GrainPairs& p = s.neighbours.pairs();
  const BoundaryPairs& bp = s.neighbours.boundary();
  const std::uint32_t* __restrict list = s.sets.active().data();
  const BasalLaw basal = s.basal;
  const bool basal_on = basal.enabled();
  const double still_speed = s.speed.sleep_speed;
  const double delay = s.speed.sleep_delay;
  const bool coulomb = basal.rule == BasalRule::kCoulomb;
  // A grain below v' is still (and a sleeper stays asleep) while its contact force per unit
  // mass stays at or below this: "coulomb", mu_s g (it is held); "stop" and "creep", the
  // sleep creep speed over the creep time (docs/physics.md, section 6.4).
  const double still_load = coulomb ? basal.static_force : s.speed.sleep_creep_speed / basal.creep_time;
  // Velocity of a grain below v' at the end of the step, per unit (F_c + F_b) / m.
  const double stop_kick = basal.stop_kick(s.dt);
  const bool applied = !s.applied_fx.empty();
  const double* __restrict afx = s.applied_fx.data();
  const double* __restrict afy = s.applied_fy.data();
  std::int64_t bad = std::numeric_limits<std::int64_t>::max();
  const std::uint32_t* __restrict first = p.first_begin.data();
  const std::uint32_t* __restrict second = p.second_begin.data();
  const std::uint32_t* __restrict second_pair = p.second_pair.data();
  const std::uint32_t* __restrict bbegin = bp.grain_begin.data();
  const std::uint32_t* __restrict touches = s.contacts.data();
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
    // Over every grain with some asleep (docs/performance.md, section 1.2), a sleeper
    // touches nothing: it stays as it is, as it does off the active list.
    if constexpr (All && Sleep) {
      if (asleep[k]) continue;
    }
    // Gather in a fixed order: pairs where the grain is first, then second, then boundaries.
    // Sleeping pairs keep the forces they had when they fell asleep.
    double fx = 0.0, fy = 0.0, tq = 0.0;
    if (touches[k] != 0) {
      for (std::uint32_t j = first[k]; j < first[k + 1]; ++j) {
        fx += pfx[j];
        fy += pfy[j];
        tq += pti[j];
      }
      for (std::uint32_t j = second[k]; j < second[k + 1]; ++j) {
        const std::uint32_t c = second_pair[j];
        fx -= pfx[c];
        fy -= pfy[c];
        tq += ptj[c];
      }
      for (std::uint32_t j = bbegin[k]; j < bbegin[k + 1]; ++j) {
        fx += bfx[j];
        fy += bfy[j];
        tq += btq[j];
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
    bool broke_out = false;  // "creep" along the path: out of creep on this step
    double end_vx = 0.0, end_vy = 0.0;
    if constexpr (BasalWork) {
      if constexpr (Path) {
        const CreepPathOutcome c = creep_along_path(basal, k, fx, fy, held_flag, vx, vy, gfx, gfy, im, mass, s.dt);
        fx = c.fx;
        fy = c.fy;
        held = c.held;  // the path is followed only with basal friction on
        broke_out = c.broke_out;
        end_vx = c.end_vx;
        end_vy = c.end_vy;
      } else {
        const BasalOutcome o = apply_basal(basal, mass[k], vx[k], vy[k], fx, fy);
        fx = o.fx;
        fy = o.fy;
        held = basal_on && o.held;
      }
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
    } else if (Path && broke_out) {
      vx[k] = end_vx;
      vy[k] = end_vy;
    } else {
      vx[k] += h * fx * im[k];
      vy[k] += h * fy * im[k];
    }
    om[k] += h * tq * ii[k];
    if constexpr (Sleep) {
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

template <bool All, bool Sleep, bool BasalWork, bool Path>
std::int64_t finish_walk(WorldState& s, int tid, int threads, std::int64_t begin, std::int64_t end, double h,
                         std::int64_t& woke) {
  std::int64_t bad = std::numeric_limits<std::int64_t>::max();
  WorkSplit::walk(tid, threads, begin, end, [&](std::int64_t b, std::int64_t e, bool down) {
    bad = std::min(bad, down ? finish_piece<All, true, Sleep, BasalWork, Path>(s, b, e, h, woke)
                             : finish_piece<All, false, Sleep, BasalWork, Path>(s, b, e, h, woke));
  });
  return bad;
}

}  // namespace

template <bool All>
std::int64_t finish_range(WorldState& s, int tid, int threads, std::int64_t begin, std::int64_t end, double h,
                          std::int64_t& woke) {
  const bool sleep = s.speed.sleep;
  const bool basal_work = s.basal.enabled() || !s.speed.basal_skip;
  const bool path = s.basal.along_path;  // only with basal friction on
  if (sleep) {
    if (path) return finish_walk<All, true, true, true>(s, tid, threads, begin, end, h, woke);
    return basal_work ? finish_walk<All, true, true, false>(s, tid, threads, begin, end, h, woke)
                      : finish_walk<All, true, false, false>(s, tid, threads, begin, end, h, woke);
  }
  if (path) return finish_walk<All, false, true, true>(s, tid, threads, begin, end, h, woke);
  return basal_work ? finish_walk<All, false, true, false>(s, tid, threads, begin, end, h, woke)
                    : finish_walk<All, false, false, false>(s, tid, threads, begin, end, h, woke);
}

template std::int64_t finish_range<true>(WorldState&, int, int, std::int64_t, std::int64_t, double, std::int64_t&);
template std::int64_t finish_range<false>(WorldState&, int, int, std::int64_t, std::int64_t, double, std::int64_t&);

}  // namespace chainscope::sim
