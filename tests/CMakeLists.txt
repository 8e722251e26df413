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
