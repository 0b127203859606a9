// The state file (docs/run_file.md, section 6): one HDF5 dataset per member that
// visit_state() names, under groups /world/grains, /world/neighbours, /world/sets; the run
// loop's progress under /progress; the run-file rows under /rows; root attributes name the
// format and the run.
#include "sim/run_state.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <unistd.h>

#include <system_error>
#include <type_traits>

#include "sim/model/errors.hpp"
#include "sim/io/hdf5_handle.hpp"

namespace chainscope::sim {
namespace {

constexpr const char* kFormatName = "chainscope-state";
constexpr int kFormatVersion = 1;

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  else if constexpr (std::is_same_v<T, std::uint8_t> || std::is_same_v<T, bool>) return H5T_NATIVE_UINT8;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  else static_assert(sizeof(T) == 0, "no HDF5 type for this member");
}

template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};

// The groups that enter() and leave() walk, as a path prefix.
class GroupPath {
 public:
  void enter(const char* group) { path_.push_back(std::string(path_.empty() ? "" : path_.back()) + group + "/"); }
  void leave() { path_.pop_back(); }
  std::string name(const char* member) const { return (path_.empty() ? std::string() : path_.back()) + member; }

 private:
  std::vector<std::string> path_;
};

// Writes each member as a dataset: a scalar, a 1-D array, or [n, 2] for shear histories.
class StateWriter : public GroupPath {
 public:
  StateWriter(hid_t file, const std::filesystem::path& path) : file_(file), path_(path) {
    lcpl_ = h5::plist(H5Pcreate(H5P_LINK_CREATE));
    H5Pset_create_intermediate_group(lcpl_, 1);
  }

  template <class T>
  void operator()(const char* member, T& value) {
    if constexpr (is_vector<T>::value) {
      using E = typename T::value_type;
      if constexpr (std::is_same_v<E, ShearHistory>) {
        static_assert(sizeof(ShearHistory) == 2 * sizeof(double));
        write(member, H5T_NATIVE_DOUBLE, {value.size(), 2}, value.data());
      } else {
        write(member, native_type<E>(), {value.size()}, value.data());
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      const std::uint8_t b = value ? 1 : 0;
      write(member, H5T_NATIVE_UINT8, {}, &b);
    } else {
      write(member, native_type<T>(), {}, &value);
    }
  }

 private:
  void write(const char* member, hid_t type, std::vector<hsize_t> dims, const void* data) {
    const std::string name = this->name(member);
    h5::Handle sp = h5::space(dims.empty() ? H5Screate(H5S_SCALAR)
                                           : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
    h5::Handle ds = h5::dataset(H5Dcreate2(file_, name.c_str(), type, sp, lcpl_, H5P_DEFAULT, H5P_DEFAULT));
    const bool empty = !dims.empty() && dims[0] == 0;
    if (!ds.valid() || (!empty && H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
      throw RuntimeFailure(fmt::format("writing state file '{}': {} ({})", path_.string(), name, h5::error_stack_text()));
  }

  hid_t file_;
  const std::filesystem::path& path_;
  h5::Handle lcpl_;
};

// Reads each member back, refusing a dataset whose shape does not fit it.
class StateReader : public GroupPath {
 public:
  StateReader(hid_t file, const std::filesystem::path& path) : file_(file), path_(path) {}

  template <class T>
  void operator()(const char* member, T& value) {
    if constexpr (is_vector<T>::value) {
      using E = typename T::value_type;
      const hsize_t width = std::is_same_v<E, ShearHistory> ? 2 : 1;
      const hsize_t n = rows(member, width);
      value.resize(n);
      if constexpr (std::is_same_v<E, ShearHistory>)
        read(member, H5T_NATIVE_DOUBLE, n, value.data());
      else
        read(member, native_type<E>(), n, value.data());
    } else if constexpr (std::is_same_v<T, bool>) {
      std::uint8_t b = 0;
      read(member, H5T_NATIVE_UINT8, 0, &b);
      value = b != 0;
    } else {
      read(member, native_type<T>(), 0, &value);
    }
  }

  // Rows of a 1-D (width 1) or [n, 2] (width 2) member.
  hsize_t rows(const char* member, hsize_t width) {
    h5::Handle ds = open(member);
    h5::Handle sp = h5::space(H5Dget_space(ds));
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_ndims(sp);
    H5Sget_simple_extent_dims(sp, dims, nullptr);
    if (rank != (width == 1 ? 1 : 2) || (width == 2 && dims[1] != 2)) fail(member, "has the wrong shape");
    return dims[0];
  }

 private:
  h5::Handle open(const char* member) const {
    h5::Handle ds = h5::dataset(H5Dopen2(file_, name(member).c_str(), H5P_DEFAULT));
    if (!ds.valid()) fail(member, "is missing");
    return ds;
  }
  void read(const char* member, hid_t type, hsize_t n, void* data) {
    h5::Handle ds = open(member);
    h5::Handle sp = h5::space(H5Dget_space(ds));
    const hssize_t points = H5Sget_simple_extent_npoints(sp);
    const bool scalar = H5Sget_simple_extent_type(sp) == H5S_SCALAR;
    if (n == 0 ? !scalar && points != 0 : points < 0 || static_cast<hsize_t>(points) % n != 0)
      fail(member, "has the wrong shape");
    if (points > 0 && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail(member, fmt::format("cannot be read ({})", h5::error_stack_text()));
  }
  [[noreturn]] void fail(const char* member, const std::string& what) const {
    throw InputError(fmt::format("state file '{}': {} {}; the file is damaged or from another chainscope; resume is "
                                 "not possible, rerun the scene",
                                 path_.string(), name(member), what));
  }

  hid_t file_;
  const std::filesystem::path& path_;
};

// The checkpoint's progress and rows, written and read by the same list.
template <class V>
void visit_checkpoint(V& v, RunCheckpoint& c) {
  v.enter("progress");
  c.progress.visit_state(v);
  v.leave();
  v("rows", c.rows.counts);
}

// A root attribute's text into `out`; false if it is missing or not one variable-length string.
bool read_string_attribute(hid_t obj, const char* name, std::string& out) {
  if (H5Aexists(obj, name) <= 0) return false;
  h5::Handle a = h5::attribute(H5Aopen(obj, name, H5P_DEFAULT));
  h5::Handle t = h5::type(H5Aget_type(a));
  h5::Handle sp = h5::space(H5Aget_space(a));
  if (H5Tget_class(t) != H5T_STRING || H5Tis_variable_str(t) <= 0 || H5Sget_simple_extent_npoints(sp) != 1) return false;
  h5::Handle mt = h5::type(H5Tcopy(H5T_C_S1));
  H5Tset_size(mt, H5T_VARIABLE);
  H5Tset_cset(mt, H5Tget_cset(t));
  char* p = nullptr;
  if (H5Aread(a, mt, &p) < 0 || p == nullptr) return false;
  out = p;
  H5free_memory(p);
  return true;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace

std::filesystem::path run_state_path(const std::filesystem::path& run_file) {
  return std::filesystem::path(run_file.string() + ".state");
}

std::filesystem::path run_file_of_part(const std::filesystem::path& part) {
  const std::string name = part.string();
  constexpr std::string_view kPart = ".part";
  if (name.size() <= kPart.size() || name.compare(name.size() - kPart.size(), kPart.size(), kPart) != 0) return {};
  return name.substr(0, name.size() - kPart.size());
}

void write_run_state(const std::filesystem::path& path, const RunCheckpoint& checkpoint, World& world) {
  const std::filesystem::path tmp(path.string() + ".tmp");
  h5::QuietErrors quiet;
  {
    h5::Handle file = h5::file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    if (!file.valid())
      throw RuntimeFailure(fmt::format("cannot create state file '{}' ({})", tmp.string(), h5::error_stack_text()));
    const int version = kFormatVersion;
    h5::Handle sp = h5::space(H5Screate(H5S_SCALAR));
    h5::Handle a = h5::attribute(H5Acreate2(file, "format_version", H5T_STD_I32LE, sp, H5P_DEFAULT, H5P_DEFAULT));
    if (!h5::write_string_attribute(file, "format", kFormatName) || !a.valid() ||
        H5Awrite(a, H5T_NATIVE_INT, &version) < 0 ||
        !h5::write_string_attribute(file, "chainscope_version", checkpoint.chainscope_version) ||
        !h5::write_string_attribute(file, "run_id", checkpoint.run_id) ||
        !h5::write_string_attribute(file, "scene_toml", checkpoint.scene_toml) ||
        !h5::write_string_attribute(file, "series", joined(checkpoint.rows.names)))
      throw RuntimeFailure(fmt::format("writing state file '{}': its root attributes ({})", tmp.string(),
                                       h5::error_stack_text()));
    a.reset();
    StateWriter w(file, tmp);
    RunCheckpoint c = checkpoint;
    visit_checkpoint(w, c);
    w.enter("world");
    world.visit_state(w);
    w.leave();
    if (!file.reset())
      throw RuntimeFailure(fmt::format("writing state file '{}': cannot close it ({})", tmp.string(),
                                       h5::error_stack_text()));
  }
  // On the disk before it replaces the last checkpoint.
  if (const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw RuntimeFailure(fmt::format("cannot rename '{}' to '{}' ({})", tmp.string(), path.string(), ec.message()));
}

struct RunStateFile::Impl {
  std::filesystem::path path;
  h5::Handle file;
  RunCheckpoint checkpoint;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("state file '{}': {}", path.string(), what));
  }
};

RunStateFile::RunStateFile(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    m.fail("no such file; the run stopped before its first checkpoint (output.checkpoint_interval) or was not "
           "written by this chainscope: rerun the scene");
  h5::QuietErrors quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0) m.fail("not an HDF5 file");
  m.file = h5::file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!m.file.valid()) m.fail(fmt::format("HDF5 cannot open it ({})", h5::error_stack_text()));
  std::string format;
  if (!read_string_attribute(m.file, "format", format) || format != kFormatName)
    m.fail(fmt::format("not a chainscope state file (root attribute format is not \"{}\")", kFormatName));
  int version = 0;
  {
    h5::Handle a = h5::attribute(H5Aopen(m.file, "format_version", H5P_DEFAULT));
    if (!a.valid() || H5Aread(a, H5T_NATIVE_INT, &version) < 0 || version != kFormatVersion)
      m.fail(fmt::format("format_version {}, this chainscope reads version {}", version, kFormatVersion));
  }
  RunCheckpoint& c = m.checkpoint;
  std::string series;
  if (!read_string_attribute(m.file, "chainscope_version", c.chainscope_version) ||
      !read_string_attribute(m.file, "run_id", c.run_id) || !read_string_attribute(m.file, "scene_toml", c.scene_toml) ||
      !read_string_attribute(m.file, "series", series))
    m.fail("a root attribute (chainscope_version, run_id, scene_toml, series) is missing");
  for (std::size_t at = 0; !series.empty() && at <= series.size();) {
    const std::size_t comma = std::min(series.find(',', at), series.size());
    c.rows.names.push_back(series.substr(at, comma - at));
    at = comma + 1;
  }
  StateReader r(m.file, path);
  visit_checkpoint(r, c);
  if (c.rows.counts.size() != c.rows.names.size())
    m.fail(fmt::format("{} row counts for {} series", c.rows.counts.size(), c.rows.names.size()));
}

RunStateFile::~RunStateFile() = default;

const RunCheckpoint& RunStateFile::checkpoint() const { return impl_->checkpoint; }

std::vector<GrainInit> RunStateFile::grains() const {
  h5::QuietErrors quiet;
  StateReader r(impl_->file, impl_->path);
  std::vector<double> x, y, radius;
  r.enter("world");
  r.enter("grains");
  r("x", x);
  r("y", y);
  r("radius", radius);
  if (x.size() != radius.size() || y.size() != radius.size())
    impl_->fail(fmt::format("{} x, {} y and {} radii of grains", x.size(), y.size(), radius.size()));
  std::vector<GrainInit> grains(radius.size());
  for (std::size_t k = 0; k < grains.size(); ++k) grains[k] = GrainInit{x[k], y[k], radius[k]};
  return grains;
}

void RunStateFile::restore(World& world) const {
  h5::QuietErrors quiet;
  StateReader r(impl_->file, impl_->path);
  r.enter("world");
  world.visit_state(r);
  r.leave();
  // The step indexes every per-grain array by grain: they must all be as long as the grains.
  const GrainStore& g = world.grains();
  for (const std::size_t n : {g.y.size(), g.vx.size(), g.vy.size(), g.omega.size(), g.fx.size(), g.fy.size(),
                              g.torque.size(), g.cfx.size(), g.cfy.size(), g.held.size(), g.asleep.size(),
                              g.still_steps.size(), g.radius.size(), g.inv_mass.size(), g.inv_inertia.size(),
                              g.angle.size(), g.mass.size(), g.x_ref.size(), g.y_ref.size()})
    if (n != g.x.size())
      impl_->fail(fmt::format("a grain array holds {} values for {} grains; the file is damaged", n, g.x.size()));
}

}  // namespace chainscope::sim
