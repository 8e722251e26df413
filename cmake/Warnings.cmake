# paprsek_options: linked by every target; warnings, -Werror and CPU flags.
add_library(paprsek_options INTERFACE)
target_compile_options(paprsek_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
  -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough -Wformat=2)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # g++ 12 reports false -Wrestrict overlaps inside std::string concatenation
  # at -O3 (GCC bug 105329).
  target_compile_options(paprsek_options INTERFACE -Wno-restrict)
endif()
if(PAPRSEK_WERROR)
  target_compile_options(paprsek_options INTERFACE -Werror)
endif()
if(PAPRSEK_NATIVE)
  target_compile_options(paprsek_options INTERFACE -march=native)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 15)
    # clang 14 miscompiles libstdc++ 12's std::experimental::simd masked
    # assignment (where(mask, v) = x) on AVX-512 registers: stay on AVX2.
    target_compile_options(paprsek_options INTERFACE -mno-avx512f)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # On AVX-512, g++ 12's inliner takes libstdc++'s simd blends of a mask
    # known at the call (__builtin_constant_p on the mask's bits, read
    # through the argument's memory) for unreachable, and drops whole
    # functions (the wide packet walk's tests: an empty body, an endless
    # loop). Not letting its summaries follow arguments through memory
    # keeps them.
    target_compile_options(paprsek_options INTERFACE --param=ipa-max-aa-steps=0)
  endif()
endif()
