# The adaptive grid as data (common to the renderer, the probe and the
# client): frame model, cell geometry, validation, the reconstruction rule,
# the compact wire form and the textures' bitmaps.
find_package(zstd REQUIRED CONFIG)
add_library(paprsek_grid STATIC
  canonical_order.cpp
  cell_geometry.cpp
  grid_codec.cpp
  reconstruct.cpp
  texture_bitmap.cpp
  traced_prediction.cpp
  validate.cpp
  zstd_frame.cpp)
target_include_directories(paprsek_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(paprsek_grid PUBLIC paprsek_options PRIVATE zstd::libzstd_shared)
