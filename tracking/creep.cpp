#include "tracking/creep.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/model/errors.hpp"

namespace chainscope::tracking {

void CreepOptions::validate() const {
  if (fractions.empty()) throw sim::InputError("creep fractions are empty: give at least one value in [0, 1]");
  for (const double f : fractions)
    if (!(f >= 0.0 && f <= 1.0))
      throw sim::InputError(fmt::format("creep fraction {} is out of range: use values in [0, 1]", f));
  if (!(quiet_threshold > 0.0))
    throw sim::InputError(fmt::format("creep threshold {} is out of range: use a value > 0 (in d_g)", quiet_threshold));
}

std::size_t nearest_frame(const ChainHistory& history, double t) {
  const auto& times = history.times;
  if (times.empty()) return 0;
  // times are increasing: the nearest is at the first time >= t or just before it.
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it == times.begin()) return 0;
  if (it == times.end()) return times.size() - 1;
  const auto i = static_cast<std::size_t>(it - times.begin());
  return (t - times[i - 1] <= times[i] - t) ? i - 1 : i;
}

std::vector<CreepPoint> chain_creep(const ChainRecord& chain, const ChainHistory& history,
                                    const Eigen::Vector2d& motion_unit, double d_g,
                                    std::span<const double> fractions) {
  std::vector<CreepPoint> out;
  if (history.size() == 0) return out;
  const Eigen::Vector2d e = motion_unit;
  const Eigen::Vector2d e_perp(-e.y(), e.x());
  const double lifetime = chain.lifetime();
  out.reserve(fractions.size() * chain.size());
  for (const double f : fractions) {
    const std::size_t k = nearest_frame(history, chain.formed_time + f * lifetime);
    for (std::uint32_t label = 1; label <= chain.size(); ++label) {
      const Eigen::Vector2d ds = history.position(k, label) - history.position(0, label);
      CreepPoint p;
      p.chain = chain.id;
      p.label = label;
      p.body = chain.bodies[label - 1];
      p.fraction = f;
      p.time = history.times[k];
      p.ds = ds.norm() / d_g;
      p.ds_parallel = ds.dot(e) / d_g;
      p.ds_transverse = ds.dot(e_perp) / d_g;
      out.push_back(p);
    }
  }
  return out;
}

CreepEnsemble::CreepEnsemble(std::vector<double> fractions) : fractions_(std::move(fractions)) {
  for (auto& s : sums_) s.assign(fractions_.size(), {});
}

std::size_t CreepEnsemble::fraction_index(double f) const {
  for (std::size_t i = 0; i < fractions_.size(); ++i)
    if (fractions_[i] == f) return i;
  return fractions_.size();
}

void CreepEnsemble::add(ChainOrientation orientation, std::span<const CreepPoint> points) {
  const int o = static_cast<int>(orientation);
  ++chains_[o];
  for (const auto& p : points) {
    const std::size_t fi = fraction_index(p.fraction);
    if (fi == fractions_.size() || p.label == 0) continue;
    auto& by_label = sums_[o][fi];
    if (by_label.size() < p.label) by_label.resize(p.label);
    auto& s = by_label[p.label - 1];
    const double v[3] = {p.ds, p.ds_parallel, p.ds_transverse};
    ++s.n;
    for (int c = 0; c < 3; ++c) {
      s.s[c] += v[c];
      s.ss[c] += v[c] * v[c];
    }
  }
}

std::vector<CreepMean> CreepEnsemble::means() const {
  std::vector<CreepMean> out;
  for (const auto o : {ChainOrientation::kParallel, ChainOrientation::kTransverse}) {
    for (std::size_t fi = 0; fi < fractions_.size(); ++fi) {
      const auto& by_label = sums_[static_cast<int>(o)][fi];
      for (std::size_t l = 0; l < by_label.size(); ++l) {
        const auto& s = by_label[l];
        if (s.n == 0) continue;
        const double n = static_cast<double>(s.n);
        double mean[3], se[3];
        for (int c = 0; c < 3; ++c) {
          mean[c] = s.s[c] / n;
          // Sample variance from the sums, clamped at 0 against rounding.
          const double var = s.n > 1 ? std::max(0.0, (s.ss[c] - n * mean[c] * mean[c]) / (n - 1.0)) : 0.0;
          se[c] = s.n > 1 ? std::sqrt(var / n) : std::numeric_limits<double>::quiet_NaN();
        }
        out.push_back({o, fractions_[fi], static_cast<std::uint32_t>(l + 1), s.n, mean[0], se[0], mean[1], se[1],
                       mean[2], se[2]});
      }
    }
  }
  return out;
}

std::optional<std::uint32_t> first_quiet_label(std::span<const CreepMean> means, ChainOrientation orientation,
                                               double fraction, double threshold) {
  std::optional<std::uint32_t> quiet;
  std::uint32_t last = 0;
  for (const auto& m : means) {
    if (m.orientation != orientation || m.fraction != fraction) continue;
    last = std::max(last, m.label);
  }
  if (last == 0) return std::nullopt;
  // Walk down from the last label while the mean stays under the threshold.
  std::vector<double> by_label(last + 1, std::numeric_limits<double>::infinity());
  for (const auto& m : means)
    if (m.orientation == orientation && m.fraction == fraction) by_label[m.label] = m.ds_mean;
  for (std::uint32_t l = last; l >= 1; --l) {
    if (!(by_label[l] < threshold)) break;
    quiet = l;
  }
  return quiet;
}

CreepCollector::CreepCollector(CreepOptions options)
    : options_((options.validate(), std::move(options))), ensemble_(options_.fractions) {}

void CreepCollector::on_start(const sim::RunInfo& info) {
  motion_.reset(info);
  d_g_ = info.geometry.mean_grain_diameter();
  points_.clear();
  ensemble_ = CreepEnsemble(options_.fractions);
}

void CreepCollector::on(const FrameTracked& e) { motion_.see(e.frame); }

void CreepCollector::on(const ChainBroken& e) {
  auto pts = chain_creep(e.chain, e.history, motion_.direction(), d_g_, options_.fractions);
  ensemble_.add(e.chain.orientation, pts);
  points_.insert(points_.end(), pts.begin(), pts.end());
}

}  // namespace chainscope::tracking
