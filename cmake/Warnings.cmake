# paprsek_options: linked by every target; warnings, -Werror and CPU flags.
add_library(paprsek_options INTERFACE)
target_compile_options(paprsek_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
  -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough -Wformat=2)
if(PAPRSEK_WERROR)
  target_compile_options(paprsek_options INTERFACE -Werror)
endif()
if(PAPRSEK_NATIVE)
  target_compile_options(paprsek_options INTERFACE -march=native)
endif()
