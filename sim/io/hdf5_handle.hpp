// Internal to the run file (run_writer.cpp, run_reader.cpp): RAII for HDF5 ids, small
// attribute/dataset helpers, and HDF5's error stack turned into one line of text so that
// failures become InputError / RuntimeFailure messages instead of stderr dumps.
// Not part of the public sim API: include it only from sim/*.cpp.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace chainscope::sim::h5 {

// The layout version this code writes and reads (root attribute format_version,
// docs/run_file.md, section 1.1).
inline constexpr const char* kFormatName = "chainscope-run";
inline constexpr int kFormatVersion = 1;

// Owns one HDF5 id and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      closer_ = o.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now; returns false if HDF5 reported an error while closing.
  bool reset() {
    bool ok = true;
    if (id_ >= 0 && closer_ != nullptr) ok = closer_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

inline Handle file(hid_t id) { return {id, H5Fclose}; }
inline Handle group(hid_t id) { return {id, H5Gclose}; }
inline Handle dataset(hid_t id) { return {id, H5Dclose}; }
inline Handle space(hid_t id) { return {id, H5Sclose}; }
inline Handle attribute(hid_t id) { return {id, H5Aclose}; }
inline Handle type(hid_t id) { return {id, H5Tclose}; }
inline Handle plist(hid_t id) { return {id, H5Pclose}; }

// Writes a scalar attribute holding `value` as a variable-length UTF-8 string (h5py reads
// it as str); false if HDF5 refused.
inline bool write_string_attribute(hid_t obj, const char* name, const std::string& value) {
  Handle t = type(H5Tcopy(H5T_C_S1));
  if (H5Tset_size(t, H5T_VARIABLE) < 0 || H5Tset_cset(t, H5T_CSET_UTF8) < 0) return false;
  Handle sp = space(H5Screate(H5S_SCALAR));
  Handle a = attribute(H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT));
  const char* p = value.c_str();
  return a.valid() && H5Awrite(a, t, &p) >= 0;
}

// One error's description on one line. HDF5's file drivers describe a failed system call
// at length (time, file name, descriptor, buffer, sizes): of that, keep the system's error
// message, e.g. "No space left on device".
inline std::string error_description(const char* desc) {
  std::string d(desc);
  constexpr std::string_view kMessage = "error message = '";
  if (const auto at = d.find(kMessage); at != std::string::npos) {
    const auto begin = at + kMessage.size();
    const auto end = d.find('\'', begin);
    if (end != std::string::npos) return d.substr(begin, end - begin);
  }
  for (char& c : d)
    if (c == '\n' || c == '\r') c = ' ';
  return d;
}

// Collects the descriptions of the current error stack, innermost last, e.g.
// "unable to open file; truncated file: eof = 1024, sblock->base_addr = 0, stored_eof = 4096".
inline std::string error_stack_text() {
  std::vector<std::string> lines;
  auto walk = [](unsigned, const H5E_error2_t* err, void* data) -> herr_t {
    auto* out = static_cast<std::vector<std::string>*>(data);
    if (err->desc != nullptr && err->desc[0] != '\0') out->push_back(error_description(err->desc));
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk, &lines);
  std::string text;
  // Upward walk lists the innermost (most specific) error first; keep the two most specific.
  for (std::size_t i = 0; i < lines.size() && i < 2; ++i) {
    if (!text.empty()) text += "; ";
    text += lines[i];
  }
  return text.empty() ? std::string("unknown HDF5 error") : text;
}

// True if the current error stack holds the given minor error (e.g. H5E_TRUNCATED).
inline bool error_stack_has_minor(hid_t minor) {
  struct Query { hid_t minor; bool found; } q{minor, false};
  auto walk = [](unsigned, const H5E_error2_t* err, void* data) -> herr_t {
    auto* query = static_cast<Query*>(data);
    if (err->min_num == query->minor) query->found = true;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk, &q);
  return q.found;
}

// Stops HDF5 from printing its error stack for the lifetime of this object: our callers
// turn failures into exceptions with a message of their own.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace chainscope::sim::h5
