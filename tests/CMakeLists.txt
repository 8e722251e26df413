include(GoogleTest)

# PAPRSEK_TEST_ONLY (a regular expression) narrows the test sources while
# one area is being worked on; empty builds them all.
set(PAPRSEK_TEST_ONLY "" CACHE STRING "Only build server test sources matching this regex")
file(GLOB SERVER_TEST_SOURCES CONFIGURE_DEPENDS unit/server/*.cpp)
if(PAPRSEK_TEST_ONLY)
  list(FILTER SERVER_TEST_SOURCES INCLUDE REGEX "${PAPRSEK_TEST_ONLY}")
endif()
add_executable(paprsek_server_tests ${SERVER_TEST_SOURCES})
target_link_libraries(paprsek_server_tests PRIVATE paprsek_render paprsek_stream
  libjpeg-turbo::turbojpeg GTest::gtest_main)
target_compile_definitions(paprsek_server_tests PRIVATE PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(paprsek_server_tests DISCOVERY_TIMEOUT 60)

# --- protocol and integration tests (begin)
add_executable(paprsek_common_tests
  unit/common/asset_assembler_test.cpp
  unit/common/grid_decode_test.cpp
  unit/common/grid_messages_test.cpp
  unit/common/header_test.cpp
  unit/common/hmac_test.cpp
  unit/common/messages_test.cpp
  unit/common/settings_test.cpp
  unit/common/wire_test.cpp)
target_link_libraries(paprsek_common_tests PRIVATE paprsek_common paprsek_grid GTest::gtest_main)
target_compile_definitions(paprsek_common_tests PRIVATE PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(paprsek_common_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS common)

# Integration: a real paprsek-server per test on a loopback port, driven
# by the probe's connection library or the real paprsek-probe.
add_executable(paprsek_integration_tests
  integration/animation_scene_test.cpp
  integration/backpressure_test.cpp
  integration/bad_input_test.cpp
  integration/deadlines_test.cpp
  integration/grid_stream_test.cpp
  integration/handshake_test.cpp
  integration/harness.cpp
  integration/lifecycle_test.cpp
  integration/limits_test.cpp
  integration/multi_client_test.cpp
  integration/process.cpp
  integration/refinement_test.cpp
  integration/scene_assets_test.cpp
  integration/settings_test.cpp
  integration/shutdown_and_probe_test.cpp
  integration/stream_state_test.cpp
  integration/wire_convert_test.cpp)
# paprsek_net for wire_convert_test and stream_state_test, server code in-process.
target_link_libraries(paprsek_integration_tests PRIVATE paprsek_probe paprsek_net
  GTest::gtest_main)
target_compile_definitions(paprsek_integration_tests PRIVATE
  PAPRSEK_SERVER_BIN="$<TARGET_FILE:paprsek-server>"
  PAPRSEK_PROBE_BIN="$<TARGET_FILE:paprsek-probe>"
  PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(paprsek_integration_tests paprsek-server paprsek-probe)
gtest_discover_tests(paprsek_integration_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS integration TIMEOUT 60)
# --- protocol and integration tests (end)

# --- client tests (begin)
# Unit tests of the client's decoder, network link, input and settings,
# and end-to-end runs of the real paprsek-client (under an Xvfb started by
# the test, Mesa's software OpenGL) against a real paprsek-server or an
# in-test fake server.
if(PAPRSEK_CLIENT)
  file(GLOB CLIENT_TEST_SOURCES CONFIGURE_DEPENDS client/*.cpp)
  add_executable(paprsek_client_tests ${CLIENT_TEST_SOURCES} integration/process.cpp)
  target_include_directories(paprsek_client_tests PRIVATE integration)
  target_link_libraries(paprsek_client_tests PRIVATE paprsek_client_logic paprsek_client_view
    paprsek_texture libjpeg-turbo::turbojpeg libjpeg-turbo::jpeg GTest::gtest_main)
  target_compile_definitions(paprsek_client_tests PRIVATE
    PAPRSEK_CLIENT_BIN="$<TARGET_FILE:paprsek-client>"
    PAPRSEK_SERVER_BIN="$<TARGET_FILE:paprsek-server>"
    PAPRSEK_RENDER_BIN="$<TARGET_FILE:paprsek-render>"
    PAPRSEK_PROBE_BIN=""
    PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(paprsek_client_tests paprsek-client paprsek-server paprsek-render)
  gtest_discover_tests(paprsek_client_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS client TIMEOUT 90)
endif()
# --- client tests (end)

# --- fuzz targets (begin)
# libFuzzer targets (PAPRSEK_FUZZ, clang): the server's message decoder,
# the scene loader, the probe's and the client's JPEG frame decode, and the
# grid's wire forms. Seeds in
# fuzz/corpus/<target>/; .ci/fuzz.sh SECONDS runs each.
if(PAPRSEK_FUZZ)
  function(paprsek_fuzz_target name)
    add_executable(fuzz_${name} fuzz/${name}_fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endfunction()
  paprsek_fuzz_target(message_decoder paprsek_common)
  paprsek_fuzz_target(scene_loader paprsek_scene)
  paprsek_fuzz_target(jpeg_frame paprsek_probe)
  paprsek_fuzz_target(grid_codec paprsek_grid)
  if(PAPRSEK_CLIENT)
    paprsek_fuzz_target(client_jpeg paprsek_client_core)
    paprsek_fuzz_target(client_grid paprsek_client_core)
  endif()
endif()
# --- fuzz targets (end)
