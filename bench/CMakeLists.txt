# paprsek-bench: the renderer against its own baselines and against Embree 3
# (the reference CPU kernels). Embree is optional and linked into this
# program only, never into the server.
find_package(embree 3 CONFIG QUIET)

add_executable(paprsek-bench
  main.cpp cli.cpp context.cpp report.cpp timing.cpp machine.cpp
  rays.cpp mesh_gen.cpp scene_gen.cpp
  tracer_mode.cpp ray_bench.cpp paprsek_tracers.cpp frame_runner.cpp
  sections/mesh.cpp sections/scenes.cpp sections/techniques.cpp sections/techniques_primary.cpp
  sections/lights.cpp
  sections/accel.cpp sections/objects.cpp sections/subsample.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
target_include_directories(paprsek-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek-bench PRIVATE paprsek_render CLI11::CLI11 nlohmann_json::nlohmann_json)
# As the server's programs (server/CMakeLists.txt): a false -Wnull-dereference
# of g++ 12 inside CLI11.
set_property(SOURCE cli.cpp APPEND PROPERTY COMPILE_OPTIONS -Wno-null-dereference)
target_compile_definitions(paprsek-bench PRIVATE PAPRSEK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

# paprsek-grid-decode: a coded grid frame's decode, on one thread and two.
add_executable(paprsek-grid-decode grid_decode_main.cpp)
target_link_libraries(paprsek-grid-decode PRIVATE paprsek_grid)

if(embree_FOUND)
  message(STATUS "paprsek-bench: Embree ${embree_VERSION} found, benchmarking against it")
  target_sources(paprsek-bench PRIVATE embree_tracer.cpp)
  target_compile_definitions(paprsek-bench PRIVATE PAPRSEK_HAVE_EMBREE=1)
  target_link_libraries(paprsek-bench PRIVATE embree)
else()
  message(STATUS "paprsek-bench: Embree 3 not found (libembree-dev), its columns are left out")
endif()

# The compiler and flags this binary was built with, recorded in every report.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bench_config)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp CONTENT
"#include \"build_info.h\"
namespace paprsek::bench {
const char* const kCompiler = \"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";
const char* const kBuildType = \"${CMAKE_BUILD_TYPE}\";
const char* const kBuildFlags = \"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bench_config}} $<JOIN:$<TARGET_PROPERTY:paprsek_options,INTERFACE_COMPILE_OPTIONS>, >\";
}  // namespace paprsek::bench
")
