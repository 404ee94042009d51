# fb76: an emulator of the 1976 Blinn & Newell frame-buffer pipeline.
cmake_minimum_required(VERSION 3.25)
project(fb76 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FB76_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(FB76_BUILD_TESTS "Build the test suite and benchmarks" ON)
option(FB76_VIEWER "Build the live viewer window (GLFW, OpenGL, Dear ImGui)" ON)
option(FB76_FUZZ "Build the libFuzzer targets of the readers (clang; on in the asan preset)" OFF)

# Warnings live on one interface target that every fb76 target links.
add_library(fb76_warnings INTERFACE)
target_compile_options(fb76_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # GCC 12 reports false overlaps in std::string concatenation at -O2 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${FB76_WERROR}>:-Werror>)

find_package(PkgConfig REQUIRED)
# Debian 12's OpenImageIO CMake config names /usr/include/opencv4 on its target, which breaks
# the generate step without libopencv-dev; its pkg-config file does not (docs/dependencies.md).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(glm REQUIRED)
find_package(PNG 1.6 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(framebuffer)
add_subdirectory(renderer)
add_subdirectory(emu)

if(FB76_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FB76_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
