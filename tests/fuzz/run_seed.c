/* Writes a tiny run file in the layout of docs/run_file.md, section 1 (3 grains, 2 frames,
   2 contacts, 2 drag samples, 2 events) for the seed corpus of fuzz_run_reader
   (docs/fuzzing.md, section 4). Not part of the build:
     cc tests/fuzz/run_seed.c $(pkg-config --cflags --libs hdf5) -o run_seed
     ./run_seed layout_3_grains.h5 v18     # the 1.8 file format, checksummed metadata
     ./run_seed layout_3_grains_old_format.h5 old   # HDF5's earliest format, no checksums */
#include <hdf5.h>
#include <string.h>
#include <stdint.h>
static hid_t f;
static void ds(const char* name, hid_t type, int rank, hsize_t* dims, const void* data) {
  hid_t s = H5Screate_simple(rank, dims, NULL);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t d = H5Dcreate2(f, name, type, s, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (dims[0] > 0) H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(d); H5Pclose(lcpl); H5Sclose(s);
}
static void attr_num(hid_t obj, const char* name, hid_t type, const void* v) {
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, type, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, v); H5Aclose(a); H5Sclose(s);
}
static void attr_str(hid_t obj, const char* name, const char* v) {
  hid_t t = H5Tcopy(H5T_C_S1); H5Tset_size(t, H5T_VARIABLE); H5Tset_cset(t, H5T_CSET_UTF8);
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, t, &v); H5Aclose(a); H5Sclose(s); H5Tclose(t);
}
int main(int argc, char** argv) {
  if (argc != 3) return 2;
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  if (strcmp(argv[2], "old") == 0) H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_LATEST);
  else H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18);
  f = H5Fcreate(argv[1], H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  attr_str(f, "format", "chainscope-run");
  int32_t one = 1, zero = 0; double dt = 1e-6, fr = 0.0;
  attr_num(f, "format_version", H5T_STD_I32LE, &one);
  attr_str(f, "chainscope_version", "0.1.0");
  attr_str(f, "created", "2024-05-01T12:34:56Z");
  attr_str(f, "scene_toml", "[cell]\nwidth = 0.03\nheight = 0.03\n[intruder]\nenabled = false\n");
  attr_num(f, "dt", H5T_IEEE_F64LE, &dt);
  attr_num(f, "intruder_floor_friction", H5T_IEEE_F64LE, &fr);
  attr_num(f, "output_frames", H5T_STD_I32LE, &one);
  attr_num(f, "output_contacts", H5T_STD_I32LE, &one);
  attr_num(f, "output_events", H5T_STD_I32LE, &one);
  attr_num(f, "complete", H5T_STD_I32LE, &one);
  hsize_t B = 3, F = 2, M = 2, D = 2, E = 2;
  double radius[3] = {0.002, 0.0025, 0.002}, mass[3] = {1e-4, 1.5e-4, 1e-4};
  uint8_t kind[3] = {0, 0, 0};
  hsize_t d1[1] = {B}; ds("/bodies/radius", H5T_NATIVE_DOUBLE, 1, d1, radius);
  ds("/bodies/mass", H5T_NATIVE_DOUBLE, 1, d1, mass); ds("/bodies/kind", H5T_NATIVE_UINT8, 1, d1, kind);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  hid_t g = H5Gcreate2(f, "/walls", lcpl, H5P_DEFAULT, H5P_DEFAULT);
  double xmin = -0.015, xmax = 0.015;
  attr_num(g, "xmin", H5T_IEEE_F64LE, &xmin); attr_num(g, "xmax", H5T_IEEE_F64LE, &xmax);
  attr_num(g, "ymin", H5T_IEEE_F64LE, &xmin); attr_num(g, "ymax", H5T_IEEE_F64LE, &xmax);
  H5Gclose(g);
  double time[2] = {0, 0.001}; int64_t step[2] = {0, 1000}; int64_t off[3] = {0, 1, 2};
  float pos[12] = {0, 0, 0.0045, 0, -0.0045, 0.001, 0, 0, 0.0045, 0, -0.0045, 0.001}, vel[12] = {0}, ang[6] = {0}, om[6] = {0};
  hsize_t dF[1] = {F}, dFB2[3] = {F, B, 2}, dFB[2] = {F, B}, dO[1] = {F + 1};
  ds("/frames/time", H5T_NATIVE_DOUBLE, 1, dF, time); ds("/frames/step", H5T_NATIVE_INT64, 1, dF, step);
  ds("/frames/position", H5T_NATIVE_FLOAT, 3, dFB2, pos); ds("/frames/velocity", H5T_NATIVE_FLOAT, 3, dFB2, vel);
  ds("/frames/angle", H5T_NATIVE_FLOAT, 2, dFB, ang); ds("/frames/angular_velocity", H5T_NATIVE_FLOAT, 2, dFB, om);
  ds("/frames/contact_offset", H5T_NATIVE_INT64, 1, dO, off);
  uint32_t ca[2] = {0, 0}; int32_t cb[2] = {1, -1}; float fn[2] = {0.1f, 0.2f}, ft[2] = {0.01f, 0}, nrm[4] = {1, 0, -1, 0}, pt[4] = {0.002f, 0, -0.0065f, 0};
  hsize_t dM[1] = {M}, dM2[2] = {M, 2};
  ds("/contacts/body_a", H5T_NATIVE_UINT32, 1, dM, ca); ds("/contacts/body_b", H5T_NATIVE_INT32, 1, dM, cb);
  ds("/contacts/normal_force", H5T_NATIVE_FLOAT, 1, dM, fn); ds("/contacts/tangential_force", H5T_NATIVE_FLOAT, 1, dM, ft);
  ds("/contacts/normal", H5T_NATIVE_FLOAT, 2, dM2, nrm); ds("/contacts/point", H5T_NATIVE_FLOAT, 2, dM2, pt);
  double dtime[2] = {0.0005, 0.001}, dforce[4] = {0.1, 0, 0.2, 0}, dmax[2] = {0.15, 0.25};
  hsize_t dD[1] = {D}, dD2[2] = {D, 2};
  ds("/drag/time", H5T_NATIVE_DOUBLE, 1, dD, dtime); ds("/drag/force", H5T_NATIVE_DOUBLE, 2, dD2, dforce);
  ds("/drag/force_max", H5T_NATIVE_DOUBLE, 1, dD, dmax);
  double et[2] = {0.0002, 0.0008}; int64_t es[2] = {200, 800}; uint8_t ek[2] = {1, 2}; uint32_t ea[2] = {0, 0}; int32_t eb[2] = {1, 1};
  hsize_t dE[1] = {E};
  ds("/events/time", H5T_NATIVE_DOUBLE, 1, dE, et); ds("/events/step", H5T_NATIVE_INT64, 1, dE, es);
  ds("/events/kind", H5T_NATIVE_UINT8, 1, dE, ek); ds("/events/body_a", H5T_NATIVE_UINT32, 1, dE, ea);
  ds("/events/body_b", H5T_NATIVE_INT32, 1, dE, eb);
  H5Pclose(lcpl); H5Fclose(f); H5Pclose(fapl);
  return 0;
}
