// The XDMF companion of a run file (docs/run_file.md, "ParaView (XDMF)"): RUN.xmf next to
// RUN.h5, a small XML file that points into the run file, so that ParaView shows every
// frame as a time step with no conversion. Two time series, one grid a frame each:
//   bodies    points at the centres (topology /bodies/id), with radius, kind, velocity,
//             angular_velocity and angle;
//   contacts  one line per contact between the centres of its two bodies
//             (/contacts/line), with normal_force, tangential_force and network.
// Only HDF5 hyperslabs are used (no XDMF functions), in the syntax of the Xdmf3 reader,
// which is the one ParaView picks for `.xmf`.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace chainscope::sim {

// What the XDMF file describes: a finished run file's frames.
struct XdmfRun {
  std::string run_file_name;                  // the run file as RUN.xmf names it (same folder)
  std::size_t bodies = 0;                     // B
  std::vector<double> times;                  // s, one per frame (F)
  std::vector<std::int64_t> contact_offsets;  // F + 1 entries, as /frames/contact_offset
};

// The XDMF file of a run file: RUN.h5 -> RUN.xmf (the extension replaced; RUN.xmf -> RUN.xmf.xmf).
std::filesystem::path xdmf_path(const std::filesystem::path& run_file);

// The XML text of the XDMF file.
std::string xdmf_text(const XdmfRun& run);

// Writes `path` through `path.part`, renamed at the end. Throws RuntimeFailure naming the
// file if it cannot be written.
void write_xdmf(const std::filesystem::path& path, const XdmfRun& run);

}  // namespace chainscope::sim
