// Creep of the labelled grains of broken chains (docs/chains.md, section 1.6): the
// displacement Delta S_k of grain k from its position at formation, at fractions of the
// lifetime (the nearest tracked frame), total and split parallel / transverse to the
// motion, over d_g; and the ensemble mean over chains by label, separately for parallel and
// transverse chains.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "tracking/chain_events.hpp"
#include "tracking/intruder_motion.hpp"

namespace chainscope::tracking {

struct CreepOptions {
  std::vector<double> fractions{0.0, 0.25, 0.5, 0.75, 1.0};  // of the lifetime, in [0, 1]
  double quiet_threshold = 0.01;  // mean Delta S / d_g under which a label counts as still
  // Throws sim::InputError naming the option if a value is out of range.
  void validate() const;
};

struct CreepPoint {
  std::uint64_t chain = 0;
  std::uint32_t label = 0;  // 1..n
  std::uint32_t body = 0;
  double fraction = 0.0;
  double time = 0.0;           // s, of the nearest tracked frame
  double ds = 0.0;             // |Delta S| / d_g
  double ds_parallel = 0.0;    // Delta S . e / d_g, e the unit direction of motion
  double ds_transverse = 0.0;  // Delta S . e_perp / d_g, e_perp = (-e_y, e_x)
};

// Index into history of the tracked frame nearest to time t (ties: the earlier one).
std::size_t nearest_frame(const ChainHistory& history, double t);

// Creep points of one chain, label-major within each fraction (fraction, then label 1..n).
std::vector<CreepPoint> chain_creep(const ChainRecord& chain, const ChainHistory& history,
                                    const Eigen::Vector2d& motion_unit, double d_g,
                                    std::span<const double> fractions);

struct CreepMean {
  ChainOrientation orientation = ChainOrientation::kParallel;
  double fraction = 0.0;
  std::uint32_t label = 0;
  std::size_t chains = 0;  // chains with this label
  // Means over those chains, and standard errors (sample std / sqrt(chains); NaN below 2).
  double ds_mean = 0.0, ds_stderr = 0.0;
  double ds_parallel_mean = 0.0, ds_parallel_stderr = 0.0;
  double ds_transverse_mean = 0.0, ds_transverse_stderr = 0.0;
};

// Sums by (orientation, fraction, label); means on demand.
class CreepEnsemble {
 public:
  explicit CreepEnsemble(std::vector<double> fractions);
  void add(ChainOrientation orientation, std::span<const CreepPoint> points);
  // Ordered by orientation (parallel first), fraction, label.
  std::vector<CreepMean> means() const;
  std::size_t chains(ChainOrientation orientation) const { return chains_[static_cast<int>(orientation)]; }

 private:
  struct Sums {
    std::size_t n = 0;
    double s[3] = {0, 0, 0}, ss[3] = {0, 0, 0};  // ds, ds_parallel, ds_transverse
  };
  std::size_t fraction_index(double f) const;
  std::vector<double> fractions_;
  std::vector<std::vector<Sums>> sums_[2];  // [orientation][fraction index][label - 1]
  std::size_t chains_[2] = {0, 0};
};

// The first label from which the mean creep stays under `threshold` for every larger label
// of this orientation and fraction; nullopt if even the last label is at or above it or
// there are no chains.
std::optional<std::uint32_t> first_quiet_label(std::span<const CreepMean> means, ChainOrientation orientation,
                                               double fraction, double threshold);

// Listens to the tracker and collects creep of every reported broken chain.
class CreepCollector final : public ChainListener {
 public:
  explicit CreepCollector(CreepOptions options = {});
  void on_start(const sim::RunInfo& info) override;
  void on(const FrameTracked& e) override;
  void on(const ChainBroken& e) override;

  const CreepOptions& options() const { return options_; }
  const std::vector<CreepPoint>& points() const { return points_; }
  const CreepEnsemble& ensemble() const { return ensemble_; }

 private:
  CreepOptions options_;
  IntruderMotion motion_;  // creep is measured along the intruder's direction of motion
  double d_g_ = 1.0;
  std::vector<CreepPoint> points_;
  CreepEnsemble ensemble_;
};

}  // namespace chainscope::tracking
