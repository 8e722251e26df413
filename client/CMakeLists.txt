# paprsek-client: the OpenGL thin client. It links the protocol library
# (common/) and its own code only, never the server's.
include(ClientDependencies)

# Network thread, guarded JPEG and grid decoding, input: no window or GL needed, so
# the unit tests link it alone.
add_library(paprsek_client_core STATIC
  decode/grid_decoder.cpp
  decode/jpeg_band_decoder.cpp
  decode/jpeg_decoder.cpp
  decode/jpeg_restart_layout.cpp
  decode/worker_threads.cpp
  input/camera_controller.cpp
  input/input_script.cpp
  input/key_map.cpp
  net/message_stream.cpp
  net/outgoing_state.cpp
  net/recording.cpp
  net/server_link.cpp
  net/tcp_socket.cpp
  view/grid_draw_list.cpp
  view/traced_layer.cpp)
target_include_directories(paprsek_client_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_client_core
  PUBLIC paprsek_common paprsek_grid glm::glm Threads::Threads
  PRIVATE paprsek_tcp paprsek_jpeg libjpeg-turbo::turbojpeg PkgConfig::GLFW3)

# Drawing: the window, the frame views (JPEG, and the grid reconstructed on
# the GPU), the HUD and panels (OpenGL 3.3 core through libepoxy, Dear
# ImGui). The tests draw with it in a window of their own.
add_library(paprsek_client_view STATIC
  app/window.cpp
  view/frame_view.cpp
  view/gl_program.cpp
  view/grid_cell_pass.cpp
  view/grid_frame_view.cpp
  view/grid_outline_pass.cpp
  view/grid_shaders.cpp
  view/grid_textures.cpp
  view/hud.cpp
  view/jpeg_frame_view.cpp
  view/offscreen_target.cpp
  view/overlays.cpp
  view/screenshot.cpp
  view/settings_panel.cpp
  view/texture_stream.cpp)
target_link_libraries(paprsek_client_view
  PUBLIC paprsek_client_core PkgConfig::EPOXY PkgConfig::IMGUI
  PRIVATE PkgConfig::GLFW3 OpenGL::OpenGL PNG::PNG)

# The window's logic that needs no window: settings model, metrics, the
# script runner (unit-tested alone).
add_library(paprsek_client_logic STATIC
  app/frame_metrics.cpp
  app/script_runner.cpp
  app/settings_model.cpp)
target_include_directories(paprsek_client_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_client_logic PUBLIC paprsek_client_core)

add_executable(paprsek-client
  app/client_app.cpp
  app/client_app_input.cpp
  app/options.cpp
  app/replay.cpp
  app/stop_signal.cpp
  main.cpp)
target_link_libraries(paprsek-client PRIVATE paprsek_client_logic paprsek_client_view
  PkgConfig::GLFW3 OpenGL::OpenGL CLI11::CLI11)
# As the server's programs (server/CMakeLists.txt): a false -Wnull-dereference
# of g++ 12 inside CLI11.
set_property(SOURCE app/options.cpp APPEND PROPERTY COMPILE_OPTIONS -Wno-null-dereference)
