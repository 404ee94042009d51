find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(fb76_tests
  framebuffer/band_layout_test.cpp
  framebuffer/memory_image_test.cpp
  framebuffer/memory_test.cpp
  framebuffer/picture_export_test.cpp
  framebuffer/word_test.cpp
  renderer/accuracy_test.cpp
  renderer/coverage_test.cpp
  support/reference_tracer.cpp)
target_include_directories(fb76_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fb76_tests PRIVATE fb76_emu fb76_warnings GTest::gtest_main PkgConfig::OIIO)
target_compile_definitions(fb76_tests PRIVATE FB76_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fb76_tests DISCOVERY_TIMEOUT 60)
