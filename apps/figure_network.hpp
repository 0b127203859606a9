// The force-network picture of one frame (the study's force-chain figures): the whole cell
// with its walls, the network drawn by apps/network_drawing.hpp (grains as disks, contacts
// as segments whose width grows with the contact force, bearing orange over dissipative
// navy, the intruder in red), the cavity behind the intruder outlined in blue, and a
// caption. PNG or SVG by the file's extension (cairo).
#pragma once
#include <filesystem>

#include "graph/cavity.hpp"
#include "graph/network.hpp"
#include "sim/model/run_info.hpp"

namespace chainscope::apps {

struct NetworkPictureOptions {
  graph::NetworkOptions network;
  graph::CavityOptions cavity;
  int width_px = 1600;  // picture width; the height follows the cell's aspect ratio
  bool show_cavity = true;
};

// Throws InputError for an extension other than .png/.svg, std::runtime_error if cairo fails.
void draw_network(const sim::RunInfo& info, const sim::Frame& frame, const NetworkPictureOptions& options,
                  const std::filesystem::path& path);

}  // namespace chainscope::apps
