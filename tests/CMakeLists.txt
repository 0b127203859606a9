find_package(GTest REQUIRED)
include(GoogleTest)
# Debian's Python, with the h5py, numpy and pandas of scripts/setup.sh (ahead of any other
# python3 on the PATH), for the tests that run the documentation's recipes.
find_program(CHAINSCOPE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(CHAINSCOPE_PYTHON3 NAMES python3)
# One test executable per module: tests/<module>/ tests <module>/, and every *.cpp in it is
# part of test_<module>; the simulator's libraries have their sub-folders (tests/sim/io/ tests
# sim/io/, tests/sim/scene/ sim/scene/), part of test_sim. Helpers and fixtures shared by
# several modules are in tests/common/.
foreach(module sim graph tracking apps)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*/*.cpp)
  if(_tests)
    add_executable(test_${module} ${_tests})
    target_link_libraries(test_${module} PRIVATE chainscope_apps GTest::gtest GTest::gtest_main)
    target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${module} PRIVATE
      CHAINSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      CHAINSCOPE_BINARY="$<TARGET_FILE:chainscope>"
      CHAINSCOPE_PYTHON="${CHAINSCOPE_PYTHON3}")
    add_dependencies(test_${module} chainscope)
    gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endforeach()
# The modules include only what their libraries may link (tests/layering.cmake).
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)
