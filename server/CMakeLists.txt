# The renderer, one static library per area of server/render/, each linking
# only what it uses.
function(paprsek_render_area name)
  cmake_parse_arguments(ARG "" "" "DIRS;PUBLIC;PRIVATE" ${ARGN})
  set(sources "")
  foreach(dir ${ARG_DIRS})
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC paprsek_options ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  else()  # an area with headers only
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE paprsek_options ${ARG_PUBLIC})
  endif()
endfunction()

paprsek_render_area(paprsek_math DIRS math)
paprsek_render_area(paprsek_accel DIRS accel PUBLIC paprsek_math)
# The checker's formula is the grid's (common/grid/checker.h), shared with
# the receivers that draw it.
paprsek_render_area(paprsek_texture DIRS texture
  PUBLIC paprsek_math PRIVATE paprsek_grid PNG::PNG libjpeg-turbo::turbojpeg)
paprsek_render_area(paprsek_geometry DIRS geometry
  PUBLIC paprsek_math Boost::headers PRIVATE tinyobjloader::tinyobjloader)
paprsek_render_area(paprsek_scene DIRS scene
  PUBLIC paprsek_geometry paprsek_texture PRIVATE nlohmann_json::nlohmann_json)
# core: the frame entry point with the reference tracer (core/) and the fast
# tracer (fast/), which dispatch to each other's per-frame scene forms, and
# adaptive subsampling (subsample/) over either.
paprsek_render_area(paprsek_core DIRS core fast subsample
  PUBLIC paprsek_scene paprsek_accel paprsek_grid TBB::tbb Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)

add_library(paprsek_render INTERFACE)
target_link_libraries(paprsek_render INTERFACE paprsek_core)

add_executable(paprsek-render apps/render_main.cpp)
target_link_libraries(paprsek-render PRIVATE paprsek_render CLI11::CLI11)

# Generates the shipped bitmap textures in scenes/textures/ from code.
add_executable(paprsek-texgen apps/texgen_main.cpp)
target_link_libraries(paprsek-texgen PRIVATE paprsek_texture CLI11::CLI11)
# No fused multiply-add contraction, so baked procedural textures come out
# bit-identical whichever compiler and CPU built them, and a bitmap's SIMD
# samples equal its scalar ones.
# The renderer's fill of interpolated cells likewise, so that it equals the
# reconstruction rule's (common/grid, built the same way) byte for byte.
set_source_files_properties(render/texture/procedural.cpp render/texture/image_texture.cpp
  render/subsample/cell_fill.cpp apps/texgen_main.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# GCC 12 leaves libstdc++'s masked assignment on fixed-size simd types
# (where(m, x) = y) as an out-of-line call in large functions; the packet
# shading and tracing files raise its inlining limits so it stays inline.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(render/fast/packet_shader.cpp render/fast/fast_tracer.cpp
    render/fast/fast_scene_packet.cpp render/fast/fast_scene_primary_packet.cpp
    PROPERTIES COMPILE_OPTIONS "--param=max-inline-insns-auto=200;--param=inline-unit-growth=400;--param=large-function-growth=400")
endif()

# --- server and probe (begin)
# JPEG encoding of frames (libjpeg, one compressor per thread).
add_library(paprsek_stream STATIC stream/jpeg_encoder.cpp)
target_include_directories(paprsek_stream PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_stream PUBLIC paprsek_texture PRIVATE paprsek_jpeg)

# Boost.Asio settings for every target that includes net/asio.h.
add_library(paprsek_asio INTERFACE)
target_link_libraries(paprsek_asio INTERFACE Boost::headers Threads::Threads)
target_compile_definitions(paprsek_asio INTERFACE BOOST_ASIO_SEPARATE_COMPILATION
  BOOST_ASIO_NO_DEPRECATED
  $<$<CXX_COMPILER_ID:Clang>:BOOST_ASIO_HAS_CO_AWAIT=1 BOOST_ASIO_HAS_STD_COROUTINE=1>)

# Sessions, scheduler, encoder stage, acceptor: the server minus its main.
add_library(paprsek_net STATIC
  net/asio_impl.cpp
  net/auth_limiter.cpp
  net/encoder_stage.cpp
  net/scene_assets.cpp
  net/scene_catalog.cpp
  net/scheduler.cpp
  net/server.cpp
  net/session.cpp
  net/session_handlers.cpp
  net/session_write.cpp
  net/stream_state.cpp
  net/wire_convert.cpp)
target_include_directories(paprsek_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_net PUBLIC paprsek_render paprsek_stream paprsek_common
  paprsek_asio spdlog::spdlog)

# g++ 12 reports -Wnull-dereference inside Asio's own scheduler code once
# it is inlined here; Asio's code is not ours to change.
set_source_files_properties(net/asio_impl.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

add_executable(paprsek-server apps/server_main.cpp)
target_link_libraries(paprsek-server PRIVATE paprsek_net CLI11::CLI11)
target_compile_definitions(paprsek-server PRIVATE PAPRSEK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

# The probe's connection library (blocking sockets, no Asio), shared by
# paprsek-probe and the integration tests.
add_library(paprsek_probe STATIC
  probe/asset_assembler.cpp
  probe/camera_script.cpp
  probe/client.cpp
  probe/connection.cpp
  probe/grid_image.cpp
  probe/jpeg_decode.cpp
  probe/report.cpp
  probe/run.cpp
  probe/soak.cpp)
target_include_directories(paprsek_probe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_probe PUBLIC paprsek_common paprsek_grid paprsek_texture
  nlohmann_json::nlohmann_json PRIVATE paprsek_tcp libjpeg-turbo::turbojpeg)

add_executable(paprsek-probe apps/probe_main.cpp)
target_link_libraries(paprsek-probe PRIVATE paprsek_probe CLI11::CLI11)

# A time-bounded soak: many probe clients against one server (run by hand).
add_executable(paprsek-soak apps/soak_main.cpp)
target_link_libraries(paprsek-soak PRIVATE paprsek_probe CLI11::CLI11)

# g++ 12 (with --param=ipa-max-aa-steps=0, cmake/Warnings.cmake) reports
# -Wnull-dereference inside CLI11's option results once they are inlined
# (libstdc++'s growth of a vector of strings); CLI11's code is not ours.
set_property(SOURCE apps/render_main.cpp apps/texgen_main.cpp apps/server_main.cpp
  apps/probe_main.cpp apps/soak_main.cpp APPEND PROPERTY COMPILE_OPTIONS -Wno-null-dereference)
# --- server and probe (end)
