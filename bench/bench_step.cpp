// Google Benchmark of the simulator kernel: one full velocity-Verlet step of the relaxed
// base-case packing (about 7,900 grains at phi = 0.76, dt = 3.2e-6 s). BM_Step integrates
// every grain (sleeping off: full integration); BM_StepSleeping
// is the same with the default skips, after the packing has fallen asleep, so it measures
// what a resting region costs. BM_StepThreads measures the two-thread speed-up of BM_Step
// (/200/0) and of the same steps as the simulator takes them, a block at a time (/200/1),
// on one world that alternates blocks of steps on 1 and 2 threads, so that the machine's
// drift (on a shared machine the cores' speeds move minute to minute) hits both counts alike;
// it reports the medians over blocks and their ratio, with the one-thread blocks pinned to
// each core in turn (see alternate_thread_counts). BM_StreamThreads is a loop with no
// dependence between threads and no barrier inside a block (y += c x over two arrays,
// halved statically) streaming as many bytes as the step's world holds, timed the same
// way. Reports ns per grain-step. The packing is generated once and cached next to
// the binary (base_case_packing.csv) so profiling runs start at once.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/io/grain_file.hpp"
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

// The base-case packing at the study's dt, intruder moving, forces evaluated once.
sim::World base_case_world(bool sleep) {
  sim::Scene scene;
  scene.speed.sleep = sleep;
  sim::World world(scene, base_case_grains(), 3.2e-6);
  world.set_intruder_moving(true);
  world.initialize();
  return world;
}

void run_steps(benchmark::State& state, bool sleep) {
  sim::World world = base_case_world(sleep);
  world.set_threading({static_cast<int>(state.range(0))});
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// The CPUs the calling thread may run on.
std::vector<int> allowed_cpus(const cpu_set_t& set) {
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

// Runs block(threads) on 1 and 2 threads in turn, once per iteration (after one warm-up
// pair, which also starts the OpenMP team with every CPU allowed), and reports medians
// over the iterations (counter names end in `unit`).
//
// The one-thread blocks are pinned to the first two allowed CPUs in turn (the two-thread
// blocks to both): on the shared benchmark machine one core runs the same code up to 1.5x
// slower than the other (docs/performance.md, section 5.1), so an unpinned one-thread
// block measures whichever core the OS chose. Reported: the median on each CPU
// (_1_thread_cpuA, _1_thread_cpuB), their mean (_1_thread: one thread on an average core),
// the two-thread median, ratio_of_medians (the mean core's time over the two-thread time),
// median_ratio (the same per iteration), and against perfect scaling, whose time is
// ideal = 1 / (1/tA + 1/tB) (both cores busy, the work split in proportion to their
// speeds, nothing lost to sharing): ceiling = _1_thread / ideal (2.0 for equal cores) and
// efficiency = ideal / _2_threads.
template <class Block>
void alternate_thread_counts(benchmark::State& state, const std::string& unit, Block&& block) {
  cpu_set_t all;
  CPU_ZERO(&all);
  sched_getaffinity(0, sizeof all, &all);
  const std::vector<int> cpus = allowed_cpus(all);
  const int pinned = std::min<int>(2, static_cast<int>(cpus.size()));
  // The calling thread on CPU `which` of the first two, the team's other thread on the
  // other one. (An idle OpenMP worker spins for a while after a region: left on the CPU of
  // a one-thread block, it would take turns with it.)
  // A refused placement (a restricted cpuset, say) is counted: its blocks ran unpinned.
  int refused = 0;
  const auto place = [&](int which) {
    if (pinned < 2) return;
#pragma omp parallel num_threads(2) reduction(+ : refused)
    {
      const int t = omp_get_thread_num();
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpus[static_cast<std::size_t>(t == 0 ? which : 1 - which)], &one);
      refused += sched_setaffinity(0, sizeof one, &one) != 0;
    }
  };
  block(1);
  block(2);
  std::vector<double> on_cpu[2], two, ratio;
  for (auto _ : state) {
    const int which = static_cast<int>(two.size() % static_cast<std::size_t>(pinned));
    place(which);
    const double t1 = block(1);
    on_cpu[which].push_back(t1);
    two.push_back(block(2));
    ratio.push_back(t1 / two.back());
  }
  // Every thread of the team may run anywhere again.
#pragma omp parallel num_threads(pinned)
  sched_setaffinity(0, sizeof all, &all);
  const double a = median(on_cpu[0]), b = pinned > 1 && !on_cpu[1].empty() ? median(on_cpu[1]) : a;
  const double one = 0.5 * (a + b), ideal = 1.0 / (1.0 / a + 1.0 / b);
  state.counters[unit + "_1_thread_cpuA"] = a;
  state.counters[unit + "_1_thread_cpuB"] = b;
  state.counters[unit + "_1_thread"] = one;
  state.counters[unit + "_2_threads"] = median(two);
  state.counters["ratio_of_medians"] = one / median(two);
  state.counters["median_ratio"] = median(ratio);
  state.counters["ceiling"] = one / ideal;
  state.counters["efficiency"] = ideal / median(two);
  state.counters["blocks"] = static_cast<double>(two.size());
  state.counters["placements_refused"] = refused;
  if (pinned < 2) state.SetLabel("fewer than 2 CPUs allowed: one-thread blocks not pinned");
  if (refused > 0) state.SetLabel("some placements refused: per-CPU times are mixed");
}

// One iteration: a block of steps on 1 thread, then the same number on 2 threads; the
// second argument 1 steps the block in one World::advance() call, as `chainscope simulate`
// does between frames (one parallel region for the block), 0 calls World::step() per step.
void BM_StepThreads(benchmark::State& state) {
  const int steps = static_cast<int>(state.range(0));
  const bool advance = state.range(1) != 0;
  sim::World world = base_case_world(false);
  const double grains = static_cast<double>(world.grains().size());
  alternate_thread_counts(state, "ns", [&](int threads) {
    world.set_threading({threads});
    const double start = omp_get_wtime();
    if (advance) {
      world.advance(steps, false);
      world.clear_events();
    } else {
      for (int k = 0; k < steps; ++k) {
        world.step(false);
        world.clear_events();
      }
    }
    return 1e9 * (omp_get_wtime() - start) / (grains * steps);
  });
}

// One iteration: a block of passes on 1 thread, then the same on 2 threads, each thread
// taking a contiguous half of both arrays. The arrays hold as many bytes as the world of
// BM_StepThreads after its first force evaluation.
void BM_StreamThreads(benchmark::State& state) {
  const int passes = static_cast<int>(state.range(0));
  const std::size_t n = base_case_world(false).memory_bytes() / (2 * sizeof(double));
  std::vector<double> x(n, 1.0), y(n, 1.0);
  const double* __restrict xs = x.data();
  double* __restrict ys = y.data();
  alternate_thread_counts(state, "us", [&](int threads) {
    const double start = omp_get_wtime();
#pragma omp parallel num_threads(threads)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      // Cut on multiples of 8 items, as WorkSplit does: a half that starts on an odd item
      // is off the 16-byte alignment, which alone costs that thread about 1.25x.
      const std::size_t begin = n * t / static_cast<std::size_t>(threads) / 8 * 8;
      const std::size_t end = t + 1 == static_cast<std::size_t>(threads) ? n : n * (t + 1) / static_cast<std::size_t>(threads) / 8 * 8;
      for (int k = 0; k < passes; ++k) {
#pragma omp simd
        for (std::size_t q = begin; q < end; ++q) ys[q] += 1e-9 * xs[q];
      }
    }
    return 1e6 * (omp_get_wtime() - start) / passes;
  });
  benchmark::DoNotOptimize(ys[n / 2]);
  state.counters["MB"] = 2.0 * static_cast<double>(n * sizeof(double)) / 1e6;
}

BENCHMARK(BM_Step)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_StepThreads)->Args({200, 0})->Args({200, 1})->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(6.0);
BENCHMARK(BM_StreamThreads)->Arg(200)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(6.0);
BENCHMARK(BM_StepSleeping)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
