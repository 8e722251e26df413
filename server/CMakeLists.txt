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
paprsek_render_area(paprsek_texture DIRS texture
  PUBLIC paprsek_math PRIVATE PNG::PNG libjpeg-turbo::turbojpeg)
paprsek_render_area(paprsek_geometry DIRS geometry
  PUBLIC paprsek_math Boost::headers PRIVATE tinyobjloader::tinyobjloader)
paprsek_render_area(paprsek_scene DIRS scene
  PUBLIC paprsek_geometry paprsek_texture PRIVATE nlohmann_json::nlohmann_json)
# core: the frame entry point with the reference tracer (core/) and the fast
# tracer (fast/), which dispatch to each other's per-frame scene forms.
paprsek_render_area(paprsek_core DIRS core fast
  PUBLIC paprsek_scene paprsek_accel TBB::tbb Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)

add_library(paprsek_render INTERFACE)
target_link_libraries(paprsek_render INTERFACE paprsek_core)

add_executable(paprsek-render apps/render_main.cpp)
target_link_libraries(paprsek-render PRIVATE paprsek_render CLI11::CLI11)

# Generates the shipped bitmap textures in scenes/textures/ from code.
add_executable(paprsek-texgen apps/texgen_main.cpp)
target_link_libraries(paprsek-texgen PRIVATE paprsek_texture CLI11::CLI11)
# No fused multiply-add contraction, so baked procedural textures come out
# bit-identical whichever compiler and CPU built them.
set_source_files_properties(render/texture/procedural.cpp apps/texgen_main.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

