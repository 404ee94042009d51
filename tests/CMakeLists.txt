find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(fb76_tests
  framebuffer/word_test.cpp)
target_link_libraries(fb76_tests PRIVATE fb76_emu fb76_warnings GTest::gtest_main)
target_compile_definitions(fb76_tests PRIVATE FB76_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fb76_tests DISCOVERY_TIMEOUT 60)
