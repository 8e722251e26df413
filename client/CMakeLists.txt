# paprsek-client: the OpenGL thin client. It links the protocol library
# (common/) and its own code only, never the server's.
include(ClientDependencies)

# Network thread, guarded JPEG decoding, input: no window or GL needed, so
# the unit tests link it alone.
add_library(paprsek_client_core STATIC
  decode/jpeg_decoder.cpp
  input/camera_controller.cpp
  input/input_script.cpp
  input/key_map.cpp
  net/message_stream.cpp
  net/outgoing_state.cpp
  net/recording.cpp
  net/server_link.cpp
  net/tcp_socket.cpp)
target_include_directories(paprsek_client_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_client_core
  PUBLIC paprsek_common glm::glm Threads::Threads
  PRIVATE libjpeg-turbo::turbojpeg PkgConfig::GLFW3)

# Drawing: the frame views, the HUD and panels (OpenGL 3.3 core through
# libepoxy, Dear ImGui).
add_library(paprsek_client_view STATIC
  view/frame_view.cpp
  view/gl_program.cpp
  view/hud.cpp
  view/jpeg_frame_view.cpp
  view/overlays.cpp
  view/screenshot.cpp
  view/settings_panel.cpp
  view/texture_stream.cpp)
target_link_libraries(paprsek_client_view
  PUBLIC paprsek_client_core PkgConfig::EPOXY PkgConfig::IMGUI
  PRIVATE PNG::PNG)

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
  app/window.cpp
  main.cpp)
target_link_libraries(paprsek-client PRIVATE paprsek_client_logic paprsek_client_view
  PkgConfig::GLFW3 OpenGL::OpenGL CLI11::CLI11)
