# sim/: the simulator (the physics and its step; the threading runtime in parallel/, header
# only). Knows nothing of analysis. Below it, and linked by it: model/ (the shared data
# model), scene/ (the scene file) and io/ (the file formats).
add_subdirectory(model)
add_subdirectory(scene)
add_subdirectory(io)
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chainscope_sim STATIC ${SIM_SOURCES})
target_link_libraries(chainscope_sim
  PUBLIC chainscope_model chainscope_scene chainscope_io OpenMP::OpenMP_CXX fmt::fmt
  PRIVATE hdf5::hdf5)
