// Figures of the chain report (cairo), each next to the CSV it is drawn from:
//  - creep profile of one chain: Delta S / d_g against label, one curve per instant (creep.csv);
//  - the ensemble mean profile by orientation with standard errors (creep_mean.csv);
//  - F_D(t) around the chosen chain's break with the last-present and broken instants
//    marked, and every break aligned at its last-present instant (drag_breaks.csv);
//  - the chain drawn on the force network just after formation and just after the break,
//    zoomed on the chain (chain_<ID>_network.csv).
// The force network is drawn by apps/network_drawing.hpp, as in `chainscope render`.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "graph/contact_graph.hpp"
#include "sim/model/run_info.hpp"
#include "tracking/break_drag.hpp"
#include "tracking/chain_events.hpp"
#include "tracking/creep.hpp"

namespace chainscope::apps {

// The force network of one frame, kept compactly for a figure drawn at the end of the run
// (positions and contacts with their force and bearing flag; ~20 bytes per contact).
struct NetworkSnapshot {
  struct Link {
    std::uint32_t a = 0;
    std::int32_t b = 0;  // body or wall id
    float force = 0.0f;  // N, by the report's measure
    float point[2] = {0.0f, 0.0f};
    bool bearing = false;
  };
  std::size_t frame = 0;
  double time = 0.0;
  double threshold = 0.0;  // N, the bearing threshold of the frame
  std::vector<float> position;  // [B][2]
  std::vector<Link> links;
  static std::shared_ptr<const NetworkSnapshot> capture(const sim::Frame& frame, const graph::ContactGraph& graph);
};

// `instant` is "formed" or "broken"; appends that picture's rows to `csv` (the caller
// writes the header) and draws `png`.
void draw_chain_on_network(const sim::RunInfo& info, const NetworkSnapshot& snap, const tracking::ChainRecord& chain,
                           std::string_view instant, const std::filesystem::path& png, std::string& csv);

void plot_chain_creep(const tracking::ChainRecord& chain, std::span<const tracking::CreepPoint> points,
                      const std::filesystem::path& png);
void plot_creep_mean(std::span<const tracking::CreepMean> means, double threshold, const std::filesystem::path& png);
void plot_drag_breaks(std::span<const tracking::BreakDrag> breaks, std::uint64_t chosen,
                      const std::filesystem::path& png);

}  // namespace chainscope::apps
