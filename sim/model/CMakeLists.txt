# sim/model/: the data model every layer shares (frames, run info, the event stream, the
# errors). Needs nothing but Eigen's header-only core; graph/ and tracking/ link this, not
# the simulator.
file(GLOB MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chainscope_model STATIC ${MODEL_SOURCES})
target_include_directories(chainscope_model PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(chainscope_model PUBLIC CHAINSCOPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(chainscope_model PUBLIC chainscope_options Eigen3::Eigen)
