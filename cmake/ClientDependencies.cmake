# What the OpenGL client needs beyond cmake/Dependencies.cmake, all from
# Debian packages (.ci/setup.sh): GLFW, libepoxy, GLM and Dear ImGui 1.86,
# whose libimgui.a already holds the GLFW and OpenGL 3 back ends.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3>=3.3)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui>=1.86)
find_package(glm REQUIRED)
