#include "graph/network.hpp"

namespace chainscope::graph {

std::string_view network_name(Network n) {
  switch (n) {
    case Network::kAll: return "all";
    case Network::kBearing: return "bearing";
    case Network::kDissipative: return "dissipative";
  }
  return "?";
}

double mean_contact_force(std::span<const sim::ContactRecord> contacts, ForceMeasure measure) {
  if (contacts.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& c : contacts) sum += contact_force(c, measure);
  return sum / static_cast<double>(contacts.size());
}

double bearing_threshold(std::span<const sim::ContactRecord> contacts, const NetworkOptions& options) {
  return options.threshold ? *options.threshold : mean_contact_force(contacts, options.measure);
}

void classify_contacts(std::span<const sim::ContactRecord> contacts, const NetworkOptions& options,
                       std::vector<std::uint8_t>& network) {
  const double threshold = bearing_threshold(contacts, options);
  network.resize(contacts.size());
  for (std::size_t i = 0; i < contacts.size(); ++i)
    network[i] = static_cast<std::uint8_t>(is_bearing(contact_force(contacts[i], options.measure), threshold)
                                               ? Network::kBearing
                                               : Network::kDissipative);
}

}  // namespace chainscope::graph
