// chainscope info RUN.h5 [--scene]: a readable summary of a run file (docs/run_file.md;
// docs/cli.md, section 4).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"
#include "sim/run_state.hpp"

namespace chainscope::apps {

namespace {

struct InfoOptions {
  std::string run_file;
  bool print_scene = false;
};

std::string human_bytes(std::uintmax_t bytes) {
  const char* units[] = {"B", "KB", "MB", "GB", "TB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1000.0 && u < 4) {
    v /= 1000.0;
    ++u;
  }
  return u == 0 ? fmt::format("{} B", bytes) : fmt::format("{:.1f} {}", v, units[u]);
}

void row(const char* label, const std::string& text) { fmt::print("{:<18}{}\n", label, text); }

// Grains grouped by radius (to a nanometre): "4800 small (d = 4 mm), 3100 large (d = 5 mm)".
std::string grain_summary(const sim::Bodies& bodies) {
  std::map<long long, std::size_t> by_radius;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies.kind[i] == static_cast<std::uint8_t>(sim::BodyKind::kGrain))
      ++by_radius[std::llround(bodies.radius[i] * 1e9)];
  std::size_t total = 0;
  for (const auto& [r, n] : by_radius) total += n;
  std::string text = fmt::format("{}", total);
  if (by_radius.empty()) return text;
  const auto diameter_mm = [](long long r_nm) { return 2.0 * static_cast<double>(r_nm) * 1e-6; };
  if (by_radius.size() == 2) {
    const auto small = *by_radius.begin();
    const auto large = *by_radius.rbegin();
    return fmt::format("{}: {} small (d = {:.4g} mm), {} large (d = {:.4g} mm)", text, small.second,
                       diameter_mm(small.first), large.second, diameter_mm(large.first));
  }
  if (by_radius.size() == 1)
    return fmt::format("{}, all d = {:.4g} mm", text, diameter_mm(by_radius.begin()->first));
  const auto [rmin, rmax] = std::minmax_element(bodies.radius.begin(), bodies.radius.end());
  return fmt::format("{}, {} sizes, d = {:.4g} .. {:.4g} mm", text, by_radius.size(), 2e3 * *rmin, 2e3 * *rmax);
}

// Whether `simulate --resume` can continue an unfinished run, and from where.
std::string resume_text(const std::filesystem::path& path, const sim::RunInfo& info) {
  const std::filesystem::path run_file = sim::run_file_of_part(path);
  if (run_file.empty()) return "not a .part: nothing to resume";
  const std::filesystem::path state = sim::run_state_path(run_file);
  std::error_code ec;
  if (!std::filesystem::exists(state, ec)) return fmt::format("no checkpoint ({} is missing): rerun the scene", state.string());
  try {
    const sim::RunStateFile file(state);
    const sim::RunCheckpoint& c = file.checkpoint();
    if (c.run_id != info.run_id) return fmt::format("{} is the checkpoint of another run: rerun the scene", state.string());
    const std::int64_t step = c.progress.next_step - 1;
    return fmt::format("from step {} (t = {:.6g} s, {} frames): chainscope simulate --resume {}", step,
                       static_cast<double>(step) * info.dt, c.progress.frames, path.string());
  } catch (const sim::InputError& e) {
    return e.what();
  }
}

void run_info(const InfoOptions& o) {
  const std::filesystem::path path = o.run_file;
  const sim::RunReader reader(path);
  const sim::RunInfo& info = reader.info();
  const sim::Scene& scene = reader.scene();
  const std::size_t frames = reader.frame_count();
  const sim::RunWriterOptions stored = reader.stored_output();
  const bool has_scene = !info.scene_toml.empty();

  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  row("file", fmt::format("{} ({})", path.string(), ec ? std::string("size unknown") : human_bytes(size)));
  row("format", fmt::format("chainscope-run version 1, written by chainscope {}", info.chainscope_version));
  row("created", info.run_id.empty() ? info.created : fmt::format("{} (run id {})", info.created, info.run_id));
  // A run that stopped (a failure, a signal, a full disk) says why in stop_reason; a
  // killed one, or one still going, has none (docs/run_file.md).
  const std::string why = reader.stop_reason().empty()
                              ? std::string("the run is still going, or was killed")
                              : fmt::format("stopped: {}", reader.stop_reason());
  row("status", reader.complete()
                    ? std::string("complete")
                    : frames == 0 ? fmt::format("incomplete: no frame was completed ({})", why)
                                  : fmt::format("incomplete: readable up to frame {} ({} frames, counted from 0; {})",
                                                frames - 1, frames, why));
  if (!reader.complete()) row("resume", resume_text(path, info));
  row("grains", grain_summary(info.bodies));
  const std::int64_t intruder = info.bodies.intruder_index();
  if (intruder >= 0) {
    const auto i = static_cast<std::size_t>(intruder);
    std::string text = fmt::format("body {}, d = {:.4g} mm, m = {:.4g} g", intruder, 2e3 * info.bodies.radius[i],
                                   1e3 * info.bodies.mass[i]);
    if (has_scene) {
      const sim::Scene::Intruder& in = scene.intruder;
      text += fmt::format(", ({:.4g}, {:.4g}) -> ({:.4g}, {:.4g}) m", in.start.x(), in.start.y(), in.end.x(), in.end.y());
      if (in.drive == sim::IntruderDrive::kSpeed)
        text += fmt::format(" at {:.4g} mm/s", 1e3 * in.speed);
      else if (in.drive == sim::IntruderDrive::kSpring)
        text += fmt::format(", pulled by a spring of {:.4g} N/m whose far end moves at {:.4g} mm/s", in.spring_stiffness,
                            1e3 * in.speed);
      else
        text += fmt::format(", pushed by a constant {:.4g} N", in.force);
    }
    row("intruder", text);
    row("", fmt::format("its floor friction {:.4g} N is not part of F_D (add it if needed)", info.intruder_floor_friction));
  } else {
    row("intruder", "none");
  }
  const sim::WallBox& w = info.walls;
  row("cell", fmt::format("{:.4g} x {:.4g} m (x {:.4g} .. {:.4g}, y {:.4g} .. {:.4g})", w.xmax - w.xmin, w.ymax - w.ymin,
                          w.xmin, w.xmax, w.ymin, w.ymax));
  row("dt", fmt::format("{:.4g} s", info.dt));

  const std::vector<double> times = reader.frame_times();
  if (frames == 0) {
    row("frames", "0");
  } else {
    const double interval = frames > 1 ? (times.back() - times.front()) / static_cast<double>(frames - 1) : 0.0;
    row("frames", fmt::format("{}, t = {:.6g} .. {:.6g} s{}", frames, times.front(), times.back(),
                              frames > 1 ? fmt::format(", every {:.4g} s", interval) : std::string()));
  }
  const std::vector<std::int64_t> offsets = reader.contact_offsets();
  if (!stored.contacts) {
    row("contacts", "not stored (output.contacts = false)");
  } else if (frames > 0) {
    row("contacts", fmt::format("{:.1f} per frame (mean), {} stored",
                                static_cast<double>(offsets.back()) / static_cast<double>(frames), offsets.back()));
  } else {
    row("contacts", "0");
  }
  if (!stored.frames) row("positions", "not stored (output.frames = false)");

  const std::vector<sim::DragSample> drag = reader.read_drag();
  if (drag.empty()) {
    row("drag", "no samples");
  } else {
    double sum = 0.0;
    for (const auto& d : drag) sum += std::hypot(d.force[0], d.force[1]);
    row("drag", fmt::format("{} samples, t = {:.6g} .. {:.6g} s, mean |F_D| = {:.4g} N", drag.size(), drag.front().time,
                            drag.back().time, sum / static_cast<double>(drag.size())));
  }
  const std::vector<sim::ContactEvent> events = reader.read_events();
  std::size_t made = 0;
  for (const auto& e : events) made += e.kind == sim::ContactEventKind::kMade;
  if (!stored.events)
    row("events", "not stored (output.events = false)");
  else
    row("events", fmt::format("{}: {} contacts made, {} broken", events.size(), made, events.size() - made));

  if (has_scene) {
    const auto& g = scene.grains;
    row("scene", fmt::format("phi = {:.4g}, d = {:.4g} / {:.4g} mm, N_s:N_l = {:.4g}:{:.4g}, seed {}{}", g.packing_fraction,
                             1e3 * g.diameters[0], 1e3 * g.diameters[1], g.number_ratio[0], g.number_ratio[1], g.seed,
                             g.file.empty() ? std::string() : fmt::format(", grains from {}", g.file)));
    row("", fmt::format("materials: grains {}, intruder {}, walls {}", g.material, scene.intruder.material,
                        scene.walls.material));
    const auto& c = scene.contacts;
    row("", fmt::format("restitution gg {:.3g}, gi {:.3g}, gw {:.3g}; friction gg {:.3g}, gi {:.3g}, gw {:.3g}",
                        c.grain_grain.restitution, c.grain_intruder.restitution, c.grain_wall.restitution,
                        c.grain_grain.friction, c.grain_intruder.friction, c.grain_wall.friction));
    const auto& b = scene.basal;
    row("", fmt::format("basal: rule {}{}, dynamic {:.3g}, static {:.3g}, intruder {:.3g}, v' = {:.3g} m/s, scale {:.3g}",
                        sim::basal_rule_name(b.rule),
                        b.rule == sim::BasalRule::kCreep
                            ? fmt::format(" (creep_time {:.3g} s, crossing {})", b.creep_time,
                                          sim::kCreepCrossingNames[static_cast<std::size_t>(b.creep_crossing)])
                            : "",
                        b.grain_dynamic, b.grain_static, b.intruder_dynamic, b.threshold_speed, b.scale));
    const auto& r = scene.run;
    row("", fmt::format("run: duration {}, frame_interval {:.4g} s, drag_interval {:.4g} s",
                        r.duration ? fmt::format("{:.4g} s", *r.duration) : std::string("travel"), r.frame_interval,
                        r.drag_interval));
    row("", "(the whole resolved scene: chainscope info --scene FILE)");
  } else {
    row("scene", "not stored");
  }
  if (o.print_scene) fmt::print("\n{}", info.scene_toml);
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto opts = std::make_shared<InfoOptions>();
  auto* cmd = app.add_subcommand("info", "Summarise a run file: format, status, bodies, frames, contacts, drag, events");
  cmd->add_option("run", opts->run_file, "Run file (HDF5) written by chainscope simulate, or the .part of a killed run")
      ->required();
  cmd->add_flag("--scene", opts->print_scene, "Also print the resolved scene stored in the file (TOML)");
  cmd->callback([opts] { run_info(*opts); });
}

}  // namespace chainscope::apps
