// XDMF companion of a run file (docs/run_file.md, "ParaView (XDMF)").
//
// A hyperslab is written in the Xdmf3 form `FILE:/dataset|START:STRIDE:COUNT:DIMS`, each
// part one number per dimension, DIMS the dataset's full shape. ParaView's Xdmf3 reader
// (the default for .xmf) reads it; it does not evaluate ItemType="HyperSlab" or function
// items in geometry (it crashes on them), and a Polyvertex topology needs its
// connectivity, hence /bodies/id.
#include "sim/io/xdmf_writer.hpp"

#include <fmt/format.h>

#include "sim/model/errors.hpp"
#include "sim/io/whole_file.hpp"
#include "sim/io/xml_escape.hpp"

namespace chainscope::sim {

namespace {

// Rows `start .. start + count` of a dataset of shape `dims`, read as an array of `shape`.
struct Slab {
  std::vector<std::size_t> start, count, dims, shape;
};

// One HDF5-backed DataItem; `type` is an XDMF NumberType, `precision` its bytes.
void data_item(fmt::memory_buffer& out, const std::string& file, const char* dataset, const char* type,
               int precision, const Slab& slab) {
  auto join = [](const std::vector<std::size_t>& v) { return fmt::format("{}", fmt::join(v, " ")); };
  const std::vector<std::size_t> ones(slab.dims.size(), 1);
  fmt::format_to(std::back_inserter(out),
                 R"(<DataItem Dimensions="{}" NumberType="{}" Precision="{}" Format="HDF">{}:{}|{}:{}:{}:{}</DataItem>)",
                 join(slab.shape), type, precision, file, dataset, join(slab.start), join(ones), join(slab.count),
                 join(slab.dims));
}

// An HDF5-backed DataItem of a whole dataset (no hyperslab).
void whole_item(fmt::memory_buffer& out, const std::string& file, const char* dataset, const char* type,
                int precision, std::size_t rows) {
  fmt::format_to(std::back_inserter(out), R"(<DataItem Dimensions="{}" NumberType="{}" Precision="{}" Format="HDF">{}:{}</DataItem>)",
                 rows, type, precision, file, dataset);
}

void attribute(fmt::memory_buffer& out, const char* name, const char* kind, const char* center) {
  fmt::format_to(std::back_inserter(out), R"(<Attribute Name="{}" AttributeType="{}" Center="{}">)", name, kind, center);
}


// Frame k of the bodies: points at the centres with the per-body fields.
void bodies_grid(fmt::memory_buffer& out, const std::string& file, const XdmfRun& run, std::size_t k) {
  const std::size_t F = run.times.size(), B = run.bodies;
  const Slab xy{{k, 0, 0}, {1, B, 2}, {F, B, 2}, {B, 2}};
  const Slab per_body{{k, 0}, {1, B}, {F, B}, {B}};
  fmt::format_to(std::back_inserter(out),
                 "<Grid Name=\"bodies {}\" GridType=\"Uniform\">\n<Time Value=\"{}\"/>\n"
                 "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\">",
                 k, run.times[k], B);
  whole_item(out, file, "/bodies/id", "UInt", 4, B);
  out.append(std::string_view("</Topology>\n<Geometry GeometryType=\"XY\">"));
  data_item(out, file, "/frames/position", "Float", 4, xy);
  out.append(std::string_view("</Geometry>\n"));
  attribute(out, "radius", "Scalar", "Node");
  whole_item(out, file, "/bodies/radius", "Float", 8, B);
  out.append(std::string_view("</Attribute>\n"));
  attribute(out, "kind", "Scalar", "Node");
  whole_item(out, file, "/bodies/kind", "UChar", 1, B);
  out.append(std::string_view("</Attribute>\n"));
  attribute(out, "velocity", "Vector", "Node");
  data_item(out, file, "/frames/velocity", "Float", 4, xy);
  out.append(std::string_view("</Attribute>\n"));
  for (const char* name : {"angular_velocity", "angle"}) {
    attribute(out, name, "Scalar", "Node");
    data_item(out, file, fmt::format("/frames/{}", name).c_str(), "Float", 4, per_body);
    out.append(std::string_view("</Attribute>\n"));
  }
  out.append(std::string_view("</Grid>\n"));
}

// Frame k of the contacts: lines between body centres, on the bodies' points.
void contacts_grid(fmt::memory_buffer& out, const std::string& file, const XdmfRun& run, std::size_t k) {
  const std::size_t F = run.times.size(), B = run.bodies;
  const auto M = static_cast<std::size_t>(run.contact_offsets.back());
  const auto first = static_cast<std::size_t>(run.contact_offsets[k]);
  const auto m = static_cast<std::size_t>(run.contact_offsets[k + 1]) - first;
  const Slab per_contact{{first}, {m}, {M}, {m}};
  fmt::format_to(std::back_inserter(out),
                 "<Grid Name=\"contacts {}\" GridType=\"Uniform\">\n<Time Value=\"{}\"/>\n"
                 "<Topology TopologyType=\"Polyline\" NumberOfElements=\"{}\" NodesPerElement=\"2\">",
                 k, run.times[k], m);
  data_item(out, file, "/contacts/line", "Int", 4, Slab{{first, 0}, {m, 2}, {M, 2}, {m, 2}});
  out.append(std::string_view("</Topology>\n<Geometry GeometryType=\"XY\">"));
  data_item(out, file, "/frames/position", "Float", 4, Slab{{k, 0, 0}, {1, B, 2}, {F, B, 2}, {B, 2}});
  out.append(std::string_view("</Geometry>\n"));
  for (const char* name : {"normal_force", "tangential_force"}) {
    attribute(out, name, "Scalar", "Cell");
    data_item(out, file, fmt::format("/contacts/{}", name).c_str(), "Float", 4, per_contact);
    out.append(std::string_view("</Attribute>\n"));
  }
  attribute(out, "network", "Scalar", "Cell");
  data_item(out, file, "/contacts/network", "UChar", 1, per_contact);
  out.append(std::string_view("</Attribute>\n</Grid>\n"));
}

}  // namespace

std::filesystem::path xdmf_path(const std::filesystem::path& run_file) {
  std::filesystem::path p = run_file;
  if (p.extension() == ".xmf") return p += ".xmf";  // never the run file itself
  p.replace_extension(".xmf");
  return p;
}

std::string xdmf_text(const XdmfRun& run) {
  const std::string file = xml_escaped(run.run_file_name);
  const std::size_t F = run.times.size();
  const bool contacts = !run.contact_offsets.empty() && run.contact_offsets.back() > 0;
  fmt::memory_buffer out;
  out.append(std::string_view("<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"));
  // Two time series, so that ParaView shows them as two blocks (a spatial collection per
  // frame would come out as pieces of one block, which filters cannot tell apart).
  out.append(std::string_view("<Grid Name=\"bodies\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"));
  for (std::size_t k = 0; k < F; ++k) bodies_grid(out, file, run, k);
  out.append(std::string_view("</Grid>\n"));
  if (contacts) {  // none in a run with output.contacts = false
    out.append(std::string_view("<Grid Name=\"contacts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"));
    for (std::size_t k = 0; k < F; ++k) contacts_grid(out, file, run, k);
    out.append(std::string_view("</Grid>\n"));
  }
  out.append(std::string_view("</Domain>\n</Xdmf>\n"));
  return fmt::to_string(out);
}

void write_xdmf(const std::filesystem::path& path, const XdmfRun& run) {
  if (!write_whole_file(path, xdmf_text(run)))
    throw RuntimeFailure(fmt::format("cannot write the XDMF file '{}' (for ParaView); the run file itself is "
                                     "complete",
                                     path.string()));
}

}  // namespace chainscope::sim
