# The renderer, one static library per area of server/render/, each linking
# only what it uses.
function(paprsek_render_area name dir)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/${dir}/*.cpp)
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

paprsek_render_area(paprsek_math math)
paprsek_render_area(paprsek_texture texture
  PUBLIC paprsek_math PRIVATE PNG::PNG libjpeg-turbo::turbojpeg)
paprsek_render_area(paprsek_geometry geometry
  PUBLIC paprsek_math Boost::headers PRIVATE tinyobjloader::tinyobjloader)
paprsek_render_area(paprsek_scene scene
  PUBLIC paprsek_geometry paprsek_texture PRIVATE nlohmann_json::nlohmann_json)
paprsek_render_area(paprsek_core core
  PUBLIC paprsek_scene TBB::tbb Threads::Threads PRIVATE nlohmann_json::nlohmann_json)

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
