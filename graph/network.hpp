// The bearing/dissipative split of a frame's contacts (docs/analyses.md, section 2). The
// contact force f of a contact is its normal force f_n by default, or the total
// |F| = sqrt(f_n^2 + f_t^2); a contact is bearing if f is above the threshold (the mean f over
// all the frame's contacts, walls and intruder included, unless a fixed value is given),
// dissipative otherwise. This header is the one place the rule is written.
#pragma once
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "sim/model/frame.hpp"

namespace chainscope::graph {

enum class ForceMeasure : std::uint8_t { kNormal, kTotal };

enum class Network : std::uint8_t { kAll = 0, kBearing = 1, kDissipative = 2 };
inline constexpr Network kNetworks[] = {Network::kAll, Network::kBearing, Network::kDissipative};
inline constexpr std::size_t kNetworkCount = 3;

// "all", "bearing", "dissipative": the names used in report files.
std::string_view network_name(Network n);

struct NetworkOptions {
  ForceMeasure measure = ForceMeasure::kNormal;
  std::optional<double> threshold;  // N; nullopt: the mean f of the frame's contacts
};

// f of one contact by the chosen measure, N. Rounded to float like the stored forces, so
// every analysis (fabric, chains) classifies a contact the same way.
inline float contact_force(const sim::ContactRecord& c, ForceMeasure measure) {
  if (measure == ForceMeasure::kNormal) return c.normal_force;
  const double fn = c.normal_force, ft = c.tangential_force;
  return static_cast<float>(std::sqrt(fn * fn + ft * ft));
}

// Mean f over all contacts (N), summed in double in file order; 0 for a frame without contacts.
double mean_contact_force(std::span<const sim::ContactRecord> contacts, ForceMeasure measure);

// The frame's bearing threshold, N.
double bearing_threshold(std::span<const sim::ContactRecord> contacts, const NetworkOptions& options);

// Strictly above the threshold: bearing. Equal or below: dissipative.
inline bool is_bearing(float force, double threshold) { return static_cast<double>(force) > threshold; }

// The network of each contact (Network::kBearing or kDissipative as a byte), one per
// contact in order: what the run file stores in /contacts/network (sim::ContactNetworks).
void classify_contacts(std::span<const sim::ContactRecord> contacts, const NetworkOptions& options,
                       std::vector<std::uint8_t>& network);

}  // namespace chainscope::graph
