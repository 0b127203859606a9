#include "sim/simulation.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <ctime>
#include <random>

#include "sim/blow_up_diagnosis.hpp"
#include "sim/model/errors.hpp"
#include "sim/scene/run_geometry.hpp"
#include "sim/start_state.hpp"
#include "sim/step_count.hpp"
#include "sim/time_step.hpp"

namespace chainscope::sim {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRestRimSpeedFraction = 1e-3;  // "at rest": |omega| r below this fraction of v'

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Calls `progress` about twice a second of wall time.
class Pacer {
 public:
  explicit Pacer(const ProgressFn& fn) : fn_(fn), start_(Clock::now()), last_(start_) {}
  void tick(const char* phase, double t, double t_end, std::int64_t steps, std::int64_t total) {
    if (!fn_ || (steps & 255) != 0) return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() < 0.5) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - start_).count();
    const double rate = el > 0 ? steps / el : 0.0;
    const double eta = (total > 0 && rate > 0) ? (total - steps) / rate : -1.0;
    fn_(ProgressInfo{phase, t, t_end, steps, rate, eta});
  }

 private:
  const ProgressFn& fn_;
  Clock::time_point start_, last_;
};

// 64 random bits as 16 hex digits: names a run apart from any other of the same scene.
std::string new_run_id() {
  std::random_device rd;
  const std::uint64_t id = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return fmt::format("{:016x}", id);
}

}  // namespace

Simulation::Simulation(const Scene& scene, std::string scene_toml, int threads, std::int64_t parallel_min)
    : scene_(scene), scene_toml_(std::move(scene_toml)), parallel_min_(parallel_min) {
  threads_ = threads > 0 ? threads : omp_get_max_threads();  // OMP_NUM_THREADS if set, else every processor
  if (!scene_.run.duration && !scene_.intruder.enabled)
    throw InputError("run.duration = \"travel\" needs an intruder (intruder.enabled = true); give run.duration in seconds");
  if (!scene_.run.duration && scene_.intruder.drive == IntruderDrive::kForce)
    throw InputError("run.duration = \"travel\" needs intruder.drive = \"speed\" or \"spring\": under a constant force "
                     "the time the intruder takes is not known before the run; give run.duration in seconds");
  if (scene_.intruder.enabled) {
    const double r = 0.5 * scene_.intruder.diameter;
    const auto inside = [&](const Eigen::Vector2d& p) {
      return p.x() - r > -0.5 * scene_.cell.width && p.x() + r < 0.5 * scene_.cell.width &&
             p.y() - r > -0.5 * scene_.cell.height && p.y() + r < 0.5 * scene_.cell.height;
    };
    if (!inside(scene_.intruder.start) || !inside(scene_.intruder.end))
      throw InputError("intruder.start and intruder.end must keep the whole intruder inside the cell");
  }
}

PrepareSummary Simulation::prepare(const ProgressFn& progress) {
  PrepareSummary out;
  out.packed = scene_.grains.file.empty();
  std::vector<GrainInit> grains;
  double r_min = std::numeric_limits<double>::infinity();
  if (!out.packed) {
    std::filesystem::path p = scene_.grains.file;
    if (p.is_relative()) p = scene_.base_dir / p;
    std::vector<int> lines;
    grains = read_grain_file(p, &lines);
    const auto row = [&](std::size_t k) { return fmt::format("{}:{}", p.string(), lines[k]); };
    if (const auto problem = find_start_problem(scene_, grains, row))
      throw InputError(fmt::format("{}; a run cannot start from these grains: {}", problem->what, problem->remedy));
    for (const auto& g : grains) r_min = std::min(r_min, g.r);
  } else {
    // Refuses an unreachable phi before any work; the smallest grain is of the smaller
    // size unless there is none of it.
    const GrainCounts counts = grain_counts(scene_);
    r_min = 0.5 * scene_.grains.diameters[counts.small > 0 ? 0 : 1];
  }
  rayleigh_time_ = scene_rayleigh_time(scene_, r_min);
  dt_ = resolve_time_step(scene_, r_min);
  plan_steps(out.packed);
  if (out.packed) {
    const auto t0 = Clock::now();
    grains = generate_packing(scene_, &out.packing, [&](double f) {
      stop_if_asked("while packing", 0);
      if (progress) progress(ProgressInfo{"packing", f, 1.0, 0, 0.0, -1.0});
    });
    out.packing_seconds = seconds_since(t0);
    check_packing(grains);
  }
  world_ = std::make_unique<World>(scene_, grains, dt_);
  world_->set_threading({threads_, parallel_min_});
  world_->set_intruder_moving(false);
  world_->initialize(true);
  if (world_->blow_up().detected) fail_blow_up();

  if (relax_steps_ > 0) {
    const auto t0 = Clock::now();
    const double rest_speed = kRestRimSpeedFraction * scene_.basal.threshold_speed;
    Pacer pacer(progress);
    std::int64_t k = 0;
    for (; k < relax_steps_; ++k) {
      // Every step is recorded: the last one is the state at time 0.
      stop_if_asked("while relaxing", k);
      world_->step(true);
      if (world_->blow_up().detected) fail_blow_up();
      world_->clear_events();
      if ((k & 63) == 0 && world_->at_rest(rest_speed)) {
        out.at_rest = true;
        ++k;
        break;
      }
      pacer.tick("relaxing", world_->time(), scene_.run.relax_time, k, relax_steps_);
    }
    out.relax_steps = k;
    out.relax_time = world_->time();
    out.relax_seconds = seconds_since(t0);
  }
  world_->clear_events();
  world_->reset_clock();
  world_->set_intruder_moving(true);

  fill_info(utc_now(), new_run_id());
  return out;
}

void Simulation::fill_info(const std::string& created, const std::string& run_id) {
  info_.geometry = run_geometry(scene_);
  info_.scene_toml = scene_toml_;
  info_.bodies = world_->bodies();
  info_.walls = world_->walls();
  info_.dt = dt_;
  info_.intruder_floor_friction = scene_.intruder.enabled
      ? scene_.basal.scale * scene_.basal.intruder_dynamic * world_->intruder_mass() * scene_.basal.gravity
      : 0.0;
  info_.chainscope_version = CHAINSCOPE_VERSION;
  info_.created = created;
  info_.run_id = run_id;
}

void Simulation::resume(const std::vector<GrainInit>& grains, double dt, const RunInfo& run,
                        const std::function<void(World&)>& restore, const RunProgress& progress) {
  double r_min = std::numeric_limits<double>::infinity();
  for (const auto& g : grains) r_min = std::min(r_min, g.r);
  rayleigh_time_ = scene_rayleigh_time(scene_, r_min);
  dt_ = dt;
  plan_steps(false);
  world_ = std::make_unique<World>(scene_, grains, dt_);
  world_->set_threading({threads_, parallel_min_});
  restore(*world_);
  fill_info(run.created, run.run_id);
  start_ = progress;
  resumed_ = true;
}

void Simulation::check_packing(const std::vector<GrainInit>& grains) const {
  const auto problem = find_start_problem(scene_, grains, [](std::size_t k) { return fmt::format("grain {}", k); });
  if (!problem) return;
  throw InputError(fmt::format(
      "grains.packing_fraction = {} cannot be packed in the {} x {} m cell ({} grains): after compression {}. Next "
      "to the walls and the intruder grains pack looser than in the bulk (random close packing, about {}), and a "
      "small cell has much of its area there: lower grains.packing_fraction or enlarge the cell",
      scene_.grains.packing_fraction, scene_.cell.width, scene_.cell.height, grains.size(), problem->what,
      kMaxPackingFraction));
}

void Simulation::plan_steps(bool packed) {
  const double duration = scene_.run.duration
                              ? *scene_.run.duration
                              : (scene_.intruder.end - scene_.intruder.start).norm() / scene_.intruder.speed;
  total_steps_ = run_steps(duration, dt_, "run.duration");
  relax_steps_ = packed && scene_.run.relax_time > 0.0 ? run_steps(scene_.run.relax_time, dt_, "run.relax_time") : 0;
  frame_every_ = interval_steps(scene_.run.frame_interval, dt_);
  drag_every_ = interval_steps(scene_.run.drag_interval, dt_);
}

void Simulation::stop_if_asked(std::string_view phase, std::int64_t step) const {
  if (!stop_ || !stop_->requested()) return;
  const int sig = stop_->signal();
  const char* abbrev = sigabbrev_np(sig);
  const std::string name = abbrev ? fmt::format("SIG{}", abbrev) : fmt::format("signal {}", sig);
  if (!phase.empty()) throw Stopped(sig, fmt::format("stopped by {} {}, before the run began", name, phase));
  throw Stopped(sig, fmt::format("stopped by {} at step {} of {} (t = {:.6g} s)", name, step, total_steps_,
                                 static_cast<double>(step) * dt_));
}

void Simulation::fail_blow_up() {
  const BlowUp b = world_->blow_up();
  const std::int64_t step = world_->step_index();
  const double t = world_->time();
  const BlowUpDiagnosis d = diagnose_blow_up(*world_, scene_, rayleigh_time_);
  throw RuntimeFailure(fmt::format("blow-up at step {} (t = {:.6g} s): {}; {}. {}. Frames written so far stay readable",
                                   step, t, b.what, d.evidence, d.advice));
}

RunSummary Simulation::run(EventSink& sink, const ProgressFn& progress) {
  if (!world_) throw std::logic_error("Simulation::run before prepare");
  World& w = *world_;
  RunSummary sum;
  sum.grains = w.grains().size();
  EventBus bus;
  bus.subscribe(sink);
  bus.on_start(info_);

  RunProgress p = start_;
  // Not checkpointed: a resumed run counts the steps of this process.
  const std::int64_t walked_at_start = w.walked_steps();
  const StepWork work_at_start = w.work();
  auto emit_frame = [&] {
    const Frame f = w.make_frame(static_cast<std::size_t>(p.frames++));
    p.held_sum += static_cast<double>(w.held_count()) / std::max<std::size_t>(1, sum.grains);
    bus.on(FrameReady{f});
  };
  if (!resumed_) {
    p.builds_at_start = w.neighbours().build_count();
    p.awake_at_start = w.awake_grain_steps();
    p.wakes_at_start = w.wake_count();
    emit_frame();
  }

  Pacer pacer(progress);
  const double t_end = static_cast<double>(total_steps_) * dt_;
  const auto t0 = Clock::now();
  const double wall_before = p.wall_seconds;
  auto last_checkpoint = t0;
  // Steps go to the world in blocks that end at the next due frame or after kBlock steps
  // (every step when speed.frame_skip = false: each is recorded and builds a frame); then
  // each step's events, drag and progress are handed on in order, as if stepped one by one.
  constexpr std::int64_t kBlock = 1024;
  std::int64_t& s = p.next_step;
  const std::int64_t done_before = s - 1;  // steps of the run before this process (resumed)
  while (s <= total_steps_) {
    const std::int64_t next_frame = (s + frame_every_ - 1) / frame_every_ * frame_every_;
    const std::int64_t last = scene_.speed.frame_skip ? std::min({total_steps_, next_frame, s + kBlock - 1}) : s;
    const bool frame_due = last % frame_every_ == 0;
    const std::int64_t done = w.advance(last - s + 1, frame_due || !scene_.speed.frame_skip);
    std::size_t first_event = 0;
    for (std::int64_t k = 0; k < done; ++k, ++s) {
      const World::StepRecord& r = w.step_records()[static_cast<std::size_t>(k)];
      if (k + 1 == done && w.blow_up().detected) fail_blow_up();
      if (!frame_due && !scene_.speed.frame_skip) {
        const Frame unused = w.make_frame(static_cast<std::size_t>(p.frames));
        ++p.idle_frames;
        p.idle_contacts += static_cast<std::int64_t>(unused.contacts.size());
      }
      for (std::size_t e = first_event; e < r.events_end; ++e) bus.publish(w.events()[e]);
      first_event = r.events_end;
      p.acc_x += r.drag_x;
      p.acc_y += r.drag_y;
      p.acc_max = std::max(p.acc_max, std::hypot(r.drag_x, r.drag_y));
      ++p.acc_n;
      if (s % drag_every_ == 0) {
        DragSample d;
        d.time = r.time;
        d.force[0] = p.acc_x / p.acc_n;
        d.force[1] = p.acc_y / p.acc_n;
        d.force_max = p.acc_max;
        p.drag_sum += std::hypot(d.force[0], d.force[1]);
        ++p.drag_n;
        bus.on(DragSampled{d});
        p.acc_x = p.acc_y = p.acc_max = 0.0;
        p.acc_n = 0;
      }
      if (s % frame_every_ == 0) emit_frame();
      pacer.tick("running", r.time, t_end, s - done_before, total_steps_ - done_before);
    }
    w.clear_events();
    if (s > total_steps_) break;
    const bool stopping = stop_ && stop_->requested();
    if (checkpoint_ && (stopping || seconds_since(last_checkpoint) >= checkpoint_interval_)) {
      p.wall_seconds = wall_before + seconds_since(t0);
      checkpoint_(p);
      last_checkpoint = Clock::now();
    }
    stop_if_asked("", s - 1);
  }
  sum.wall_seconds = wall_before + seconds_since(t0);
  sum.steps = total_steps_;
  sum.frames = static_cast<std::size_t>(p.frames);
  sum.ns_per_grain_step = sum.grains > 0 ? 1e9 * sum.wall_seconds / (static_cast<double>(sum.steps) * sum.grains) : 0.0;
  sum.mean_drag = p.drag_n > 0 ? p.drag_sum / p.drag_n : 0.0;
  sum.neighbour_builds = w.neighbours().build_count() - p.builds_at_start;
  sum.mean_held_fraction = p.held_sum / std::max<std::int64_t>(1, p.frames);
  sum.awake_fraction = static_cast<double>(w.awake_grain_steps() - p.awake_at_start) /
                       std::max(1.0, static_cast<double>(sum.steps) * static_cast<double>(sum.grains));
  sum.wakes = w.wake_count() - p.wakes_at_start;
  sum.walked_steps = w.walked_steps() - walked_at_start;
  sum.work = w.work() - work_at_start;
  sum.idle_frames = p.idle_frames;
  sum.idle_frame_contacts = static_cast<std::size_t>(p.idle_contacts);
  sum.memory_bytes = w.memory_bytes();
  bus.on_finish();
  return sum;
}

}  // namespace chainscope::sim
