#include "sim/blow_up_diagnosis.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/time_step.hpp"

namespace chainscope::sim {

namespace {

// The probe after the blow-up. Measured on a 50 mm cell (125 grains), the two-grain scene
// of the tests and the dt ladder: instabilities went non-finite within 7 to 22 steps, their
// named overlap reversing at 15 to 65 % of the steps; overloads (an intruder at 10 mm/s to
// 5 m/s, at dt from 1e-6 to 4e-5 s) stayed finite over 1000 steps with their kinetic energy
// growing at most 24-fold (what the drive gives the grains it hits) and the overlap
// reversing at under 5 % of the steps (contact oscillations, tens of steps long).
constexpr int kProbeSteps = 1000;
constexpr double kUnstableEnergyGrowth = 1e3;     // an instability's energy grows without bound
constexpr double kUnstableReversalFraction = 0.25;  // an oscillation of under 8 steps
constexpr int kRateSteps = 10;                     // the overlap's rate at the blow-up: over these steps

// The overlap of the pair a blow-up named, from the current positions.
double named_overlap(const World& w, const BlowUp& b) {
  const GrainStore& g = w.grains();
  const auto a = static_cast<std::size_t>(b.body);
  if (b.other < 0) {
    const WallBox& box = w.walls();
    const double r = g.radius[a];
    switch (b.other) {
      case kWallLeft: return r - (g.x[a] - box.xmin);
      case kWallRight: return r - (box.xmax - g.x[a]);
      case kWallBottom: return r - (g.y[a] - box.ymin);
      default: return r - (box.ymax - g.y[a]);
    }
  }
  const auto o = static_cast<std::size_t>(b.other);
  if (o >= g.size()) {
    const IntruderState& in = w.intruder();
    return g.radius[a] + in.radius - std::hypot(g.x[a] - in.x, g.y[a] - in.y);
  }
  return g.radius[a] + g.radius[o] - std::hypot(g.x[a] - g.x[o], g.y[a] - g.y[o]);
}

struct Probe {
  std::vector<double> overlap, energy;  // at the blow-up, then after each probe step
  bool finite = true;
  int steps() const { return static_cast<int>(overlap.size()) - 1; }
  int reversals() const {
    int n = 0;
    for (std::size_t k = 2; k < overlap.size(); ++k)
      n += (overlap[k] - overlap[k - 1]) * (overlap[k - 1] - overlap[k - 2]) < 0.0;
    return n;
  }
  double energy_growth() const {
    return *std::max_element(energy.begin(), energy.end()) / std::max(energy.front(), 1e-300);
  }
};

Probe probe(World& w, const BlowUp& first) {
  Probe p;
  p.overlap.push_back(first.non_finite ? 0.0 : named_overlap(w, first));
  p.energy.push_back(w.kinetic_energy());
  p.finite = !first.non_finite && std::isfinite(p.energy.back());
  for (int k = 0; k < kProbeSteps && p.finite; ++k) {
    w.step(false);
    w.clear_events();
    p.overlap.push_back(named_overlap(w, first));
    p.energy.push_back(w.kinetic_energy());
    p.finite = std::isfinite(p.overlap.back()) && std::isfinite(p.energy.back()) && !w.blow_up().non_finite;
  }
  return p;
}

// A time step to try: a quarter of dt, and never above kDtWarnFraction of t_R; two digits.
double smaller_dt(double dt, double rayleigh_time) {
  const double want = std::min(0.25 * dt, kDtWarnFraction * rayleigh_time);
  const double scale = std::pow(10.0, std::floor(std::log10(want)) - 1.0);
  return std::floor(want / scale) * scale;
}

BlowUpDiagnosis instability(const Probe& p, double dt, double rayleigh_time) {
  BlowUpDiagnosis d;
  d.instability = true;
  if (p.steps() == 0)
    d.evidence = "a grain's position or velocity is not finite";
  else if (!p.finite)
    d.evidence = fmt::format("within {} more steps the kinetic energy went from {:.3g} J to non-finite values",
                             p.steps(), p.energy.front());
  else if (p.energy_growth() > kUnstableEnergyGrowth)
    d.evidence = fmt::format("over {} more steps the kinetic energy grew {:.3g}-fold", p.steps(), p.energy_growth());
  else
    d.evidence = fmt::format("over {} more steps the overlap reversed {} times, an oscillation at the step's scale",
                             p.steps(), p.reversals());
  d.advice = fmt::format(
      "It is a numerical instability: the time step is too long for the stiffest contact. Try a smaller one, e.g. "
      "--set run.dt={:.2g} (now {:.3g} s = {:.2g} t_R, where t_R = {:.3g} s is the smallest Rayleigh time; above {} "
      "t_R contacts are resolved poorly, docs/physics.md, section 7)",
      smaller_dt(dt, rayleigh_time), dt, dt / rayleigh_time, rayleigh_time, kDtWarnFraction);
  return d;
}

// What would slow the intruder under its drive.
std::string slower_intruder(const Scene& scene) {
  const Scene::Intruder& in = scene.intruder;
  if (in.drive == IntruderDrive::kForce) return fmt::format("a smaller push (intruder.force, now {} N)", in.force);
  if (in.drive == IntruderDrive::kSpring)
    return fmt::format("a slower or softer spring (intruder.speed, now {} m/s; intruder.spring_stiffness, now {} N/m)",
                       in.speed, in.spring_stiffness);
  return fmt::format("a slower intruder (intruder.speed, now {} m/s)", in.speed);
}

// `speed`: the intruder's speed at the blow-up (m/s; 0: at rest).
BlowUpDiagnosis overload(const Probe& p, double dt, double speed, const Scene& scene) {
  const bool driven = speed > 0.0;
  BlowUpDiagnosis d;
  const int n = std::min(kRateSteps, p.steps());
  const double rate = n > 0 ? (p.overlap[static_cast<std::size_t>(n)] - p.overlap.front()) / (n * dt) : 0.0;
  d.evidence = fmt::format(
      "the overlap was growing at {:.3g} m/s{}, and over {} more steps nothing oscillated at the step's scale and the "
      "kinetic energy stayed bounded (at most {:.3g} times its value)",
      rate, driven ? fmt::format(" (the intruder moves at {:.3g} m/s)", speed) : std::string(),
      p.steps(), p.energy_growth());
  std::vector<std::string> helps;
  if (driven) helps.push_back(slower_intruder(scene));
  else helps.push_back(scene.grains.file.empty() ? "slower grains" : "slower grains (the speeds in grains.file)");
  if (scene.grains.file.empty())
    helps.push_back(fmt::format("a lower packing (grains.packing_fraction, now {})", scene.grains.packing_fraction));
  helps.push_back(fmt::format("a larger run.max_overlap (now {}, below 1)", scene.run.max_overlap));
  const Material& m = scene.material(scene.grains.material);
  helps.push_back(fmt::format("stiffer grains (materials.{}.youngs_modulus, now {:.3g} Pa, or another grains.material)",
                              scene.grains.material, m.youngs_modulus));
  std::string list;
  for (std::size_t k = 0; k < helps.size(); ++k) list += (k == 0 ? "" : k + 1 == helps.size() ? " or " : ", ") + helps[k];
  d.advice = fmt::format(
      "It is an overload, not a numerical instability: the grains are pressed together faster than their contacts "
      "push back, and a smaller time step would stop the same way. What can help: {}",
      list);
  return d;
}

}  // namespace

BlowUpDiagnosis diagnose_blow_up(World& w, const Scene& scene, double rayleigh_time) {
  const BlowUp first = w.blow_up();
  const IntruderState& in = w.intruder();
  const double speed = in.present ? std::hypot(in.vx, in.vy) : 0.0;
  const Probe p = probe(w, first);
  const bool unstable = !p.finite || p.energy_growth() > kUnstableEnergyGrowth ||
                        (p.steps() >= 8 && p.reversals() > kUnstableReversalFraction * p.steps());
  return unstable ? instability(p, w.dt(), rayleigh_time) : overload(p, w.dt(), speed, scene);
}

}  // namespace chainscope::sim
