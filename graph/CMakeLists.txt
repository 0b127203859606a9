# graph/: per-frame contact graph and its analyses. Links the shared data model
# (sim/model/) only, not the simulator.
file(GLOB GRAPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chainscope_graph STATIC ${GRAPH_SOURCES})
target_link_libraries(chainscope_graph PUBLIC chainscope_model Boost::boost Eigen3::Eigen fmt::fmt)
