include(GoogleTest)

# PAPRSEK_TEST_ONLY (a regular expression) narrows the test sources while
# one area is being worked on; empty builds them all.
set(PAPRSEK_TEST_ONLY "" CACHE STRING "Only build server test sources matching this regex")
file(GLOB SERVER_TEST_SOURCES CONFIGURE_DEPENDS unit/server/*.cpp)
if(PAPRSEK_TEST_ONLY)
  list(FILTER SERVER_TEST_SOURCES INCLUDE REGEX "${PAPRSEK_TEST_ONLY}")
endif()
add_executable(paprsek_server_tests ${SERVER_TEST_SOURCES})
target_link_libraries(paprsek_server_tests PRIVATE paprsek_render GTest::gtest_main)
target_compile_definitions(paprsek_server_tests PRIVATE PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(paprsek_server_tests DISCOVERY_TIMEOUT 60)

# --- protocol and integration tests (begin)
add_executable(paprsek_common_tests
  unit/common/header_test.cpp
  unit/common/hmac_test.cpp
  unit/common/messages_test.cpp
  unit/common/settings_test.cpp
  unit/common/wire_test.cpp)
target_link_libraries(paprsek_common_tests PRIVATE paprsek_common GTest::gtest_main)
gtest_discover_tests(paprsek_common_tests DISCOVERY_TIMEOUT 60)

# Integration: a real paprsek-server per test on a loopback port, driven
# by the probe's connection library or the real paprsek-probe.
add_executable(paprsek_integration_tests
  integration/animation_scene_test.cpp
  integration/bad_input_test.cpp
  integration/handshake_test.cpp
  integration/harness.cpp
  integration/multi_client_test.cpp
  integration/process.cpp
  integration/refinement_test.cpp
  integration/settings_test.cpp
  integration/shutdown_and_probe_test.cpp)
target_link_libraries(paprsek_integration_tests PRIVATE paprsek_probe GTest::gtest_main)
target_compile_definitions(paprsek_integration_tests PRIVATE
  PAPRSEK_SERVER_BIN="$<TARGET_FILE:paprsek-server>"
  PAPRSEK_PROBE_BIN="$<TARGET_FILE:paprsek-probe>"
  PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(paprsek_integration_tests paprsek-server paprsek-probe)
gtest_discover_tests(paprsek_integration_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS integration TIMEOUT 60)
# --- protocol and integration tests (end)
