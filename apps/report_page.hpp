// The report page of a run (docs/report.md): one self-contained HTML file, DIR/report.html,
// built from what the other commands left in DIR: the tables are read back from their
// CSV files (drag/, fabric/, chains/), the figures are their PNG files, embedded in the
// page, and each section links to the CSV files it was made from. No script, no
// stylesheet or picture outside the page.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sim/model/run_info.hpp"
#include "sim/scene/scene.hpp"

namespace chainscope::apps {

struct ReportPageInput {
  std::filesystem::path run_file;
  sim::RunInfo info;
  sim::Scene scene;  // parsed from info.scene_toml
  bool complete = true;
  std::size_t frames = 0;
  double first_time = 0.0, last_time = 0.0;  // s, of the frames
  double mean_contacts = 0.0;                 // per frame
  std::filesystem::path folder;               // DIR, holding drag/, fabric/, chains/
  std::filesystem::path network_picture;      // the force network of one frame (PNG)
  double network_time = 0.0;                  // s, that frame's time
  std::optional<std::uint64_t> drawn_chain;   // the chain of chains/chain_<ID>_*.png
};

// Writes `folder/report.html`; returns its path. Throws InputError if a file the page is
// made from is missing or cannot be read, or the page cannot be written.
std::filesystem::path write_report_page(const ReportPageInput& input);

}  // namespace chainscope::apps
