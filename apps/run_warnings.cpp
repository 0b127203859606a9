#include "apps/run_warnings.hpp"

#include <fmt/core.h>

#include "sim/time_step.hpp"

namespace chainscope::apps {

namespace {

// Above kDtWarnFraction of the smallest Rayleigh time contacts are resolved poorly
// (docs/physics.md, section 7): the run goes on, with a warning.
void warn_long_time_step(double dt, double rayleigh_time) {
  if (!(dt > sim::kDtWarnFraction * rayleigh_time)) return;
  fmt::print(stderr,
             "chainscope: warning: the time step {:.3g} s is {:.2g} of the smallest Rayleigh time t_R = {:.3g} s; above "
             "{} t_R contacts are resolved poorly (a grain-grain rebound is off by 5 to 9 % at 0.5 t_R, docs/physics.md, "
             "section 7): run.dt <= {:.2g} s keeps within it\n",
             dt, dt / rayleigh_time, rayleigh_time, sim::kDtWarnFraction, sim::kDtWarnFraction * rayleigh_time);
}

// Under "creep" the time step enters through the floor's crossings of v' (docs/physics.md,
// section 6.3): a step above the one the dt ladder vouches for is warned about.
void warn_creep_time_step(const sim::Scene& scene, double dt) {
  constexpr double kRoundOff = 1e-9;  // dt = k creep_time, written in decimal, is k creep times
  if (!(dt > sim::vouched_time_step(scene) * (1.0 + kRoundOff))) return;  // infinity: no limit
  const auto& b = scene.basal;
  const double steps = dt / b.creep_time;
  if (b.creep_crossing == sim::CreepCrossing::kStep) {
    fmt::print(stderr,
               "chainscope: warning: run.dt = {:.3g} s is {:.3g} basal.creep_time with basal.creep_crossing = \"step\", "
               "which puts the time step back into the floor's crossings (ROI rho 0.013-0.022 low from 2 creep times "
               "on, docs/validation.md, section 3): basal.creep_crossing = \"path\" follows them along the step\n",
               dt, steps);
  } else {
    fmt::print(stderr,
               "chainscope: warning: run.dt = {:.3g} s is {:.3g} basal.creep_time; the dt ladder vouches for \"creep\" "
               "up to {} creep times ({:.3g} s; at 6.25 its mean drag ran 3.5 % low, docs/validation.md, section 3)\n",
               dt, steps, sim::kCreepVouchedSteps, sim::kCreepVouchedSteps * b.creep_time);
  }
}

// Past this a run file is worth a warning before the run (docs/cli.md, section 2).
constexpr double kLargeRunFileBytes = 20e9;

// A frame interval below the time step, or frames that will fill a disk, are warned about
// before the run: the frames alone (positions, velocities, angles: 24 bytes a body) are a
// lower bound of the run file's size.
void warn_frame_output(const sim::Scene& scene, const sim::Simulation& simulation) {
  if (!scene.output.frames) return;
  const double dt = simulation.info().dt;
  const auto frames = simulation.planned_frames();
  const double bytes = 24.0 * static_cast<double>(frames) * static_cast<double>(simulation.info().bodies.size());
  if (scene.run.frame_interval < dt)
    fmt::print(stderr,
               "chainscope: warning: run.frame_interval = {:.3g} s is shorter than the time step {:.3g} s: a frame "
               "every step, {} frames\n",
               scene.run.frame_interval, dt, frames);
  if (bytes > kLargeRunFileBytes)
    fmt::print(stderr,
               "chainscope: warning: {} frames of {} bodies: the run file will take at least {:.0f} GB; a larger "
               "run.frame_interval (now {:.3g} s) or output.contacts = false makes it smaller\n",
               frames, simulation.info().bodies.size(), bytes / 1e9, scene.run.frame_interval);
}

}  // namespace

void warn_before_run(const sim::Scene& scene, const sim::Simulation& simulation) {
  warn_long_time_step(simulation.info().dt, simulation.rayleigh_time());
  warn_creep_time_step(scene, simulation.info().dt);
  warn_frame_output(scene, simulation);
}

}  // namespace chainscope::apps
