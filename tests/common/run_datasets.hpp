// Every dataset of an HDF5 file as raw bytes, for tests that compare two run files to the
// last bit.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>
#endif

namespace chainscope::testing {

// Every dataset of an HDF5 file, by path, as its raw bytes (in the file's own type).
inline std::map<std::string, std::vector<unsigned char>> datasets_of(const std::filesystem::path& file) {
  std::map<std::string, std::vector<unsigned char>> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  if (f < 0) return out;
  auto visit = [](hid_t obj, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    if (info->type != H5O_TYPE_DATASET) return 0;
    const hid_t ds = H5Dopen2(obj, name, H5P_DEFAULT);
    const hid_t type = H5Dget_type(ds);
    const hid_t space = H5Dget_space(ds);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(n) * H5Tget_size(type));
    if (n > 0) H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    // The shape goes with the bytes: the same values in another shape are another dataset.
    hsize_t dims[4] = {0, 0, 0, 0};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    bytes.insert(bytes.end(), reinterpret_cast<unsigned char*>(dims), reinterpret_cast<unsigned char*>(dims + 4));
    (*static_cast<std::map<std::string, std::vector<unsigned char>>*>(data))[name] = std::move(bytes);
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(ds);
    return 0;
  };
  H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_NATIVE, visit, &out, H5O_INFO_BASIC);
  H5Fclose(f);
  return out;
}

// Every dataset of `a` is in `b` with the same shape and bytes, and `b` has no other.
inline void expect_same_datasets(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto da = datasets_of(a), db = datasets_of(b);
  ASSERT_FALSE(da.empty()) << a;
  ASSERT_EQ(da.size(), db.size());
  for (const auto& [name, bytes] : da) {
    ASSERT_TRUE(db.count(name)) << name;
    EXPECT_TRUE(bytes == db.at(name)) << name << " differs";
  }
}

}  // namespace chainscope::testing
