#include "apps/run_writer_options.hpp"

#include "graph/network.hpp"

namespace chainscope::apps {

sim::RunWriterOptions run_writer_options(const sim::Scene& scene) {
  sim::RunWriterOptions o;
  o.frames = scene.output.frames;
  o.contacts = scene.output.contacts;
  o.events = scene.output.events;
  o.networks = [](std::span<const sim::ContactRecord> contacts, std::vector<std::uint8_t>& network) {
    graph::classify_contacts(contacts, graph::NetworkOptions{}, network);
  };
  return o;
}

}  // namespace chainscope::apps
