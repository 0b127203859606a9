#include "apps/chains_report.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "apps/chains_figures.hpp"
#include "sim/io/csv_writer.hpp"
#include "apps/report_options.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::apps {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string join(const std::vector<std::uint32_t>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s.push_back(' ');
    s += std::to_string(v[i]);
  }
  return s;
}
template <class T>
std::string or_empty(const std::optional<T>& v) {
  return v ? fmt::format("{}", *v) : std::string();
}

// Longer lifetime first; then more grains; then the lower id.
bool draws_better(const tracking::ChainRecord& a, const tracking::ChainRecord& b) {
  if (a.lifetime() != b.lifetime()) return a.lifetime() > b.lifetime();
  if (a.size() != b.size()) return a.size() > b.size();
  return a.id < b.id;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

struct ChainReport::Impl final : tracking::ChainListener {
  using Snap = std::shared_ptr<const NetworkSnapshot>;

  ChainReportOptions opt;
  std::filesystem::path dir;  // DIR/chains
  tracking::ChainTracker tracker;
  tracking::CreepCollector creep;
  tracking::BreakDragCollector drag;
  sim::RunInfo info;
  double t_c = kNaN;  // s, d_g / V0 with V0 the intruder's mean speed over the frames (set at the end)
  std::map<std::uint64_t, tracking::ChainRecord> chains;  // by id, final at break / end

  // Snapshots of the force network for the per-chain figures: formation frames not yet
  // claimed (min lifetime > 0), the formation frame of each candidate alive chain, and the
  // chain chosen so far.
  std::deque<std::pair<std::size_t, Snap>> recent;  // (tracked index, snapshot)
  std::map<std::uint64_t, Snap> alive_snap;
  struct Drawn {
    tracking::ChainRecord chain;
    Snap formed, broken;
  };
  std::optional<Drawn> drawn;
  ChainReportTotals totals;

  Impl(const ChainReportOptions& o, std::filesystem::path out)
      : opt(o), tracker(o.tracker), creep(o.creep), drag(o.drag) {
    dir = make_report_folder(out, "chains");
    tracker.subscribe(creep);
    tracker.subscribe(drag);
    tracker.subscribe(*this);
  }

  bool candidate(std::uint64_t id) const { return opt.figures && (!opt.chain || *opt.chain == id); }

  void on_start(const sim::RunInfo& i) override { info = i; }

  void on(const tracking::ChainFormed& e) override {
    chains[e.chain.id] = e.chain;
    if (!candidate(e.chain.id)) return;
    Snap s;
    if (e.chain.formed_frame == e.frame.index) {
      s = NetworkSnapshot::capture(e.frame, e.graph);
    } else {
      for (const auto& [k, r] : recent)
        if (r->frame == e.chain.formed_frame) s = r;
    }
    if (s) alive_snap[e.chain.id] = s;
  }

  void on(const tracking::FrameTracked& e) override {
    const std::size_t m = opt.tracker.min_lifetime_frames;
    if (m == 0 || !opt.figures) return;
    // A chain formed here is reported m tracked frames later: keep this frame until then.
    if (e.chains_formed > 0) recent.emplace_back(e.tracked_index, NetworkSnapshot::capture(e.frame, e.graph));
    while (!recent.empty() && recent.front().first + m < e.tracked_index + 1) recent.pop_front();
  }

  void on(const tracking::ChainBroken& e) override {
    chains[e.chain.id] = e.chain;
    auto it = alive_snap.find(e.chain.id);
    if (it == alive_snap.end()) return;
    Snap formed = std::move(it->second);
    alive_snap.erase(it);
    const bool better = opt.chain || !drawn || !drawn->broken || draws_better(e.chain, drawn->chain);
    if (better) drawn = Drawn{e.chain, std::move(formed), NetworkSnapshot::capture(e.frame, e.graph)};
  }

  void on(const tracking::ChainUnbroken& e) override {
    chains[e.chain.id] = e.chain;
    auto it = alive_snap.find(e.chain.id);
    if (it == alive_snap.end()) return;
    // An unbroken chain is drawn only if no chain broke (or it is the one asked for).
    if (opt.chain || !drawn || (!drawn->broken && draws_better(e.chain, drawn->chain)))
      drawn = Drawn{e.chain, it->second, nullptr};
    alive_snap.erase(it);
  }

  void write();
  void write_figures(const std::vector<tracking::CreepMean>& means);
  void print_summary(const std::vector<tracking::CreepMean>& means) const;
};

void ChainReport::Impl::write() {
  {
    sim::CsvWriter w(dir / "chains.csv",
                {"chain", "n_grains", "formed_time", "last_time", "broken_time", "lifetime", "lifetime_over_tc",
                 "broken_link", "orientation", "reaches_wall", "bodies", "formed_frame", "last_frame",
                 "broken_frame", "lifetime_frames", "angle_deg", "missing_links", "longest_seen"});
    for (const auto& [id, c] : chains)
      w.row(id, c.size(), c.formed_time, c.last_time, or_empty(c.broken_time), c.lifetime(), c.lifetime() / t_c,
            or_empty(c.broken_link()), tracking::to_string(c.orientation), c.reaches_wall ? 1 : 0, join(c.bodies),
            c.formed_frame, c.last_frame, or_empty(c.broken_frame), c.lifetime_frames, c.angle_deg,
            join(c.missing_links), c.longest_seen);
  }
  // Creep rows by chain, then fraction, then label.
  auto points = creep.points();
  std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    if (a.chain != b.chain) return a.chain < b.chain;
    if (a.fraction != b.fraction) return a.fraction < b.fraction;
    return a.label < b.label;
  });
  {
    sim::CsvWriter w(dir / "creep.csv",
                {"chain", "label", "body", "fraction", "time", "ds", "ds_parallel", "ds_transverse"});
    for (const auto& p : points) w.row(p.chain, p.label, p.body, p.fraction, p.time, p.ds, p.ds_parallel, p.ds_transverse);
  }
  const auto means = creep.ensemble().means();
  {
    sim::CsvWriter w(dir / "creep_mean.csv",
                {"orientation", "fraction", "label", "ds_mean", "ds_stderr", "chains", "ds_parallel_mean",
                 "ds_parallel_stderr", "ds_transverse_mean", "ds_transverse_stderr"});
    for (const auto& m : means)
      w.row(tracking::to_string(m.orientation), m.fraction, m.label, m.ds_mean, m.ds_stderr, m.chains,
            m.ds_parallel_mean, m.ds_parallel_stderr, m.ds_transverse_mean, m.ds_transverse_stderr);
  }
  {
    sim::CsvWriter w(dir / "creep_extent.csv", {"orientation", "fraction", "threshold", "still_from_label", "last_label", "chains"});
    for (const auto o : {tracking::ChainOrientation::kParallel, tracking::ChainOrientation::kTransverse})
      for (const double f : opt.creep.fractions) {
        std::uint32_t last = 0;
        for (const auto& m : means)
          if (m.orientation == o && m.fraction == f) last = std::max(last, m.label);
        w.row(tracking::to_string(o), f, opt.creep.quiet_threshold,
              or_empty(tracking::first_quiet_label(means, o, f, opt.creep.quiet_threshold)), last,
              creep.ensemble().chains(o));
      }
  }
  {
    sim::CsvWriter w(dir / "breaks.csv",
                {"chain", "broken_link", "orientation", "n_grains", "last_time", "broken_time", "fd_last", "fd_broken",
                 "fd_before_mean", "fd_after_mean", "fd_change", "window", "complete"});
    sim::CsvWriter s(dir / "drag_breaks.csv", {"chain", "time", "time_from_last", "fx", "fy", "magnitude"});
    for (const auto& b : drag.breaks()) {
      const auto it = chains.find(b.chain);
      const std::size_t n = it != chains.end() ? it->second.size() : 0;
      w.row(b.chain, b.broken_link, tracking::to_string(b.orientation), n, b.last_time, b.broken_time, b.fd_last,
            b.fd_broken, b.fd_before_mean, b.fd_after_mean, b.fd_after_mean - b.fd_before_mean, b.window,
            b.complete ? 1 : 0);
      for (const auto& d : b.samples)
        s.row(b.chain, d.time, d.time - b.last_time, d.force[0], d.force[1], tracking::drag_magnitude(d));
    }
  }
  totals.frames_tracked = tracker.stats().frames_tracked;
  totals.chains = chains.size();
  for (const auto& [id, c] : chains) (c.broken() ? totals.broken : totals.alive_at_end)++;
  if (opt.figures) write_figures(means);
  if (opt.print_summary) print_summary(means);
}

void ChainReport::Impl::write_figures(const std::vector<tracking::CreepMean>& means) {
  if (!means.empty()) plot_creep_mean(means, opt.creep.quiet_threshold, dir / "creep_mean.png");
  if (!drawn) return;
  const auto& c = drawn->chain;
  totals.drawn_chain = c.id;
  std::string rows = "instant,time,kind,body_a,body_b,x_a,y_a,x_b,y_b,radius,force,bearing,label\n";
  if (drawn->formed) draw_chain_on_network(info, *drawn->formed, c, "formed", dir / fmt::format("chain_{}_formed.png", c.id), rows);
  if (drawn->broken) draw_chain_on_network(info, *drawn->broken, c, "broken", dir / fmt::format("chain_{}_broken.png", c.id), rows);
  {
    std::FILE* f = std::fopen((dir / fmt::format("chain_{}_network.csv", c.id)).c_str(), "wb");
    if (!f) throw sim::InputError("cannot write " + (dir / fmt::format("chain_{}_network.csv", c.id)).string());
    std::fwrite(rows.data(), 1, rows.size(), f);
    std::fclose(f);
  }
  if (c.broken()) {
    plot_chain_creep(c, creep.points(), dir / fmt::format("creep_chain_{}.png", c.id));
    plot_drag_breaks(drag.breaks(), c.id, dir / "drag_breaks.png");
  } else if (!drag.breaks().empty()) {
    plot_drag_breaks(drag.breaks(), 0, dir / "drag_breaks.png");
  }
}

void ChainReport::Impl::print_summary(const std::vector<tracking::CreepMean>& means) const {
  const auto& st = tracker.stats();
  const auto& o = opt.tracker;
  fmt::print("chains: {} frames tracked of {}; theta_max {:g} deg, n_min {}, min lifetime {} frames\n",
             st.frames_tracked, st.frames_seen, o.extraction.theta_max_deg, o.extraction.n_min, o.min_lifetime_frames);
  std::size_t par = 0, par_broken = 0, walls = 0;
  std::vector<double> life;
  for (const auto& [id, c] : chains) {
    if (c.orientation == tracking::ChainOrientation::kParallel) {
      ++par;
      par_broken += c.broken() ? 1 : 0;
    }
    walls += c.reaches_wall ? 1 : 0;
    if (c.broken()) life.push_back(c.lifetime());
  }
  fmt::print("  {} chains found ({} parallel, {} transverse; {} reach a wall), {} broken, {} alive at the end",
             chains.size(), par, chains.size() - par, walls, totals.broken, totals.alive_at_end);
  if (st.chains_too_short) fmt::print(", {} shorter-lived ignored", st.chains_too_short);
  fmt::print("\n");
  if (!life.empty()) {
    double mean = 0, mx = 0;
    for (const double v : life) mean += v, mx = std::max(mx, v);
    mean /= static_cast<double>(life.size());
    fmt::print("  lifetime of broken chains: mean {:.4g} s ({:.3g} t_c), median {:.4g} s, max {:.4g} s "
               "(t_c = d_g / V0 = {:.4g} s)\n",
               mean, mean / t_c, median(life), mx, t_c);
  }
  const double f_end = *std::max_element(opt.creep.fractions.begin(), opt.creep.fractions.end());
  for (const auto orient : {tracking::ChainOrientation::kParallel, tracking::ChainOrientation::kTransverse}) {
    const std::size_t n = creep.ensemble().chains(orient);
    if (n == 0) continue;
    std::uint32_t last = 0;
    double first = kNaN;
    for (const auto& m : means)
      if (m.orientation == orient && m.fraction == f_end) {
        last = std::max(last, m.label);
        if (m.label == 1) first = m.ds_mean;
      }
    const auto still = tracking::first_quiet_label(means, orient, f_end, opt.creep.quiet_threshold);
    fmt::print("  creep, {} broken chains ({}): label 1 moved {:.3g} d_g by the end of the lifetime; ",
               tracking::to_string(orient), n, first);
    if (still && *still == 1) fmt::print("every label stays under {:g} d_g (no creep)\n", opt.creep.quiet_threshold);
    else if (still) fmt::print("creep extends over labels 1-{}, under {:g} d_g from label {} on\n", *still - 1,
                               opt.creep.quiet_threshold, *still);
    else fmt::print("creep extends over all labels 1-{} (none stays under {:g} d_g)\n", last, opt.creep.quiet_threshold);
  }
  if (!drag.breaks().empty()) {
    double before = 0, after = 0;
    std::size_t nb = 0, na = 0;
    for (const auto& b : drag.breaks()) {
      if (!std::isnan(b.fd_before_mean)) before += b.fd_before_mean, ++nb;
      if (!std::isnan(b.fd_after_mean)) after += b.fd_after_mean, ++na;
    }
    fmt::print("  F_D around breaks (window {:.4g} s): mean {:.4g} N before, {:.4g} N after\n", drag.window(),
               nb ? before / static_cast<double>(nb) : kNaN, na ? after / static_cast<double>(na) : kNaN);
  }
  if (drawn)
    fmt::print("  figures of chain {} ({} grains, lifetime {:.4g} s{})\n", drawn->chain.id, drawn->chain.size(),
               drawn->chain.lifetime(),
               drawn->chain.broken_link() ? fmt::format(", broken link {}", *drawn->chain.broken_link()) : ", unbroken");
  else if (opt.chain && opt.figures)
    fmt::print("  chain {} was not found ({} chains): no per-chain figures\n", *opt.chain, chains.size());
  fmt::print("  files: {}/\n", dir.string());
}

ChainReport::ChainReport(const ChainReportOptions& options, std::filesystem::path out_dir)
    : impl_(std::make_unique<Impl>(options, std::move(out_dir))) {}
ChainReport::~ChainReport() = default;
void ChainReport::on_start(const sim::RunInfo& info) { impl_->tracker.on_start(info); }
void ChainReport::on(const sim::FrameReady& e) { impl_->tracker.on(e); }
void ChainReport::on(const sim::DragSampled& e) { impl_->tracker.on(e); }
void ChainReport::on_finish() {
  impl_->tracker.on_finish();
  const double v0 = impl_->tracker.intruder_speed();
  impl_->t_c = v0 > 0 ? impl_->tracker.mean_grain_diameter() / v0 : kNaN;
  // A failure to write the report must not stop other sinks (e.g. the run writer in-situ):
  // it is kept in totals().error, which the command reports once, as a run-time failure.
  try {
    impl_->write();
  } catch (const std::exception& e) {
    impl_->totals.error = e.what();
  }
}
const ChainReportTotals& ChainReport::totals() const { return impl_->totals; }
const std::filesystem::path& ChainReport::folder() const { return impl_->dir; }

std::unique_ptr<sim::EventSink> make_chain_report(const ChainReportOptions& options, std::filesystem::path out_dir) {
  return std::make_unique<ChainReport>(options, std::move(out_dir));
}

}  // namespace chainscope::apps
