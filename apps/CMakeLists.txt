# apps/: the chainscope command line, one thin file per subcommand.
# The built-in demo scene is data/scenes/demo.toml, embedded at build time.
file(READ ${PROJECT_SOURCE_DIR}/data/scenes/demo.toml CHAINSCOPE_DEMO_TOML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/demo_scene.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/demo_scene.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/demo.toml)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(chainscope_apps STATIC ${APP_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/commands.hpp)
set_target_properties(chainscope_apps PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(chainscope_apps PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(chainscope_apps PUBLIC chainscope_tracking chainscope_graph chainscope_sim chainscope_io chainscope_scene CLI11::CLI11 fmt::fmt PkgConfig::CAIRO)

add_executable(chainscope main.cpp)
target_link_libraries(chainscope PRIVATE chainscope_apps)

# MPI (Debian's OpenMPI) for `sweep` and `bench` under mpirun: only apps/mpi/ and the program
# link it; the libraries and the tests do not. Without it those commands run in one process.
option(CHAINSCOPE_WITH_MPI "Share sweep and bench runs over MPI when CMake finds it" ON)
if(CHAINSCOPE_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(CHAINSCOPE_WITH_MPI AND MPI_C_FOUND)
  add_library(chainscope_mpi STATIC ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_work_queue.cpp)
  target_link_libraries(chainscope_mpi PUBLIC chainscope_apps PRIVATE MPI::MPI_C)
  # The C interface from C++: not the removed C++ bindings that mpi.h would pull in.
  target_compile_definitions(chainscope_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(chainscope PRIVATE chainscope_mpi)
  target_compile_definitions(chainscope PRIVATE CHAINSCOPE_WITH_MPI)
  message(STATUS "chainscope: sweep and bench share their runs over MPI (${MPI_C_LIBRARIES})")
else()
  message(STATUS "chainscope: no MPI; sweep and bench run in one process")
endif()
set_target_properties(chainscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
