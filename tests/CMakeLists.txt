find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(fb76_tests
  emu/band_scheduler_test.cpp
  emu/cli_test.cpp
  framebuffer/band_layout_test.cpp
  framebuffer/memory_image_test.cpp
  framebuffer/memory_test.cpp
  framebuffer/picture_export_test.cpp
  framebuffer/word_test.cpp
  renderer/accuracy_test.cpp
  renderer/bezier_patch_test.cpp
  renderer/coverage_test.cpp
  renderer/newell_format_test.cpp
  renderer/scene_reader_test.cpp
  renderer/subdivision_test.cpp
  support/reference_tracer.cpp)
target_include_directories(fb76_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fb76_tests PRIVATE fb76_emu fb76_warnings GTest::gtest_main PkgConfig::OIIO)
target_compile_definitions(fb76_tests PRIVATE
  FB76_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FB76_BINARY="$<TARGET_FILE:fb76>")
add_dependencies(fb76_tests fb76)
gtest_discover_tests(fb76_tests DISCOVERY_TIMEOUT 60)

# Benchmarks: built with the tests, run by hand (docs/benchmarks.md), never timed in a test.
find_package(benchmark REQUIRED)
add_executable(fb76_bench benchmarks/render_benchmark.cpp)
target_link_libraries(fb76_bench PRIVATE fb76_emu fb76_warnings benchmark::benchmark)
target_compile_definitions(fb76_bench PRIVATE FB76_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
