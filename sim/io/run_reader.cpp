// HDF5 run reader (layout documented in docs/run_file.md).
//
// A finished file opens read-only. A file left by a killed writer still carries the SWMR
// "open for writing" mark in its superblock, which a plain read-only open refuses, so we
// retry with SWMR read mode. The frame count is the number of frames whose data is all
// present (a killed run may have extended some datasets past its last flush).
#include "sim/io/run_reader.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <system_error>

#include "sim/io/hdf5_handle.hpp"
#include "sim/model/errors.hpp"
#include "sim/scene/intruder_path.hpp"
#include "sim/scene/run_geometry.hpp"
#include "sim/scene/scene_loader.hpp"

namespace chainscope::sim {
namespace {

constexpr const char* kRequiredDatasets[] = {
    "/bodies/radius",          "/bodies/mass",          "/bodies/kind",
    "/frames/time",            "/frames/step",          "/frames/position",
    "/frames/velocity",        "/frames/angle",         "/frames/angular_velocity",
    "/frames/contact_offset",  "/contacts/body_a",      "/contacts/body_b",
    "/contacts/normal_force",  "/contacts/tangential_force", "/contacts/normal",
    "/contacts/point",         "/drag/time",            "/drag/force",
    "/drag/force_max",         "/events/time",          "/events/kind",
    "/events/body_a",          "/events/body_b",
};

// Read side chunk cache of the contact datasets: consecutive frames share chunks, so
// keep a few decompressed chunks instead of inflating each one once per frame.
constexpr std::size_t kContactCacheBytes = 4u << 20;

// Metadata read attempts of a SWMR open: 2^25 ns (about 34 ms) of waiting in all for a
// block that a live writer is rewriting, instead of HDF5's 100 (2^100 ns) on a damaged file.
constexpr unsigned kSwmrReadAttempts = 25;

}  // namespace

struct RunReader::Impl {
  std::filesystem::path path;
  h5::Handle file;
  RunInfo info;
  Scene scene;  // parsed from info.scene_toml
  bool complete = false;
  std::string truncated;  // HDF5's words when the file is shorter than it says, else empty
  h5::Handle fapl;        // the file access of a short file
  std::string stop_reason;
  bool frames_stored = true;
  RunWriterOptions stored;
  hsize_t bodies = 0;
  std::size_t frame_count = 0;
  std::vector<double> times;
  std::vector<std::int64_t> steps;
  std::vector<std::int64_t> offsets;  // frame_count + 1 entries
  std::size_t drag_count = 0;
  std::size_t event_count = 0;
  bool has_event_step = false;

  h5::Handle position, velocity, angle, omega;
  // The intruder's state per frame; absent in files written before it was stored.
  h5::Handle intruder_position, intruder_velocity, intruder_drive_force;
  h5::Handle c_body_a, c_body_b, c_normal_force, c_tangential_force, c_normal, c_point;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("run file '{}': {}", path.string(), what));
  }

  bool exists(const char* name) const {
    // H5Lexists checks one link at a time; walk the path so a missing group is not an error.
    std::string p;
    std::string_view rest(name);
    if (!rest.empty() && rest.front() == '/') rest.remove_prefix(1);
    while (!rest.empty()) {
      const auto slash = rest.find('/');
      p += "/";
      p += rest.substr(0, slash);
      if (H5Lexists(file, p.c_str(), H5P_DEFAULT) <= 0) return false;
      if (slash == std::string_view::npos) break;
      rest.remove_prefix(slash + 1);
    }
    return true;
  }

  h5::Handle open_dataset(const char* name, hid_t dapl = H5P_DEFAULT) const {
    h5::Handle ds = h5::dataset(H5Dopen2(file, name, dapl));
    if (!ds.valid()) fail(fmt::format("cannot open dataset {} ({})", name, h5::error_stack_text()));
    return ds;
  }

  std::vector<hsize_t> dims(hid_t ds) const {
    h5::Handle s = h5::space(H5Dget_space(ds));
    const int rank = H5Sget_simple_extent_ndims(s);
    std::vector<hsize_t> d(rank > 0 ? rank : 0);
    if (rank > 0) H5Sget_simple_extent_dims(s, d.data(), nullptr);
    return d;
  }

  void expect_shape(const char* name, hid_t ds, std::initializer_list<hsize_t> tail) const {
    const auto d = dims(ds);
    bool ok = d.size() == tail.size() + 1;
    std::size_t i = 1;
    for (hsize_t n : tail) ok = ok && d[i++] == n;
    if (!ok) {
      std::string want = "[n";
      for (hsize_t n : tail) want += fmt::format(", {}", n);
      want += "]";
      std::string got = "[";
      for (std::size_t k = 0; k < d.size(); ++k) got += fmt::format("{}{}", k ? ", " : "", d[k]);
      got += "]";
      fail(fmt::format("dataset {} has shape {}, expected {}", name, got, want));
    }
  }

  hsize_t rows(const char* name) const {
    h5::Handle ds = open_dataset(name);
    const auto d = dims(ds);
    if (d.empty()) fail(fmt::format("dataset {} is a scalar, expected an array", name));
    return d[0];
  }

  // Reads rows [first, first + n) of a dataset whose rows hold `width` values.
  template <class T>
  void read_rows(hid_t ds, const char* name, hid_t mem_type, hsize_t first, hsize_t n, hsize_t width,
                 T* out) const {
    if (n == 0 || width == 0) return;
    h5::Handle fs = h5::space(H5Dget_space(ds));
    const int rank = H5Sget_simple_extent_ndims(fs);
    hsize_t start[3] = {first, 0, 0};
    hsize_t count[3] = {n, 1, 1};
    if (rank < 1 || rank > 3) fail(fmt::format("dataset {} has {} dimensions, expected 1 to 3", name, rank));
    hsize_t d[3] = {0, 1, 1};
    H5Sget_simple_extent_dims(fs, d, nullptr);
    for (int k = 1; k < rank; ++k) count[k] = d[k];
    if (count[1] * count[2] != width)
      fail(fmt::format("dataset {} has rows of {} values, expected {}", name, count[1] * count[2], width));
    // Memory space of the selection's own shape: HDF5 then maps whole chunks at once
    // (a flat memory space makes it map element by element, several times slower).
    h5::Handle ms = h5::space(H5Screate_simple(rank, count, nullptr));
    if (H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dread(ds, mem_type, ms, fs, H5P_DEFAULT, out) < 0)
      fail(fmt::format("cannot read rows {}..{} of {} ({}); the file is damaged or truncated", first,
                       first + n - 1, name, h5::error_stack_text()));
  }

  template <class T>
  std::vector<T> read_all(const char* name, hid_t mem_type, hsize_t n, hsize_t width = 1) const {
    std::vector<T> v(n * width);
    h5::Handle ds = open_dataset(name);
    read_rows(ds, name, mem_type, 0, n, width, v.data());
    return v;
  }

  bool has_attr(hid_t obj, const char* name) const { return H5Aexists(obj, name) > 0; }

  std::string attr_string(hid_t obj, const char* name) const {
    h5::Handle a = h5::attribute(H5Aopen(obj, name, H5P_DEFAULT));
    if (!a.valid()) fail(fmt::format("missing attribute '{}'", name));
    h5::Handle t = h5::type(H5Aget_type(a));
    if (H5Tget_class(t) != H5T_STRING) fail(fmt::format("attribute '{}' is not a string", name));
    // H5Aread fills one string per element: an array of strings would overrun `p` or `s`.
    h5::Handle sp = h5::space(H5Aget_space(a));
    if (H5Sget_simple_extent_npoints(sp) != 1) fail(fmt::format("attribute '{}' is not a single string", name));
    if (H5Tis_variable_str(t) > 0) {
      h5::Handle mt = h5::type(H5Tcopy(H5T_C_S1));
      H5Tset_size(mt, H5T_VARIABLE);
      H5Tset_cset(mt, H5Tget_cset(t));
      char* p = nullptr;
      if (H5Aread(a, mt, &p) < 0) fail(fmt::format("cannot read attribute '{}'", name));
      std::string s = p != nullptr ? p : "";
      H5Dvlen_reclaim(mt, sp, H5P_DEFAULT, &p);
      return s;
    }
    const std::size_t n = H5Tget_size(t);
    std::string s(n, '\0');
    if (n > 0 && H5Aread(a, t, s.data()) < 0) fail(fmt::format("cannot read attribute '{}'", name));
    s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
    while (!s.empty() && s.back() == ' ') s.pop_back();  // space-padded fixed strings
    return s;
  }

  template <class T>
  T attr_number(hid_t obj, const char* name, hid_t mem_type) const {
    h5::Handle a = h5::attribute(H5Aopen(obj, name, H5P_DEFAULT));
    if (!a.valid()) fail(fmt::format("missing attribute '{}'", name));
    h5::Handle t = h5::type(H5Aget_type(a));
    const H5T_class_t c = H5Tget_class(t);
    if (c != H5T_INTEGER && c != H5T_FLOAT) fail(fmt::format("attribute '{}' is not a number", name));
    h5::Handle sp = h5::space(H5Aget_space(a));
    if (H5Sget_simple_extent_npoints(sp) != 1) fail(fmt::format("attribute '{}' is not a single number", name));
    T v{};
    if (H5Aread(a, mem_type, &v) < 0) fail(fmt::format("cannot read attribute '{}'", name));
    return v;
  }

  template <class T>
  T attr_number_or(hid_t obj, const char* name, hid_t mem_type, T fallback) const {
    return has_attr(obj, name) ? attr_number<T>(obj, name, mem_type) : fallback;
  }

  void open_file() {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
      fail("no such file; give the run file written by `chainscope simulate -o FILE` (a killed run "
           "leaves FILE.part)");
    if (std::filesystem::is_directory(path, ec)) fail("is a folder, not a run file");
    {
      std::ifstream probe(path, std::ios::binary);
      if (!probe) fail("cannot be opened for reading; check its permissions");
    }
    if (H5Fis_hdf5(path.c_str()) <= 0)
      fail("not an HDF5 file, so not a chainscope run file (those are written by `chainscope simulate`)");
    hid_t fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (fid < 0) {
      std::string first_error = h5::error_stack_text();
      if (h5::error_stack_has_minor(H5E_TRUNCATED)) truncated = first_error;
      // A writer killed in SWMR mode leaves its "open for writing" mark, and one whose
      // write failed (a file size limit) may leave the file shorter than its superblock
      // says: read both in SWMR mode, which reads what is there. read_info() refuses a
      // truncated file that claims to be complete (a copy cut short). SWMR reads retry a
      // metadata block whose checksum fails, sleeping twice as long each time; HDF5's
      // default of 100 attempts never ends on a damaged file, so they are bounded.
      const hid_t access = truncated.empty() ? swmr_access() : short_file_access();
      if (!truncated.empty()) fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY, access);
      if (fid < 0) fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, access);
      if (fid < 0) {
        if (!truncated.empty()) fail_truncated();
        fail(fmt::format("HDF5 cannot open it ({}); the file is damaged or truncated", first_error));
      }
    }
    file = h5::file(fid);
  }

  // File access that reads a file shorter than its superblock says, as h5clear does
  // (HDF5's file-access property "skip_eof_check"); what is missing reads as zeros, which
  // the checks of the index, events and drag samples leave out of a `.part`. Metadata that
  // is missing fails its checksum: read it once, not again and again as SWMR reading does
  // for a writer still at work.
  hid_t swmr_access() {
    fapl = h5::plist(H5Pcreate(H5P_FILE_ACCESS));
    (void)H5Pset_metadata_read_attempts(fapl, kSwmrReadAttempts);
    return fapl;
  }

  hid_t short_file_access() {
    fapl = h5::plist(H5Pcreate(H5P_FILE_ACCESS));
    hbool_t skip = true;
    if (H5Pexist(fapl, "skip_eof_check") > 0) (void)H5Pset(fapl, "skip_eof_check", &skip);
    (void)H5Pset_metadata_read_attempts(fapl, 1);
    return fapl;
  }

  [[noreturn]] void fail_truncated() const {
    fail(fmt::format("the file is truncated ({}); it was cut short (an interrupted copy or download, a full disk) and "
                     "cannot be read",
                     truncated));
  }

  void check_format() {
    if (!has_attr(file, "format"))
      fail("not a chainscope run file (an HDF5 file without the root attribute 'format' = "
           "\"chainscope-run\")");
    const std::string fmt_name = attr_string(file, "format");
    if (fmt_name != h5::kFormatName)
      fail(fmt::format("not a chainscope run file (root attribute 'format' is \"{}\", expected \"{}\")",
                       fmt_name, h5::kFormatName));
    if (!has_attr(file, "format_version")) fail("missing root attribute 'format_version'");
    const auto version = attr_number<std::int64_t>(file, "format_version", H5T_NATIVE_INT64);
    if (version != h5::kFormatVersion)
      fail(fmt::format("format_version {}, this chainscope reads version {}; open it with the "
                       "chainscope that wrote it ({})",
                       version, h5::kFormatVersion,
                       has_attr(file, "chainscope_version") ? attr_string(file, "chainscope_version")
                                                           : std::string("unknown version")));
    for (const char* name : kRequiredDatasets)
      if (!exists(name)) fail(fmt::format("missing dataset {}; the file is damaged or not written by chainscope", name));
    if (!exists("/walls")) fail("missing group /walls");
  }

  // The stored scene is the resolved one. Its grains.file names a CSV relative to the
  // original scene file, which need not exist where the run file is read (the grains are in
  // /bodies and /frames anyway): load with it cleared, then put the name back.
  Scene load_stored_scene(const std::string& text) const {
    const std::string origin = fmt::format("{} (root attribute scene_toml)", path.string());
    Scene loaded;
    try {
      loaded = load_scene_string(text, origin, {}, {"grains.file=\"\""});
    } catch (const InputError& e) {
      fail(fmt::format("its stored scene does not load: {}", e.what()));
    }
    try {
      const toml::table root = toml::parse(text, std::string_view(origin));
      loaded.grains.file = root["grains"]["file"].value_or(std::string());
      // Files written before basal.rule existed ran the Coulomb rule (docs/run_file.md).
      if (!root["basal"]["rule"]) loaded.basal.rule = BasalRule::kCoulomb;
    } catch (const toml::parse_error&) {
      // Parsed fine above; cannot happen. Keep the name empty.
    }
    return loaded;
  }

  void read_info() {
    info.chainscope_version = attr_string(file, "chainscope_version");
    info.created = attr_string(file, "created");
    if (has_attr(file, "run_id")) info.run_id = attr_string(file, "run_id");
    info.scene_toml = attr_string(file, "scene_toml");
    info.dt = attr_number_or<double>(file, "dt", H5T_NATIVE_DOUBLE, 0.0);
    info.intruder_floor_friction =
        attr_number_or<double>(file, "intruder_floor_friction", H5T_NATIVE_DOUBLE, 0.0);
    complete = attr_number_or<std::int64_t>(file, "complete", H5T_NATIVE_INT64, 0) == 1;
    if (complete && !truncated.empty()) fail_truncated();
    if (has_attr(file, "stop_reason")) stop_reason = attr_string(file, "stop_reason");
    frames_stored = attr_number_or<std::int64_t>(file, "output_frames", H5T_NATIVE_INT64, 1) != 0;
    stored.frames = frames_stored;
    stored.contacts = attr_number_or<std::int64_t>(file, "output_contacts", H5T_NATIVE_INT64, 1) != 0;
    stored.events = attr_number_or<std::int64_t>(file, "output_events", H5T_NATIVE_INT64, 1) != 0;
    if (!info.scene_toml.empty()) {
      scene = load_stored_scene(info.scene_toml);
      info.geometry = run_geometry(scene);
    }

    const hsize_t nb = rows("/bodies/radius");
    if (rows("/bodies/mass") != nb || rows("/bodies/kind") != nb)
      fail(fmt::format("inconsistent sizes: /bodies/radius has {} rows, /bodies/mass {}, /bodies/kind {}", nb,
                       rows("/bodies/mass"), rows("/bodies/kind")));
    bodies = nb;
    info.bodies.radius = read_all<double>("/bodies/radius", H5T_NATIVE_DOUBLE, nb);
    info.bodies.mass = read_all<double>("/bodies/mass", H5T_NATIVE_DOUBLE, nb);
    info.bodies.kind = read_all<std::uint8_t>("/bodies/kind", H5T_NATIVE_UINT8, nb);

    check_bodies();

    h5::Handle walls = h5::group(H5Gopen2(file, "/walls", H5P_DEFAULT));
    if (!walls.valid()) fail("cannot open group /walls");
    info.walls.xmin = attr_number<double>(walls, "xmin", H5T_NATIVE_DOUBLE);
    info.walls.xmax = attr_number<double>(walls, "xmax", H5T_NATIVE_DOUBLE);
    info.walls.ymin = attr_number<double>(walls, "ymin", H5T_NATIVE_DOUBLE);
    info.walls.ymax = attr_number<double>(walls, "ymax", H5T_NATIVE_DOUBLE);
    const WallBox& w = info.walls;
    if (!(std::isfinite(w.xmin) && std::isfinite(w.xmax) && std::isfinite(w.ymin) && std::isfinite(w.ymax) &&
          w.xmin < w.xmax && w.ymin < w.ymax))
      fail(fmt::format("/walls gives the cell x {} .. {}, y {} .. {}; each must be finite, minimum below maximum", w.xmin,
                       w.xmax, w.ymin, w.ymax));
    if (!(std::isfinite(info.dt) && info.dt >= 0.0)) fail(fmt::format("root attribute dt = {} is not a time step", info.dt));
    if (info.scene_toml.empty()) info.geometry = geometry_of_bodies(info.bodies, info.walls);
  }

  // Radii and masses positive and finite, kinds 0 (grain) or 1 (intruder), at most one
  // intruder, after the grains (docs/run_file.md, "/bodies").
  void check_bodies() const {
    const Bodies& b = info.bodies;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (!(std::isfinite(b.radius[i]) && b.radius[i] > 0.0 && std::isfinite(b.mass[i]) && b.mass[i] > 0.0))
        fail(fmt::format("body {} has radius {} m and mass {} kg; both must be finite and > 0", i, b.radius[i], b.mass[i]));
      if (b.kind[i] > static_cast<std::uint8_t>(BodyKind::kIntruder))
        fail(fmt::format("/bodies/kind[{}] is {}, expected 0 (grain) or 1 (intruder)", i, b.kind[i]));
      if (b.kind[i] == static_cast<std::uint8_t>(BodyKind::kIntruder) && i + 1 != b.size())
        fail(fmt::format("/bodies/kind[{}] is 1 (intruder), but the intruder is the last body", i));
    }
  }

  // The intruder's state of frame `fr` (index, time and bodies read): stored, or in a file
  // written before it was, its path at the frame's time.
  void read_intruder(Frame& fr) const {
    const std::int64_t b = info.bodies.intruder_index();
    if (b < 0) return;
    if (intruder_position.valid()) {
      read_rows(intruder_position, "/frames/intruder_position", H5T_NATIVE_DOUBLE, fr.index, 1, 2,
                fr.intruder_position.data());
      read_rows(intruder_velocity, "/frames/intruder_velocity", H5T_NATIVE_DOUBLE, fr.index, 1, 2,
                fr.intruder_velocity.data());
      read_rows(intruder_drive_force, "/frames/intruder_drive_force", H5T_NATIVE_DOUBLE, fr.index, 1, 1,
                &fr.intruder_drive_force);
      return;
    }
    // Older files: all ran the "speed" drive, so the stored scene's path gives the state in
    // full precision; without a scene, the intruder's body in the frame.
    if (info.scene_toml.empty()) {
      if (fr.position.empty()) return;
      const auto i = static_cast<std::size_t>(b);
      fr.intruder_position = {fr.position[2 * i], fr.position[2 * i + 1]};
      fr.intruder_velocity = {fr.velocity[2 * i], fr.velocity[2 * i + 1]};
      return;
    }
    const IntruderPath along = IntruderPath::from(scene.intruder);
    const IntruderPath::State p = along.at(fr.time);
    fr.intruder_position = {p.x, p.y};
    if (p.moving) fr.intruder_velocity = {along.speed * along.dir_x, along.speed * along.dir_y};
  }

  // Counts the frames whose data is all present. In a complete file every size must agree.
  void read_index() {
    position = open_dataset("/frames/position");
    velocity = open_dataset("/frames/velocity");
    angle = open_dataset("/frames/angle");
    omega = open_dataset("/frames/angular_velocity");
    expect_shape("/frames/position", position, {bodies, 2});
    expect_shape("/frames/velocity", velocity, {bodies, 2});
    expect_shape("/frames/angle", angle, {bodies});
    expect_shape("/frames/angular_velocity", omega, {bodies});
    if (exists("/frames/intruder_position")) {
      intruder_position = open_dataset("/frames/intruder_position");
      intruder_velocity = open_dataset("/frames/intruder_velocity");
      intruder_drive_force = open_dataset("/frames/intruder_drive_force");
      expect_shape("/frames/intruder_position", intruder_position, {2});
      expect_shape("/frames/intruder_velocity", intruder_velocity, {2});
      expect_shape("/frames/intruder_drive_force", intruder_drive_force, {});
    }

    h5::Handle dapl = h5::plist(H5Pcreate(H5P_DATASET_ACCESS));
    H5Pset_chunk_cache(dapl, 1021, kContactCacheBytes, 1.0);
    c_body_a = open_dataset("/contacts/body_a", dapl);
    c_body_b = open_dataset("/contacts/body_b", dapl);
    c_normal_force = open_dataset("/contacts/normal_force", dapl);
    c_tangential_force = open_dataset("/contacts/tangential_force", dapl);
    c_normal = open_dataset("/contacts/normal", dapl);
    c_point = open_dataset("/contacts/point", dapl);
    expect_shape("/contacts/body_a", c_body_a, {});
    expect_shape("/contacts/body_b", c_body_b, {});
    expect_shape("/contacts/normal_force", c_normal_force, {});
    expect_shape("/contacts/tangential_force", c_tangential_force, {});
    expect_shape("/contacts/normal", c_normal, {2});
    expect_shape("/contacts/point", c_point, {2});

    const hsize_t n_time = rows("/frames/time");
    const hsize_t n_step = rows("/frames/step");
    const hsize_t n_offset = rows("/frames/contact_offset");
    if (n_offset == 0) fail("dataset /frames/contact_offset is empty; it must start with 0");
    std::vector<std::pair<std::string, hsize_t>> counts{
        {"/frames/time", n_time}, {"/frames/step", n_step}, {"/frames/contact_offset (minus 1)", n_offset - 1}};
    if (intruder_position.valid()) {
      counts.emplace_back("/frames/intruder_position", dims(intruder_position)[0]);
      counts.emplace_back("/frames/intruder_velocity", dims(intruder_velocity)[0]);
      counts.emplace_back("/frames/intruder_drive_force", dims(intruder_drive_force)[0]);
    }
    if (frames_stored && bodies > 0) {
      counts.emplace_back("/frames/position", dims(position)[0]);
      counts.emplace_back("/frames/velocity", dims(velocity)[0]);
      counts.emplace_back("/frames/angle", dims(angle)[0]);
      counts.emplace_back("/frames/angular_velocity", dims(omega)[0]);
    }
    hsize_t f = counts.front().second;
    for (const auto& c : counts) f = std::min(f, c.second);
    if (complete)
      for (const auto& c : counts)
        if (c.second != f)
          fail(fmt::format("inconsistent sizes: {} holds {} frames but {} holds {}", c.first, c.second,
                           counts.front().first, counts.front().second));

    offsets = read_all<std::int64_t>("/frames/contact_offset", H5T_NATIVE_INT64, f + 1);
    if (offsets[0] != 0) fail(fmt::format("/frames/contact_offset[0] is {}, expected 0", offsets[0]));
    times = read_all<double>("/frames/time", H5T_NATIVE_DOUBLE, f);
    steps = read_all<std::int64_t>("/frames/step", H5T_NATIVE_INT64, f);
    f = valid_frames(f);
    hsize_t m = dims(c_body_a)[0];
    for (hid_t ds : {c_body_b.get(), c_normal_force.get(), c_tangential_force.get(), c_normal.get(), c_point.get()})
      m = std::min(m, dims(ds)[0]);
    // Drop frames whose contacts did not all reach the file.
    while (f > 0 && static_cast<hsize_t>(offsets[f]) > m) {
      if (complete)
        fail(fmt::format("inconsistent sizes: /frames/contact_offset ends at {} but /contacts holds {} rows",
                         offsets[f], m));
      --f;
    }
    offsets.resize(f + 1);
    times.resize(f);
    steps.resize(f);
    frame_count = f;

    const hsize_t n_drag = std::min({rows("/drag/time"), rows("/drag/force"), rows("/drag/force_max")});
    if (complete && (rows("/drag/time") != n_drag || rows("/drag/force") != n_drag || rows("/drag/force_max") != n_drag))
      fail(fmt::format("inconsistent sizes: /drag/time {}, /drag/force {}, /drag/force_max {} rows",
                       rows("/drag/time"), rows("/drag/force"), rows("/drag/force_max")));
    drag_count = n_drag;

    has_event_step = exists("/events/step");
    std::vector<std::pair<const char*, hsize_t>> ev{{"/events/time", rows("/events/time")},
                                                     {"/events/kind", rows("/events/kind")},
                                                     {"/events/body_a", rows("/events/body_a")},
                                                     {"/events/body_b", rows("/events/body_b")}};
    if (has_event_step) ev.emplace_back("/events/step", rows("/events/step"));
    hsize_t n_ev = ev.front().second;
    for (const auto& e : ev) n_ev = std::min(n_ev, e.second);
    if (complete)
      for (const auto& e : ev)
        if (e.second != n_ev)
          fail(fmt::format("inconsistent sizes: {} holds {} rows but /events/time holds {}", e.first, e.second,
                           ev.front().second));
    event_count = n_ev;
  }

  // A body index as a contact or an event may hold it: a body, or a wall (-1 .. -4).
  bool is_body_or_wall(std::int64_t b) const { return b >= kWallTop && b < static_cast<std::int64_t>(bodies); }

  // Every value of a frame as read is finite, every contact's bodies exist: the same
  // checks for every command, so none of them computes on a damaged file.
  void check_frame(const Frame& fr) const {
    const auto finite = [](const std::vector<float>& v) {
      return std::find_if(v.begin(), v.end(), [](float x) { return !std::isfinite(x); }) - v.begin();
    };
    for (const auto& [name, values] : {std::pair<const char*, const std::vector<float>*>{"/frames/position", &fr.position},
                                       {"/frames/velocity", &fr.velocity},
                                       {"/frames/angle", &fr.angle},
                                       {"/frames/angular_velocity", &fr.angular_velocity}}) {
      const auto bad = static_cast<std::size_t>(finite(*values));
      if (bad < values->size())
        fail(fmt::format("frame {}: {} holds {} (body {}); the file is damaged", fr.index, name, (*values)[bad],
                         values->size() > bodies ? bad / 2 : bad));
    }
    for (std::size_t i = 0; i < fr.contacts.size(); ++i) {
      const ContactRecord& c = fr.contacts[i];
      const auto row = static_cast<std::size_t>(offsets[fr.index]) + i;
      if (!(c.body_a < bodies))
        fail(fmt::format("frame {}: /contacts/body_a[{}] is {}, but the file has {} bodies; the file is damaged",
                         fr.index, row, c.body_a, bodies));
      if (!is_body_or_wall(c.body_b))
        fail(fmt::format("frame {}: /contacts/body_b[{}] is {}, expected a body (0 .. {}) or a wall (-1 .. -4); the file "
                         "is damaged",
                         fr.index, row, c.body_b, bodies - 1));
      if (!(std::isfinite(c.normal_force) && std::isfinite(c.tangential_force) && std::isfinite(c.normal[0]) &&
            std::isfinite(c.normal[1]) && std::isfinite(c.point[0]) && std::isfinite(c.point[1])))
        fail(fmt::format("frame {}: contact row {} holds a value that is not finite; the file is damaged", fr.index, row));
    }
  }

  // In a complete file a bad row is an error; in a `.part` it and the rows after it were
  // not all written and are left out. Returns the rows to keep.
  template <class Bad>
  std::size_t sound_rows(std::size_t n, const char* what, Bad&& bad) const {
    for (std::size_t i = 0; i < n; ++i) {
      const std::string problem = bad(i);
      if (problem.empty()) continue;
      if (complete) fail(fmt::format("{}[{}] {}; the file is damaged", what, i, problem));
      return i;
    }
    return n;
  }

  // The frames of the first `f` whose index is sound: finite times and steps, both
  // increasing, contact offsets not decreasing. In a complete file every frame must be;
  // in a `.part` the frames from the first unsound one on were not all written (a write
  // that failed halfway reads back as zeros) and are left out.
  hsize_t valid_frames(hsize_t f) const {
    for (hsize_t i = 0; i < f; ++i) {
      std::string problem;
      if (!std::isfinite(times[i]))
        problem = fmt::format("/frames/time[{}] is {}", i, times[i]);
      else if (i > 0 && !(times[i] > times[i - 1] && steps[i] > steps[i - 1]))
        problem = fmt::format("frame {} (step {}, t = {} s) does not come after frame {} (step {}, t = {} s)", i, steps[i],
                              times[i], i - 1, steps[i - 1], times[i - 1]);
      else if (offsets[i + 1] < offsets[i])
        problem = fmt::format("/frames/contact_offset decreases at frame {} ({} then {})", i, offsets[i], offsets[i + 1]);
      if (problem.empty()) continue;
      if (complete) fail(problem + "; the file is damaged");
      return i;
    }
    return f;
  }

  // A killed run's file can hold extents whose chunks never reached the disk, and a
  // truncated copy opened in SWMR mode skips HDF5's size check: read the last frame now
  // so such a file fails here, with a clear message, and not halfway through an analysis.
  void probe_last_frame(const RunReader& self) {
    if (frame_count > 0) (void)self.read_frame(frame_count - 1);
  }
};

RunReader::RunReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  h5::QuietErrors quiet;
  m.open_file();
  try {
    m.check_format();
    m.read_info();
    m.read_index();
    m.probe_last_frame(*this);
  } catch (const InputError&) {
    // A file shorter than it says that does not read as a `.part` is a copy cut short.
    if (!m.truncated.empty()) m.fail_truncated();
    throw;
  }
}

RunReader::~RunReader() = default;

const RunInfo& RunReader::info() const { return impl_->info; }
const Scene& RunReader::scene() const { return impl_->scene; }
std::int64_t RunReader::hdf5_file() const { return impl_->file.get(); }

const std::filesystem::path& RunReader::path() const { return impl_->path; }
bool RunReader::complete() const { return impl_->complete; }
const std::string& RunReader::stop_reason() const { return impl_->stop_reason; }
RunWriterOptions RunReader::stored_output() const { return impl_->stored; }
std::size_t RunReader::frame_count() const { return impl_->frame_count; }
std::vector<double> RunReader::frame_times() const { return impl_->times; }
std::vector<std::int64_t> RunReader::contact_offsets() const { return impl_->offsets; }

Frame RunReader::read_frame(std::size_t f) const {
  const Impl& m = *impl_;
  if (f >= m.frame_count)
    throw std::out_of_range(fmt::format("run file '{}': frame {} requested, the file holds {} frames",
                                        m.path.string(), f, m.frame_count));
  h5::QuietErrors quiet;
  Frame fr;
  fr.index = f;
  fr.time = m.times[f];
  fr.step = m.steps[f];
  const hsize_t nb = m.bodies;
  if (m.frames_stored && nb > 0) {
    fr.position.resize(2 * nb);
    fr.velocity.resize(2 * nb);
    fr.angle.resize(nb);
    fr.angular_velocity.resize(nb);
    m.read_rows(m.position, "/frames/position", H5T_NATIVE_FLOAT, f, 1, 2 * nb, fr.position.data());
    m.read_rows(m.velocity, "/frames/velocity", H5T_NATIVE_FLOAT, f, 1, 2 * nb, fr.velocity.data());
    m.read_rows(m.angle, "/frames/angle", H5T_NATIVE_FLOAT, f, 1, nb, fr.angle.data());
    m.read_rows(m.omega, "/frames/angular_velocity", H5T_NATIVE_FLOAT, f, 1, nb, fr.angular_velocity.data());
  }
  m.read_intruder(fr);
  const hsize_t first = static_cast<hsize_t>(m.offsets[f]);
  const hsize_t n = static_cast<hsize_t>(m.offsets[f + 1]) - first;
  if (n > 0) {
    std::vector<std::uint32_t> a(n);
    std::vector<std::int32_t> b(n);
    std::vector<float> fn(n), ft(n), normal(2 * n), point(2 * n);
    m.read_rows(m.c_body_a, "/contacts/body_a", H5T_NATIVE_UINT32, first, n, 1, a.data());
    m.read_rows(m.c_body_b, "/contacts/body_b", H5T_NATIVE_INT32, first, n, 1, b.data());
    m.read_rows(m.c_normal_force, "/contacts/normal_force", H5T_NATIVE_FLOAT, first, n, 1, fn.data());
    m.read_rows(m.c_tangential_force, "/contacts/tangential_force", H5T_NATIVE_FLOAT, first, n, 1, ft.data());
    m.read_rows(m.c_normal, "/contacts/normal", H5T_NATIVE_FLOAT, first, n, 2, normal.data());
    m.read_rows(m.c_point, "/contacts/point", H5T_NATIVE_FLOAT, first, n, 2, point.data());
    fr.contacts.resize(n);
    for (hsize_t i = 0; i < n; ++i) {
      ContactRecord& c = fr.contacts[i];
      c.body_a = a[i];
      c.body_b = b[i];
      c.normal_force = fn[i];
      c.tangential_force = ft[i];
      c.normal[0] = normal[2 * i];
      c.normal[1] = normal[2 * i + 1];
      c.point[0] = point[2 * i];
      c.point[1] = point[2 * i + 1];
    }
  }
  m.check_frame(fr);
  return fr;
}

std::vector<DragSample> RunReader::read_drag() const {
  const Impl& m = *impl_;
  h5::QuietErrors quiet;
  const hsize_t n = m.drag_count;
  const auto time = m.read_all<double>("/drag/time", H5T_NATIVE_DOUBLE, n);
  const auto force = m.read_all<double>("/drag/force", H5T_NATIVE_DOUBLE, n, 2);
  const auto fmax = m.read_all<double>("/drag/force_max", H5T_NATIVE_DOUBLE, n);
  const std::size_t keep = m.sound_rows(n, "/drag", [&](std::size_t i) -> std::string {
    if (!std::isfinite(time[i]) || (i > 0 && !(time[i] > time[i - 1])))
      return fmt::format("has time {} s (the row before: {} s)", time[i], i > 0 ? time[i - 1] : 0.0);
    if (!(std::isfinite(force[2 * i]) && std::isfinite(force[2 * i + 1]) && std::isfinite(fmax[i])))
      return "holds a force that is not finite";
    return {};
  });
  std::vector<DragSample> out(keep);
  for (hsize_t i = 0; i < keep; ++i) {
    out[i].time = time[i];
    out[i].force[0] = force[2 * i];
    out[i].force[1] = force[2 * i + 1];
    out[i].force_max = fmax[i];
  }
  return out;
}

std::vector<ContactEvent> RunReader::read_events() const {
  const Impl& m = *impl_;
  h5::QuietErrors quiet;
  const hsize_t n = m.event_count;
  const auto time = m.read_all<double>("/events/time", H5T_NATIVE_DOUBLE, n);
  const auto kind = m.read_all<std::uint8_t>("/events/kind", H5T_NATIVE_UINT8, n);
  const auto a = m.read_all<std::uint32_t>("/events/body_a", H5T_NATIVE_UINT32, n);
  const auto b = m.read_all<std::int32_t>("/events/body_b", H5T_NATIVE_INT32, n);
  std::vector<std::int64_t> step;
  if (m.has_event_step) {
    step = m.read_all<std::int64_t>("/events/step", H5T_NATIVE_INT64, n);
  } else {
    // Files without /events/step: recover the step from the time.
    step.resize(n);
    for (hsize_t i = 0; i < n; ++i) step[i] = m.info.dt > 0 ? std::llround(time[i] / m.info.dt) : 0;
  }
  const std::size_t keep = m.sound_rows(n, "/events", [&](std::size_t i) -> std::string {
    if (kind[i] != static_cast<std::uint8_t>(ContactEventKind::kMade) &&
        kind[i] != static_cast<std::uint8_t>(ContactEventKind::kBroken))
      return fmt::format("has kind {}, expected 1 (made) or 2 (broken)", kind[i]);
    if (!(a[i] < m.bodies) || !m.is_body_or_wall(b[i]))
      return fmt::format("joins bodies {} and {}; the file has {} bodies (and walls -1 .. -4)", a[i], b[i], m.bodies);
    if (!std::isfinite(time[i]) || (i > 0 && time[i] < time[i - 1]))
      return fmt::format("has time {} s (the row before: {} s)", time[i], i > 0 ? time[i - 1] : 0.0);
    return {};
  });
  std::vector<ContactEvent> out(keep);
  for (hsize_t i = 0; i < keep; ++i) {
    out[i].time = time[i];
    out[i].step = step[i];
    out[i].kind = static_cast<ContactEventKind>(kind[i]);
    out[i].body_a = a[i];
    out[i].body_b = b[i];
  }
  return out;
}

void RunReader::replay(EventSink& sink, const ReplayOptions& options) const {
  const Impl& m = *impl_;
  const std::vector<ContactEvent> events = read_events();
  const std::vector<DragSample> drag = read_drag();
  // A drag sample belongs to the frame at the same step; half a step absorbs rounding of times.
  const double tol = m.info.dt > 0 ? 0.5 * m.info.dt : 0.0;
  std::size_t ie = 0, id = 0;
  // Events and drag samples in time order up to a limit; events first at equal times
  // (they happen during the force pass, the drag sample closes the step).
  auto deliver_until = [&](std::int64_t step_limit, double time_limit) {
    while (true) {
      const bool ev_ok = ie < events.size() && events[ie].step <= step_limit;
      const bool dr_ok = id < drag.size() && drag[id].time <= time_limit;
      if (!ev_ok && !dr_ok) break;
      if (ev_ok && (!dr_ok || events[ie].time <= drag[id].time)) {
        const ContactEvent& ev = events[ie++];
        if (ev.kind == ContactEventKind::kMade) sink.on(ContactMade{ev}); else sink.on(ContactBroken{ev});
      } else {
        sink.on(DragSampled{drag[id++]});
      }
    }
  };
  sink.on_start(m.info);
  const std::size_t stride = std::max<std::size_t>(options.stride, 1);
  std::size_t in_window = 0;
  for (std::size_t f = 0; f < m.frame_count; ++f) {
    const double t = m.times[f];
    if (t < options.t_begin || t > options.t_end) continue;
    if (in_window++ % stride != 0) continue;
    deliver_until(m.steps[f], t + tol);
    const Frame fr = read_frame(f);
    sink.on(FrameReady{fr});
  }
  deliver_until(std::numeric_limits<std::int64_t>::max(), std::numeric_limits<double>::infinity());
  sink.on_finish();
}

}  // namespace chainscope::sim
