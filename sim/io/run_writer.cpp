// HDF5 run writer (layout, chunking and measurements in docs/run_file.md).
//
// Crash safety: every dataset and attribute is created in on_start(), then the file enters
// SWMR write mode (latest file format), in which HDF5 keeps the file structurally valid at
// every flush. Drag samples and contact events are buffered and written just before the
// frame that follows them; the file is flushed after each frame, so a killed run leaves a
// `.part` file whose frames up to the last flush are complete.
//
// Size: in SWMR mode HDF5 never frees the old place of a filtered chunk that is rewritten
// with a new size (readers may still be reading it), so appending a few rows at a time to
// a compressed 1-D dataset leaks most of the file. During the run, per-frame datasets are
// therefore compressed only where a chunk is written once (one frame a chunk), and
// /contacts and /events are stored unfiltered (fixed-size chunks, rewritten in place).
// on_finish() then writes the final file: frame chunks copied as they are, contacts and
// events compressed, `complete = 1`; it replaces `<path>` only at the very end.
#include "sim/io/run_writer.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <system_error>

#include "sim/io/disk_reserve.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/hdf5_handle.hpp"
#include "sim/io/part_lock.hpp"
#include "sim/io/run_reader.hpp"
#include "sim/io/xdmf_writer.hpp"

namespace chainscope::sim {
namespace {

// Rows per chunk of the 1-D index datasets (/frames/time, step, contact_offset; /drag).
// Unfiltered: tiny per frame, rewritten in place at each flush.
constexpr hsize_t kIndexChunk = 512;
// Rows per chunk of /contacts and /events: 32 KiB per f32 column. In the final file they
// are compressed; a frame of the base case (~10,000 contacts) touches two chunks a column.
constexpr hsize_t kRowChunk = 8192;
// Deflate level of the compressed datasets (with shuffle). On base-case frames it is
// 2 % smaller than level 1 for 7 % more write time; 6 and 9 gain under 1 % more at 2-12x
// the time (docs/run_file.md, section 4).
constexpr unsigned kDeflateLevel = 4;
// Disk space reserved beyond a frame's own bytes (sim/io/disk_reserve.hpp): HDF5's metadata of
// a flush (chunk indices, object headers, the superblock), and the closing of a run that
// stops, which also writes its stop_reason.
constexpr std::uint64_t kMetadataReserve = 256 * 1024;

std::string utc_now_iso8601() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::array<char, 32> buf{};
  std::strftime(buf.data(), buf.size(), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf.data();
}

// The extendible datasets, in the order they are created.
enum Series : std::size_t {
  kFrameTime, kFrameStep, kPosition, kVelocity, kAngle, kOmega, kIntruderPosition, kIntruderVelocity,
  kIntruderDriveForce, kOffset,
  kContactA, kContactB, kNormalForce, kTangentialForce, kNormal, kPoint, kLine, kNetwork,
  kDragTime, kDragForce, kDragForceMax,
  kEventTime, kEventStep, kEventKind, kEventA, kEventB,
  kSeriesCount
};

// How one series is stored. Frame state: one chunk a frame, always compressed (each chunk
// is written once). Contacts and events: compressed in the final file only.
enum class Filter { kNone, kAlways, kFinalOnly };

struct SeriesSpec {
  const char* group;
  const char* name;
  hid_t (*file_type)();  // a function: HDF5's type ids are not constants
  int width;             // values per row: 0 = one per body, -2 = two per body, else 1 or 2
  hsize_t chunk_rows;
  Filter filter;
  const char* units;
  const char* description;
};

hid_t f64() { return H5T_IEEE_F64LE; }
hid_t f32() { return H5T_IEEE_F32LE; }
hid_t i64() { return H5T_STD_I64LE; }
hid_t i32() { return H5T_STD_I32LE; }
hid_t u32() { return H5T_STD_U32LE; }
hid_t u8() { return H5T_STD_U8LE; }

constexpr std::array<SeriesSpec, kSeriesCount> kSpecs{{
    {"frames", "time", f64, 1, kIndexChunk, Filter::kNone, "s",
     "time of the frame; 0 = end of relaxation, when the intruder starts"},
    {"frames", "step", i64, 1, kIndexChunk, Filter::kNone, "1", "integration step of the frame"},
    {"frames", "position", f32, -2, 1, Filter::kAlways, "m", "body centres [frame, body, (x, y)]"},
    {"frames", "velocity", f32, -2, 1, Filter::kAlways, "m/s", "body velocities [frame, body, (vx, vy)]"},
    {"frames", "angle", f32, 0, 1, Filter::kAlways, "rad", "body rotation angles [frame, body], counter-clockwise"},
    {"frames", "angular_velocity", f32, 0, 1, Filter::kAlways, "rad/s",
     "body angular velocities [frame, body], counter-clockwise"},
    {"frames", "intruder_position", f64, 2, kIndexChunk, Filter::kNone, "m",
     "the intruder's centre [frame, (x, y)], whatever output_frames says (0 without an intruder)"},
    {"frames", "intruder_velocity", f64, 2, kIndexChunk, Filter::kNone, "m/s",
     "the intruder's velocity [frame, (vx, vy)]"},
    {"frames", "intruder_drive_force", f64, 1, kIndexChunk, Filter::kNone, "N",
     "force of the intruder's drive along its path (intruder.drive): the spring's, the constant force, or under "
     "\"speed\" what holds it to V0 against the grains and its floor friction"},
    {"frames", "contact_offset", i64, 1, kIndexChunk, Filter::kNone, "1",
     "contacts of frame f are rows offset[f] .. offset[f+1]-1 of /contacts"},
    {"contacts", "body_a", u32, 1, kRowChunk, Filter::kFinalOnly, "1", "a body index"},
    {"contacts", "body_b", i32, 1, kRowChunk, Filter::kFinalOnly, "1",
     "a body index, or -1 left, -2 right, -3 bottom, -4 top wall"},
    {"contacts", "normal_force", f32, 1, kRowChunk, Filter::kFinalOnly, "N",
     "normal force, >= 0; the force of a on b is fn n + ft t"},
    {"contacts", "tangential_force", f32, 1, kRowChunk, Filter::kFinalOnly, "N",
     "tangential force, signed along t = (-n_y, n_x)"},
    {"contacts", "normal", f32, 2, kRowChunk, Filter::kFinalOnly, "1", "unit normal from a towards b [contact, (x, y)]"},
    {"contacts", "point", f32, 2, kRowChunk, Filter::kFinalOnly, "m", "contact point [contact, (x, y)]"},
    {"contacts", "line", i32, 2, kRowChunk, Filter::kFinalOnly, "1",
     "the contact as a line between body centres, for viewers: (body_a, body_b), or (body_a, body_a) for a "
     "wall contact"},
    {"contacts", "network", u8, 1, kRowChunk, Filter::kFinalOnly, "1",
     "1 bearing, 2 dissipative (f_n above or not above the frame's mean f_n), 0 not classified"},
    {"drag", "time", f64, 1, kIndexChunk, Filter::kNone, "s", "end of the sample interval"},
    {"drag", "force", f64, 2, kIndexChunk, Filter::kNone, "N",
     "resultant of grain forces on the intruder, mean over the interval [sample, (x, y)]"},
    {"drag", "force_max", f64, 1, kIndexChunk, Filter::kNone, "N",
     "largest magnitude of the resultant within the interval"},
    {"events", "time", f64, 1, kRowChunk, Filter::kFinalOnly, "s", "time of the event"},
    {"events", "step", i64, 1, kRowChunk, Filter::kFinalOnly, "1", "integration step of the event"},
    {"events", "kind", u8, 1, kRowChunk, Filter::kFinalOnly, "1", "1 contact made, 2 contact broken"},
    {"events", "body_a", u32, 1, kRowChunk, Filter::kFinalOnly, "1", "a body index"},
    {"events", "body_b", i32, 1, kRowChunk, Filter::kFinalOnly, "1",
     "a body index, or -1 left, -2 right, -3 bottom, -4 top wall"},
}};

// "group/name" of every series, in order.
std::vector<std::string> series_names() {
  std::vector<std::string> names;
  for (const SeriesSpec& spec : kSpecs) names.push_back(fmt::format("{}/{}", spec.group, spec.name));
  return names;
}

// One open run file: the layout and appending. Used for the `.part` file during the run
// and for the final file written by on_finish().
class RunFile {
 public:
  RunFile(std::filesystem::path path, h5::Handle file) : path_(std::move(path)), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw RuntimeFailure(fmt::format("writing run file '{}': {} ({})", path_.string(), what, h5::error_stack_text()));
  }
  void check(herr_t status, const char* what) const {
    if (status < 0) fail(what);
  }
  hid_t check_id(hid_t id, const std::string& what) const {
    if (id < 0) fail(what);
    return id;
  }

  hid_t file() const { return file_; }
  hid_t series(Series s) const { return series_[s]; }
  hsize_t rows(Series s) const { return rows_[s]; }
  const std::filesystem::path& path() const { return path_; }

  // Creates every group, dataset and attribute. `final_file`: compress contacts and events.
  void create_layout(const RunInfo& info, const RunWriterOptions& options, bool final_file) {
    const hid_t root = file_.get();
    attr_string(root, "format", h5::kFormatName);
    attr_int(root, "format_version", h5::kFormatVersion);
    attr_string(root, "chainscope_version", CHAINSCOPE_VERSION);
    attr_string(root, "scene_toml", info.scene_toml);
    attr_string(root, "created", info.created);
    attr_string(root, "run_id", info.run_id);
    attr_double(root, "dt", info.dt);
    attr_double(root, "intruder_floor_friction", info.intruder_floor_friction);
    attr_int(root, "output_frames", options.frames ? 1 : 0);
    attr_int(root, "output_contacts", options.contacts ? 1 : 0);
    attr_int(root, "output_events", options.events ? 1 : 0);
    // 1 only in the final file, once everything is in; a killed run's `.part` keeps 0.
    attr_int(root, "complete", 0);

    const Bodies& b = info.bodies;
    bodies_ = b.size();
    {
      h5::Handle g = make_group("bodies");
      write_fixed(g, "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, b.radius, "m",
                  "disk radius; grains 0..N-1, then the intruder at index N");
      write_fixed(g, "mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, b.mass, "kg", "mass");
      write_fixed(g, "kind", H5T_STD_U8LE, H5T_NATIVE_UINT8, b.kind, "1", "0 grain, 1 intruder");
      std::vector<std::uint32_t> id(b.size());
      for (std::size_t i = 0; i < id.size(); ++i) id[i] = static_cast<std::uint32_t>(i);
      write_fixed(g, "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, id, "1",
                  "0 .. B-1, the body index (the points of the XDMF view)");
    }
    {
      h5::Handle g = make_group("walls");
      attr_double(g, "xmin", info.walls.xmin);
      attr_double(g, "xmax", info.walls.xmax);
      attr_double(g, "ymin", info.walls.ymin);
      attr_double(g, "ymax", info.walls.ymax);
      attr_string(g, "units", "m");
    }
    std::array<h5::Handle, 4> groups;
    const char* names[] = {"frames", "contacts", "drag", "events"};
    for (std::size_t i = 0; i < groups.size(); ++i) groups[i] = make_group(names[i]);
    for (std::size_t s = 0; s < kSeriesCount; ++s) {
      const SeriesSpec& spec = kSpecs[s];
      const std::size_t g = std::find_if(std::begin(names), std::end(names),
                                         [&](const char* n) { return std::string_view(n) == spec.group; }) -
                            std::begin(names);
      const bool filtered = spec.filter == Filter::kAlways || (spec.filter == Filter::kFinalOnly && final_file);
      series_[s] = make_series(groups[g], spec, filtered);
      rows_[s] = 0;
    }
    const std::int64_t zero = 0;
    append(kOffset, 1, H5T_NATIVE_INT64, &zero);
  }

  // Why a run that did not finish stopped (root attribute stop_reason).
  void set_stop_reason(const std::string& reason) { attr_string(file_, "stop_reason", reason); }

  void set_complete() {
    h5::Handle a = h5::attribute(H5Aopen(file_, "complete", H5P_DEFAULT));
    if (!a.valid()) fail("cannot open attribute complete");
    const int one = 1;
    check(H5Awrite(a, H5T_NATIVE_INT, &one), "cannot set attribute complete");
  }

  // The row shape of a series: {} for scalars, {2}, {B} or {B, 2}.
  std::vector<hsize_t> row_shape(Series s) const {
    const int w = kSpecs[s].width;
    if (w == 0) return {bodies_};
    if (w == -2) return {bodies_, 2};
    if (w == 2) return {2};
    return {};
  }

  // Adds `n` rows at the end of a series, for chunks written directly.
  void extend(Series s, hsize_t n) {
    std::vector<hsize_t> dims{rows_[s] + n};
    for (hsize_t d : row_shape(s)) dims.push_back(d);
    check(H5Dset_extent(series_[s], dims.data()), kSpecs[s].name);
    rows_[s] += n;
  }

  // Appends `n` rows at the end of a series.
  void append(Series s, hsize_t n, hid_t mem_type, const void* data) {
    if (n == 0) return;
    const std::vector<hsize_t> shape = row_shape(s);
    for (hsize_t d : shape)
      if (d == 0) return;  // zero bodies: nothing to store
    std::vector<hsize_t> dims{rows_[s] + n}, start{rows_[s]}, count{n};
    for (hsize_t d : shape) {
      dims.push_back(d);
      start.push_back(0);
      count.push_back(d);
    }
    const char* what = kSpecs[s].name;
    check(H5Dset_extent(series_[s], dims.data()), what);
    h5::Handle fs = h5::space(H5Dget_space(series_[s]));
    check(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), what);
    h5::Handle ms = h5::space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
    check(H5Dwrite(series_[s], mem_type, ms, fs, H5P_DEFAULT, data), what);
    rows_[s] += n;
  }

  void flush() { check(H5Fflush(file_, H5F_SCOPE_LOCAL), "flush"); }

  // Closes every dataset, then the file; false if HDF5 reported an error.
  bool close() {
    bool ok = true;
    for (auto& h : series_) ok = h.reset() && ok;
    return file_.reset() && ok;
  }

 private:
  h5::Handle make_group(const char* name) {
    return h5::group(check_id(H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                              fmt::format("cannot create group {}", name)));
  }

  void attr_string(hid_t obj, const char* name, const std::string& value) {
    if (!h5::write_string_attribute(obj, name, value)) fail(fmt::format("cannot write attribute {}", name));
  }
  void attr_scalar(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, const void* value) {
    h5::Handle sp = h5::space(H5Screate(H5S_SCALAR));
    h5::Handle a = h5::attribute(check_id(H5Acreate2(obj, name, file_type, sp, H5P_DEFAULT, H5P_DEFAULT),
                                          fmt::format("cannot create attribute {}", name)));
    check(H5Awrite(a, mem_type, value), name);
  }
  void attr_double(hid_t obj, const char* name, double v) { attr_scalar(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v); }
  void attr_int(hid_t obj, const char* name, int v) { attr_scalar(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, &v); }

  void describe(hid_t ds, const char* units, const char* description) {
    attr_string(ds, "units", units);
    attr_string(ds, "description", description);
  }

  template <class T>
  void write_fixed(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, const std::vector<T>& values,
                   const char* units, const char* description) {
    const hsize_t n = values.size();
    h5::Handle sp = h5::space(H5Screate_simple(1, &n, nullptr));
    h5::Handle ds = h5::dataset(check_id(H5Dcreate2(loc, name, file_type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                         fmt::format("cannot create dataset {}", name)));
    if (n > 0) check(H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), name);
    describe(ds, units, description);
  }

  // An extendible dataset: first dimension unlimited and initially 0.
  h5::Handle make_series(hid_t loc, const SeriesSpec& spec, bool filtered) {
    std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{spec.chunk_rows};
    for (hsize_t n : row_shape_of(spec)) {
      dims.push_back(n);
      // A zero-length fixed dimension cannot hold a chunk of 1: make it unlimited instead.
      maxdims.push_back(n == 0 ? H5S_UNLIMITED : n);
      chunk.push_back(n == 0 ? 1 : n);
    }
    const int rank = static_cast<int>(dims.size());
    h5::Handle sp = h5::space(H5Screate_simple(rank, dims.data(), maxdims.data()));
    h5::Handle dcpl = h5::plist(H5Pcreate(H5P_DATASET_CREATE));
    check(H5Pset_chunk(dcpl, rank, chunk.data()), "chunk layout");
    if (filtered) {
      check(H5Pset_shuffle(dcpl), "shuffle filter");
      check(H5Pset_deflate(dcpl, kDeflateLevel), "deflate filter");
    }
    h5::Handle ds = h5::dataset(check_id(H5Dcreate2(loc, spec.name, spec.file_type(), sp, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                                         fmt::format("cannot create dataset {}/{}", spec.group, spec.name)));
    describe(ds, spec.units, spec.description);
    return ds;
  }

  std::vector<hsize_t> row_shape_of(const SeriesSpec& spec) const {
    if (spec.width == 0) return {bodies_};
    if (spec.width == -2) return {bodies_, 2};
    if (spec.width == 2) return {2};
    return {};
  }

  std::filesystem::path path_;
  h5::Handle file_;
  hsize_t bodies_ = 0;
  std::array<h5::Handle, kSeriesCount> series_;
  std::array<hsize_t, kSeriesCount> rows_{};
};

// `swmr`: the `.part` file, in the latest format that SWMR needs (readers need HDF5 >= 1.10).
// The final file uses the 1.8 format, which older MATLAB and ParaView builds read too.
h5::Handle create_file(const std::filesystem::path& path, bool swmr) {
  h5::Handle fapl = h5::plist(H5Pcreate(H5P_FILE_ACCESS));
  if (swmr)
    H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  else
    H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18);
  return h5::file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl));
}

// Copies every series of the `.part` file into `dst`: all its rows, or the first
// `limits[s]` of series s (a resumed run: the rows of its checkpoint). Frame chunks are
// copied as stored (already compressed); contacts and events are read and rewritten in
// blocks of whole chunks, which compresses them in the final file.
void copy_series(hid_t src_file, RunFile& dst, const std::vector<std::uint64_t>* limits = nullptr) {
  std::vector<unsigned char> buf;
  for (std::size_t s = 0; s < kSeriesCount; ++s) {
    const SeriesSpec& spec = kSpecs[s];
    const std::string name = fmt::format("/{}/{}", spec.group, spec.name);
    h5::Handle src = h5::dataset(H5Dopen2(src_file, name.c_str(), H5P_DEFAULT));
    if (!src.valid()) dst.fail(fmt::format("cannot reopen {} of the .part file", name));
    h5::Handle space = h5::space(H5Dget_space(src));
    const int rank = H5Sget_simple_extent_ndims(space);
    std::array<hsize_t, 3> dims{0, 1, 1};
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    // /frames/contact_offset already holds its leading 0 in dst.
    const hsize_t skip = s == kOffset ? 1 : 0;
    hsize_t available = dims[0];
    if (limits) {
      if (available < (*limits)[s])
        dst.fail(fmt::format("the .part holds {} rows of {}, fewer than the {} of its checkpoint", available, name,
                             (*limits)[s]));
      available = (*limits)[s];
    }
    const hsize_t rows = available > skip ? available - skip : 0;
    if (rows == 0) continue;
    h5::Handle file_type = h5::type(H5Dget_type(src));
    h5::Handle mem_type = h5::type(H5Tget_native_type(file_type, H5T_DIR_ASCEND));
    const std::size_t row_bytes = H5Tget_size(mem_type) * dims[1] * dims[2];
    if (spec.filter == Filter::kAlways) {
      // One frame a chunk, filters identical in both files: copy the stored bytes.
      dst.extend(static_cast<Series>(s), rows);
      for (hsize_t f = 0; f < rows; ++f) {
        const hsize_t offset[3] = {f, 0, 0};
        hsize_t bytes = 0;
        uint32_t mask = 0;
        if (H5Dget_chunk_storage_size(src, offset, &bytes) < 0) dst.fail(fmt::format("cannot size a chunk of {}", name));
        buf.resize(bytes);
        if (H5Dread_chunk(src, H5P_DEFAULT, offset, &mask, buf.data()) < 0 ||
            H5Dwrite_chunk(dst.series(static_cast<Series>(s)), H5P_DEFAULT, mask, offset, bytes, buf.data()) < 0)
          dst.fail(fmt::format("cannot copy frame {} of {}", f, name));
      }
      continue;
    }
    for (hsize_t first = skip; first < skip + rows; first += kRowChunk) {
      const hsize_t n = std::min<hsize_t>(kRowChunk, skip + rows - first);
      buf.resize(n * row_bytes);
      const hsize_t start[3] = {first, 0, 0};
      const hsize_t count[3] = {n, dims[1], dims[2]};
      h5::Handle fs = h5::space(H5Dget_space(src));
      h5::Handle ms = h5::space(H5Screate_simple(rank, count, nullptr));
      if (H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
          H5Dread(src, mem_type, ms, fs, H5P_DEFAULT, buf.data()) < 0)
        dst.fail(fmt::format("cannot read rows of {} back from the .part file", name));
      dst.append(static_cast<Series>(s), n, mem_type, buf.data());
    }
  }
}

}  // namespace

struct RunWriter::Impl {
  std::filesystem::path path;
  std::filesystem::path part;
  PartLock lock;  // held from before `.part` is created until the run file has its name
  RunWriterOptions options;
  RunInfo info;  // kept for the final file
  std::unique_ptr<RunFile> file;
  bool started = false;
  bool finished = false;
  // Nothing more may go into the `.part`: a write failed (HDF5 may have left part of a
  // flush; the file stays as it is on disk), or the disk had no room for the next frame.
  bool broken = false;
  bool full = false;
  hsize_t bodies = 0;
  hsize_t frames = 0;
  hsize_t contacts = 0;
  XdmfRun xdmf;  // frame times and contact offsets, for the XDMF file
  std::string warning;  // the XDMF file could not be written
  // A resumed run: the run it continues, and the rows of its checkpoint.
  const RunReader* source = nullptr;
  RunFileRows resume_rows;

  // Waiting for the next frame (or the end): written together so a flush never splits them.
  std::vector<DragSample> pending_drag;
  std::vector<ContactEvent> pending_events;

  // Column buffers reused from frame to frame.
  std::vector<std::uint32_t> u32;
  std::vector<std::int32_t> i32;
  std::vector<float> fa, fb, fc, fd;
  std::vector<double> da, db, dc;
  std::vector<std::int64_t> i64;
  std::vector<std::uint8_t> u8;
  std::vector<std::int32_t> line;

  void write_pending() {
    RunFile& f = *file;
    if (!pending_drag.empty()) {
      const hsize_t n = pending_drag.size();
      da.resize(n);
      db.resize(2 * n);
      dc.resize(n);
      for (hsize_t i = 0; i < n; ++i) {
        da[i] = pending_drag[i].time;
        db[2 * i] = pending_drag[i].force[0];
        db[2 * i + 1] = pending_drag[i].force[1];
        dc[i] = pending_drag[i].force_max;
      }
      // time last: a reader counts a sample once all three have it.
      f.append(kDragForce, n, H5T_NATIVE_DOUBLE, db.data());
      f.append(kDragForceMax, n, H5T_NATIVE_DOUBLE, dc.data());
      f.append(kDragTime, n, H5T_NATIVE_DOUBLE, da.data());
      pending_drag.clear();
    }
    if (!pending_events.empty()) {
      const hsize_t n = pending_events.size();
      da.resize(n);
      i64.resize(n);
      u8.resize(n);
      u32.resize(n);
      i32.resize(n);
      for (hsize_t i = 0; i < n; ++i) {
        const ContactEvent& ev = pending_events[i];
        da[i] = ev.time;
        i64[i] = ev.step;
        u8[i] = static_cast<std::uint8_t>(ev.kind);
        u32[i] = ev.body_a;
        i32[i] = ev.body_b;
      }
      f.append(kEventStep, n, H5T_NATIVE_INT64, i64.data());
      f.append(kEventKind, n, H5T_NATIVE_UINT8, u8.data());
      f.append(kEventA, n, H5T_NATIVE_UINT32, u32.data());
      f.append(kEventB, n, H5T_NATIVE_INT32, i32.data());
      f.append(kEventTime, n, H5T_NATIVE_DOUBLE, da.data());
      pending_events.clear();
    }
  }

  void write_frame(const Frame& fr) {
    RunFile& f = *file;
    const hsize_t nb = bodies;
    if (options.frames) {
      if (fr.position.size() != 2 * nb || fr.velocity.size() != 2 * nb || fr.angle.size() != nb ||
          fr.angular_velocity.size() != nb)
        throw RuntimeFailure(fmt::format(
            "writing run file '{}': frame {} has {} positions, {} velocities, {} angles and {} angular "
            "velocities for {} bodies; each must hold one value (two for vectors) per body",
            part.string(), frames, fr.position.size() / 2, fr.velocity.size() / 2, fr.angle.size(),
            fr.angular_velocity.size(), nb));
      f.append(kPosition, 1, H5T_NATIVE_FLOAT, fr.position.data());
      f.append(kVelocity, 1, H5T_NATIVE_FLOAT, fr.velocity.data());
      f.append(kAngle, 1, H5T_NATIVE_FLOAT, fr.angle.data());
      f.append(kOmega, 1, H5T_NATIVE_FLOAT, fr.angular_velocity.data());
    }
    hsize_t m = 0;
    if (options.contacts && !fr.contacts.empty()) {
      m = fr.contacts.size();
      u32.resize(m);
      i32.resize(m);
      fa.resize(m);
      fb.resize(m);
      fc.resize(2 * m);
      fd.resize(2 * m);
      for (hsize_t i = 0; i < m; ++i) {
        const ContactRecord& c = fr.contacts[i];
        u32[i] = c.body_a;
        i32[i] = c.body_b;
        fa[i] = c.normal_force;
        fb[i] = c.tangential_force;
        fc[2 * i] = c.normal[0];
        fc[2 * i + 1] = c.normal[1];
        fd[2 * i] = c.point[0];
        fd[2 * i + 1] = c.point[1];
      }
      f.append(kContactA, m, H5T_NATIVE_UINT32, u32.data());
      f.append(kContactB, m, H5T_NATIVE_INT32, i32.data());
      f.append(kNormalForce, m, H5T_NATIVE_FLOAT, fa.data());
      f.append(kTangentialForce, m, H5T_NATIVE_FLOAT, fb.data());
      f.append(kNormal, m, H5T_NATIVE_FLOAT, fc.data());
      f.append(kPoint, m, H5T_NATIVE_FLOAT, fd.data());
      line.resize(2 * m);
      for (hsize_t i = 0; i < m; ++i) {
        const ContactRecord& c = fr.contacts[i];
        line[2 * i] = static_cast<std::int32_t>(c.body_a);
        line[2 * i + 1] = c.body_b >= 0 ? c.body_b : static_cast<std::int32_t>(c.body_a);
      }
      f.append(kLine, m, H5T_NATIVE_INT32, line.data());
      u8.assign(m, 0);
      if (options.networks) options.networks(fr.contacts, u8);
      if (u8.size() != m)
        throw RuntimeFailure(fmt::format("writing run file '{}': frame {} has {} contacts but {} network values",
                                         part.string(), frames, m, u8.size()));
      f.append(kNetwork, m, H5T_NATIVE_UINT8, u8.data());
    }
    f.append(kIntruderPosition, 1, H5T_NATIVE_DOUBLE, fr.intruder_position.data());
    f.append(kIntruderVelocity, 1, H5T_NATIVE_DOUBLE, fr.intruder_velocity.data());
    f.append(kIntruderDriveForce, 1, H5T_NATIVE_DOUBLE, &fr.intruder_drive_force);
    // The index datasets last: a reader counts a frame once time, step and offset all have it.
    const std::int64_t end = static_cast<std::int64_t>(contacts + m);
    f.append(kOffset, 1, H5T_NATIVE_INT64, &end);
    f.append(kFrameStep, 1, H5T_NATIVE_INT64, &fr.step);
    f.append(kFrameTime, 1, H5T_NATIVE_DOUBLE, &fr.time);
    contacts += m;
    frames += 1;
    xdmf.times.push_back(fr.time);
    xdmf.contact_offsets.push_back(end);
  }

  // Bytes that writing a frame and what waits for it may add to the `.part`, uncompressed,
  // with the metadata of the flush.
  std::uint64_t bytes_for(const Frame& fr) const {
    const std::uint64_t state = options.frames ? 24 * bodies : 0;  // 2 + 2 floats and 2 floats a body
    const std::uint64_t contact_bytes = options.contacts ? 32 * fr.contacts.size() : 0;
    return state + contact_bytes + 25 * pending_events.size() + 32 * pending_drag.size() + 24 + kMetadataReserve;
  }

  // Reserves `bytes` of the open file `fd` after the end of the space that HDF5 has
  // allocated in `h5file` (sim/io/disk_reserve.hpp); throws RuntimeFailure naming the file,
  // the system's reason and then `what` the bytes are for when the disk cannot take them.
  static void reserve(int fd, hid_t h5file, const std::filesystem::path& file, std::uint64_t bytes,
                      const std::string& what) {
    haddr_t eoa = 0;
    if (fd < 0 || H5Fget_eoa(h5file, &eoa) < 0) return;
    const int err = reserve_disk_space(fd, eoa, bytes);
    if (err != 0)
      throw RuntimeFailure(fmt::format("writing run file '{}': the disk cannot take the {} bytes ({}) of {}",
                                       file.string(), bytes, std::strerror(err), what));
  }

  // The names the run writes and renames onto, checked before anything is created.
  void check_names() const {
    if (path.empty()) throw InputError("cannot write a run file without a name; give one such as run.h5 with -o");
    const std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
      throw InputError(fmt::format("cannot write run file '{}': folder '{}' does not exist; create it or choose "
                                   "another output path with -o",
                                   path.string(), dir.string()));
    if (std::filesystem::is_directory(path, ec))
      throw InputError(fmt::format("cannot write run file '{}': it is a folder; give a file name such as run.h5",
                                   path.string()));
    // The run ends with renames onto these names: never onto a device, a pipe or a folder.
    for (const std::filesystem::path& p : {path, part})
      if (std::filesystem::exists(p, ec) && !std::filesystem::is_regular_file(p, ec))
        throw InputError(fmt::format("cannot write run file '{}': '{}' exists and is not a regular file, and the run "
                                     "would replace it; choose another output path with -o",
                                     path.string(), p.string()));
  }

  // A resumed run's start: `<path>.part.resume` gets the layout and the checkpoint's rows
  // of the source, and replaces `<path>.part` (whose lock is held) once it is in SWMR mode.
  // A resume killed before the rename leaves the source as it was.
  void start_resumed() {
    if (resume_rows.names != series_names())
      throw InputError(fmt::format("cannot resume '{}': its checkpoint lists other datasets than this chainscope writes",
                                   part.string()));
    const std::filesystem::path next(part.string() + ".resume");
    std::error_code ec;
    std::filesystem::remove(next, ec);  // left by a resume that was killed: the lock of `.part` is ours
    PartLock next_lock(next);
    h5::Handle fid = create_file(next, true);
    if (!fid.valid())
      throw InputError(fmt::format("cannot create run file '{}' ({})", next.string(), h5::error_stack_text()));
    file = std::make_unique<RunFile>(part, std::move(fid));
    file->create_layout(info, options, false);
    copy_series(static_cast<hid_t>(source->hdf5_file()), *file, &resume_rows.counts);
    frames = resume_rows.counts[kFrameTime];
    const std::vector<double> times = source->frame_times();
    const std::vector<std::int64_t> offsets = source->contact_offsets();
    if (times.size() < frames || offsets.size() < frames + 1)
      throw InputError(fmt::format("cannot resume '{}': it holds {} complete frames, fewer than the {} of its checkpoint",
                                   part.string(), times.size(), frames));
    xdmf.times.assign(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(frames));
    xdmf.contact_offsets.assign(offsets.begin(), offsets.begin() + static_cast<std::ptrdiff_t>(frames + 1));
    contacts = static_cast<hsize_t>(offsets[frames]);
    file->check(H5Fstart_swmr_write(file->file()), "cannot enter SWMR write mode");
    file->flush();
    std::filesystem::rename(next, part, ec);
    if (ec) throw RuntimeFailure(fmt::format("cannot rename '{}' to '{}' ({})", next.string(), part.string(), ec.message()));
    lock = std::move(next_lock);
    source = nullptr;
  }

  // After a run that did not finish: records why in the closed `.part`.
  void write_stop_reason(const std::string& reason) {
    h5::Handle fid = h5::file(H5Fopen(part.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    if (!fid.valid()) return;
    RunFile f(part, std::move(fid));
    f.set_stop_reason(reason);
    f.close();
  }

  // Writes the final file next to `<path>` from the closed `.part` and returns its path.
  // Its space (at most that of the `.part`) is reserved first, so a disk too full for it
  // fails here and not halfway through HDF5's writes.
  std::filesystem::path write_final() {
    std::filesystem::path tmp = path;
    tmp += ".part.final";
    h5::Handle src = h5::file(H5Fopen(part.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!src.valid())
      throw RuntimeFailure(fmt::format("finishing run file: cannot reopen '{}' ({})", part.string(),
                                       h5::error_stack_text()));
    h5::Handle fid = create_file(tmp, false);
    if (!fid.valid())
      throw RuntimeFailure(fmt::format("finishing run file: cannot create '{}' ({})", tmp.string(),
                                       h5::error_stack_text()));
    {
      const int tmp_fd = ::open(tmp.c_str(), O_RDWR | O_CLOEXEC);
      std::error_code ec;
      const std::uint64_t size = std::filesystem::file_size(part, ec);
      try {
        reserve(tmp_fd, fid, tmp, size + kMetadataReserve, "the finished run file");
      } catch (...) {
        if (tmp_fd >= 0) ::close(tmp_fd);
        throw;
      }
      if (tmp_fd >= 0) ::close(tmp_fd);
    }
    RunFile dst(tmp, std::move(fid));
    dst.create_layout(info, options, true);
    copy_series(src, dst);
    dst.set_complete();
    if (!dst.close()) dst.fail("cannot close the file");
    return tmp;
  }
};

RunWriter::RunWriter(std::filesystem::path path, RunWriterOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = std::move(path);
  m.part = m.path;
  m.part += ".part";
  m.options = options;
  m.check_names();
  m.lock = PartLock(m.part);
  h5::QuietErrors quiet;
  h5::Handle fid = create_file(m.part, true);
  if (!fid.valid())
    throw InputError(fmt::format("cannot create run file '{}' ({}); check that the folder is writable and "
                                 "that no other program has the file open",
                                 m.part.string(), h5::error_stack_text()));
  m.file = std::make_unique<RunFile>(m.part, std::move(fid));
  m.lock.name_process();
}

RunWriter::RunWriter(std::filesystem::path path, RunWriterOptions options, const RunReader& source, RunFileRows rows)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = std::move(path);
  m.part = m.path;
  m.part += ".part";
  m.options = options;
  m.source = &source;
  m.resume_rows = std::move(rows);
  m.check_names();
  m.lock = PartLock(m.part, PartLock::Existing{});
  m.lock.name_process();
}

RunWriter::~RunWriter() {
  // A resumed writer owns no file before on_start(): the `.part` it would continue stays.
  if (!impl_ || !impl_->file) return;
  // Not finished and not closed by close_unfinished(): the `.part` is closed all the same,
  // or removed if the run never started (it holds nothing).
  if (impl_->started) {
    close_unfinished({});
    return;
  }
  h5::QuietErrors quiet;
  impl_->file->close();
  std::error_code ec;
  std::filesystem::remove(impl_->part, ec);
}

void RunWriter::close_unfinished(const std::string& reason) noexcept {
  Impl& m = *impl_;
  if (!m.file || !m.started || m.finished) return;
  h5::QuietErrors quiet;
  try {
    if (!m.broken && !m.full) {
      // What arrived after the last frame: events, drag samples.
      m.write_pending();
      m.file->flush();
    }
  } catch (...) {
    m.broken = true;
  }
  const bool closed = m.file->close();
  m.file.reset();
  try {
    if (closed && !m.broken && !reason.empty()) m.write_stop_reason(reason);
  } catch (...) {
  }
  m.lock.release();
}

void RunWriter::on_start(const RunInfo& info) {
  Impl& m = *impl_;
  if (m.started) throw RuntimeFailure(fmt::format("run file '{}': on_start called twice", m.part.string()));
  const Bodies& b = info.bodies;
  if (b.mass.size() != b.size() || b.kind.size() != b.size())
    throw RuntimeFailure(fmt::format(
        "writing run file '{}': bodies have {} radii, {} masses and {} kinds; they must agree", m.part.string(),
        b.radius.size(), b.mass.size(), b.kind.size()));
  h5::QuietErrors quiet;
  m.info = info;
  if (m.info.created.empty()) m.info.created = utc_now_iso8601();
  m.bodies = b.size();
  m.xdmf = XdmfRun{m.path.filename().string(), b.size(), {}, {0}};
  if (m.source) {
    m.start_resumed();
    m.started = true;
    m.lock.name_process();
    return;
  }
  m.file->create_layout(m.info, m.options, false);
  m.started = true;
  m.file->check(H5Fstart_swmr_write(m.file->file()), "cannot enter SWMR write mode");
  m.file->flush();
  m.lock.name_process();
}

void RunWriter::on(const FrameReady& e) {
  Impl& m = *impl_;
  if (!m.started || m.finished)
    throw RuntimeFailure(fmt::format("run file '{}': a frame arrived outside on_start .. on_finish", m.part.string()));
  if (m.broken || m.full)
    throw RuntimeFailure(fmt::format("run file '{}': a frame arrived after writing had failed", m.part.string()));
  try {
    m.reserve(m.lock.fd(), m.file->file(), m.part, m.bytes_for(e.frame),
              fmt::format("frame {}; the run stops here, and the file holds its frames 0 .. {}, readable "
                          "(chainscope info {})",
                          m.frames, m.frames - 1, m.part.string()));
  } catch (...) {
    m.full = true;
    throw;
  }
  h5::QuietErrors quiet;
  try {
    m.write_pending();
    m.write_frame(e.frame);
    m.file->flush();
  } catch (...) {
    m.broken = true;
    throw;
  }
}

void RunWriter::on(const ContactMade& e) {
  if (impl_->options.events) impl_->pending_events.push_back(e.event);
}

void RunWriter::on(const ContactBroken& e) {
  if (impl_->options.events) impl_->pending_events.push_back(e.event);
}

void RunWriter::on(const DragSampled& e) { impl_->pending_drag.push_back(e.sample); }

void RunWriter::on_finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  if (!m.started)
    throw RuntimeFailure(fmt::format("run file '{}': on_finish called before on_start", m.part.string()));
  h5::QuietErrors quiet;
  m.write_pending();
  m.file->flush();
  if (!m.file->close()) m.file->fail("cannot close the file");
  m.file.reset();
  // The final file is written beside `<path>` and renamed over it at the very end: a crash
  // before leaves the readable `.part` and never touches an existing `<path>`.
  std::error_code ec;
  std::filesystem::path done;
  try {
    done = m.write_final();
  } catch (const std::exception& e) {
    // E.g. a full disk: keep the uncompacted `.part` as the result, marked complete.
    std::filesystem::remove(std::filesystem::path(m.path.string() + ".part.final"), ec);
    h5::Handle f = h5::file(H5Fopen(m.part.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    h5::Handle a = h5::attribute(f.valid() ? H5Aopen(f, "complete", H5P_DEFAULT) : H5I_INVALID_HID);
    const int one = 1;
    if (!a.valid() || H5Awrite(a, H5T_NATIVE_INT, &one) < 0 || !a.reset() || !f.reset())
      throw RuntimeFailure(fmt::format("{}; the run's data is in '{}' (readable, marked incomplete)", e.what(),
                                       m.part.string()));
    done = m.part;
  }
  std::filesystem::rename(done, m.path, ec);
  if (ec)
    throw RuntimeFailure(fmt::format("run complete but '{}' could not be renamed to '{}' ({}); rename it by hand",
                                     done.string(), m.path.string(), ec.message()));
  if (done != m.part) std::filesystem::remove(m.part, ec);
  m.lock.release();
  m.finished = true;
  // The XDMF file describes the frames' positions; without them there is nothing to show,
  // and an XDMF file left by an earlier run of the same name would describe another file.
  const std::filesystem::path xmf = xdmf_path(m.path);
  if (m.options.frames && m.bodies > 0 && m.frames > 0) {
    try {
      write_xdmf(xmf, m.xdmf);
    } catch (const RuntimeFailure& e) {
      std::filesystem::remove(xmf, ec);
      m.warning = e.what();
    }
  } else {
    std::filesystem::remove(xmf, ec);
  }
}

void RunWriter::flush_pending() {
  Impl& m = *impl_;
  if (!m.started || m.finished || !m.file || m.broken || m.full)
    throw RuntimeFailure(fmt::format("run file '{}': nothing can be flushed after writing has failed", m.part.string()));
  h5::QuietErrors quiet;
  try {
    m.write_pending();
    m.file->flush();
  } catch (...) {
    m.broken = true;
    throw;
  }
}

RunFileRows RunWriter::rows() const {
  RunFileRows r{series_names(), {}};
  for (std::size_t s = 0; s < kSeriesCount; ++s)
    r.counts.push_back(impl_->file ? impl_->file->rows(static_cast<Series>(s)) : 0);
  return r;
}

const std::string& RunWriter::warning() const { return impl_->warning; }

const std::filesystem::path& RunWriter::final_path() const { return impl_->path; }

std::filesystem::path RunWriter::part_path() const { return impl_->part; }

}  // namespace chainscope::sim
