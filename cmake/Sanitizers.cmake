# PAPRSEK_SANITIZE=address: ASan + UBSan; =thread: TSan (with the std::thread
# pool back end, since Debian's oneTBB is not instrumented).
if(PAPRSEK_SANITIZE STREQUAL "address")
  set(_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    list(APPEND _san -fno-sanitize=function)
  endif()
elseif(PAPRSEK_SANITIZE STREQUAL "thread")
  set(_san -fsanitize=thread -fno-omit-frame-pointer)
  target_compile_definitions(paprsek_options INTERFACE PAPRSEK_STD_THREAD_POOL=1)
elseif(NOT PAPRSEK_SANITIZE STREQUAL "")
  message(FATAL_ERROR "PAPRSEK_SANITIZE must be '', 'address' or 'thread', got '${PAPRSEK_SANITIZE}'")
endif()
if(_san)
  target_compile_options(paprsek_options INTERFACE ${_san} -g)
  target_link_options(paprsek_options INTERFACE ${_san})
endif()

# PAPRSEK_FUZZ: the libFuzzer targets in tests/fuzz (clang only). All code
# gets libFuzzer's coverage instrumentation, so the one clang
# ASan+UBSan build can also be the fuzzer build.
option(PAPRSEK_FUZZ "Build the libFuzzer targets (clang; best with PAPRSEK_SANITIZE=address)" OFF)
if(PAPRSEK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PAPRSEK_FUZZ needs clang (libFuzzer); the compiler is "
                        "${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(paprsek_options INTERFACE -fsanitize=fuzzer-no-link)
  target_link_options(paprsek_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
