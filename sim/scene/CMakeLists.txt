# sim/scene/: the scene file (docs/scene.md): the Scene, its key table, the TOML loader with
# its checks, and the resolved scene written back as TOML.
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chainscope_scene STATIC ${SCENE_SOURCES})
target_link_libraries(chainscope_scene PUBLIC chainscope_model tomlplusplus::tomlplusplus fmt::fmt)
