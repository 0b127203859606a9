# sim/io/: the file formats: the HDF5 run file (docs/run_file.md) and its XDMF companion,
# the grain file (docs/scene.md, section 4), the reports' CSV, and the file-system helpers
# they share (one writer per file, space reserved before a write, whole-file reads).
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chainscope_io STATIC ${IO_SOURCES})
target_link_libraries(chainscope_io PUBLIC chainscope_model chainscope_scene fmt::fmt PRIVATE hdf5::hdf5)
