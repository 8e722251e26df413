# The adaptive grid as data (common to the renderer, the probe and the
# client): frame model, cell geometry, validation, the reconstruction rule,
# the compact wire form and the textures' bitmaps.
find_package(zstd REQUIRED CONFIG)
find_package(Threads REQUIRED)
add_library(paprsek_grid STATIC
  canonical_order.cpp
  cell_geometry.cpp
  checker.cpp
  grid_codec.cpp
  parallel_pair.cpp
  reconstruct.cpp
  texture_bitmap.cpp
  traced_prediction.cpp
  validate.cpp
  zstd_frame.cpp)
# No fused multiply-add contraction: the rule evaluates exactly the
# operations written, as the renderer's own fill of the same cells does
# (server/CMakeLists.txt), so the two give the same bytes.
set_source_files_properties(reconstruct.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(paprsek_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(paprsek_grid PUBLIC paprsek_options Threads::Threads PRIVATE zstd::libzstd_shared)
