// Google Benchmark of the simulator kernel: one full velocity-Verlet step of the relaxed
// base-case packing (about 7,900 grains at phi = 0.76, dt = 3.2e-6 s). BM_Step integrates
// every grain (sleeping off: the "full integration" of the bars); BM_StepSleeping
// is the same with the default skips, after the packing has fallen asleep, so it measures
// what a resting region costs. Reports ns per grain-step. The packing is generated once and cached next to
// the binary (base_case_packing.csv) so profiling runs start at once.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <filesystem>

#include "sim/grain_file.hpp"
#include "sim/packing.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

using namespace chainscope;

namespace {

const std::vector<sim::GrainInit>& base_case_grains() {
  static const std::vector<sim::GrainInit> grains = [] {
    const std::filesystem::path cache = "base_case_packing.csv";
    if (std::filesystem::exists(cache)) return sim::read_grain_file(cache);
    auto g = sim::generate_packing(sim::Scene{});
    sim::write_grain_file(cache, g);
    return g;
  }();
  return grains;
}

void run_steps(benchmark::State& state, bool sleep) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  sim::Scene scene;
  scene.speed.sleep = sleep;
  sim::World world(scene, base_case_grains(), 3.2e-6);
  world.set_intruder_moving(true);
  world.initialize();
  if (sleep)
    for (int k = 0; k < 2000; ++k) world.step(false);  // past the sleep delay
  for (auto _ : state) {
    world.step(false);
    world.clear_events();
  }
  const double grains = static_cast<double>(world.grains().size());
  state.counters["grains"] = grains;
  state.counters["contacts"] = static_cast<double>(world.contact_count());
  state.counters["pairs"] = static_cast<double>(world.neighbours().pairs().size());
  state.counters["ns_per_grain_step"] =
      benchmark::Counter(grains * static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["awake"] = static_cast<double>(grains - static_cast<double>(world.asleep_count()));
}

void BM_Step(benchmark::State& state) { run_steps(state, false); }
void BM_StepSleeping(benchmark::State& state) { run_steps(state, true); }

BENCHMARK(BM_Step)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_StepSleeping)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
