# sim/: the simulator. Knows nothing of analysis.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chainscope_sim STATIC ${SIM_SOURCES})
target_include_directories(chainscope_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(chainscope_sim PUBLIC CHAINSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(chainscope_sim
  PUBLIC chainscope_options Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX fmt::fmt
  PRIVATE hdf5::hdf5)
