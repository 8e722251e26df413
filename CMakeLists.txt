cmake_minimum_required(VERSION 3.25)
project(Paprsek VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PAPRSEK_NATIVE "Optimise for this machine's CPU (-march=native)" ON)
option(PAPRSEK_WERROR "Treat warnings as errors" OFF)
set(PAPRSEK_SANITIZE "" CACHE STRING "Sanitizers: '', 'address' (ASan+UBSan) or 'thread'")
option(PAPRSEK_TESTS "Build the tests" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(Sanitizers)
include(Dependencies)

add_subdirectory(common)
add_subdirectory(server)

if(PAPRSEK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
