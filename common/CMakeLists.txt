# The wire protocol shared by the server and the client: header, message
# types and caps, bounds-checked codec, settings and camera wire forms, and
# the token authentication helper. Free of Asio and of the renderer.
add_library(paprsek_common STATIC
  protocol/asset_assembler.cpp
  auth/hmac.cpp
  protocol/camera.cpp
  protocol/client_codec.cpp
  protocol/error.cpp
  protocol/header.cpp
  protocol/jpeg_baseline.cpp
  protocol/message_type.cpp
  protocol/server_codec.cpp
  protocol/settings.cpp
  protocol/settings_table.cpp
  protocol/stats.cpp
  protocol/value.cpp
  protocol/wire_reader.cpp
  protocol/wire_writer.cpp)
target_include_directories(paprsek_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_common PUBLIC paprsek_options PRIVATE OpenSSL::Crypto)

# Connecting a TCP client socket within a deadline (POSIX), for the probe
# and the client.
add_library(paprsek_tcp STATIC net/tcp_connect.cpp)
target_include_directories(paprsek_tcp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_tcp PUBLIC paprsek_options)

# libjpeg's error handling for C++ callers (the server's encoder, the
# client's decoder).
add_library(paprsek_jpeg STATIC jpeg/jpeg_error.cpp)
target_include_directories(paprsek_jpeg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paprsek_jpeg PUBLIC paprsek_options libjpeg-turbo::jpeg)

add_subdirectory(grid)
