# tracking/: chain identity across frames, breaks, creep. Links graph/ and the shared data
# model (sim/model/), not the simulator.
file(GLOB TRACKING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chainscope_tracking STATIC ${TRACKING_SOURCES})
target_link_libraries(chainscope_tracking PUBLIC chainscope_graph chainscope_model fmt::fmt)
