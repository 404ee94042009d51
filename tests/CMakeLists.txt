find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(fb76_tests
  emu/address_map_test.cpp
  emu/band_scheduler_test.cpp
  emu/clock_test.cpp
  emu/commands/arithmetic_commands_test.cpp
  emu/commands/cli_messages_test.cpp
  emu/commands/cli_outputs_test.cpp
  emu/commands/cli_test.cpp
  emu/commands/console_commands_test.cpp
  emu/commands/depth_study_test.cpp
  emu/commands/fidelity_test.cpp
  emu/commands/picture_strip_test.cpp
  emu/commands/render_memory_test.cpp
  emu/console_numbers_test.cpp
  emu/console_test.cpp
  emu/dump_description_test.cpp
  emu/frame_buffer_device_test.cpp
  emu/host_memory_test.cpp
  emu/scene_inputs_test.cpp
  emu/stop_description_test.cpp
  emu/unibus_test.cpp
  emu/viewer/live_render_test.cpp
  emu/viewer/memory_rows_test.cpp
  emu/viewer/pixel_inspector_test.cpp
  emu/viewer/plane_statistics_test.cpp
  emu/viewer/reference_comparison_test.cpp
  emu/viewer/view_mapping_test.cpp
  emu/viewer/viewport_test.cpp
  framebuffer/band_layout_test.cpp
  framebuffer/input_file_test.cpp
  framebuffer/memory_image_test.cpp
  framebuffer/output_set_test.cpp
  framebuffer/picture_export_test.cpp
  framebuffer/png_file_test.cpp
  framebuffer/picture_import_test.cpp
  framebuffer/word_test.cpp
  renderer/accuracy_test.cpp
  renderer/anamorph_test.cpp
  renderer/arithmetic_modes_test.cpp
  renderer/bezier_patch_test.cpp
  renderer/coverage_test.cpp
  renderer/direct_scan_test.cpp
  renderer/fixed_point_test.cpp
  renderer/fp11_float_test.cpp
  renderer/huge_pages_test.cpp
  renderer/hostile_geometry_test.cpp
  renderer/fragment_test.cpp
  renderer/lighting_test.cpp
  renderer/net_projection_test.cpp
  renderer/piece_shape_test.cpp
  renderer/newell_format_test.cpp
  renderer/newton_lanes_test.cpp
  renderer/texture_columns_test.cpp
  renderer/texture_reconstruction_test.cpp
  renderer/texture_rows_test.cpp
  renderer/orbit_pose_test.cpp
  renderer/patch_frames_test.cpp
  renderer/scene_reader_test.cpp
  renderer/scene_tree_test.cpp
  renderer/shading_in_test.cpp
  renderer/subdivision_parts_test.cpp
  renderer/subdivision_test.cpp
  renderer/texture_aliasing_test.cpp
  renderer/texture_filter_test.cpp
  renderer/texture_sources_test.cpp
  renderer/textured_teapot_test.cpp
  renderer/toml_file_test.cpp
  renderer/world_frame_test.cpp
  # The fuzz targets' findings, replayed through the targets themselves (docs/robustness.md).
  fuzz/fuzz_regressions_test.cpp
  fuzz/fuzz_files.cpp
  fuzz/dump_fuzzer.cpp
  fuzz/patches_fuzzer.cpp
  fuzz/render_fuzzer.cpp
  fuzz/scene_fuzzer.cpp)
target_include_directories(fb76_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fb76_tests PRIVATE fb76_commands fb76_view fb76_warnings GTest::gtest_main PkgConfig::FFTW3 PNG::PNG)
target_compile_definitions(fb76_tests PRIVATE
  FB76_FUZZ_REPLAY
  FB76_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FB76_BINARY="$<TARGET_FILE:fb76>")
add_dependencies(fb76_tests fb76)
# A test that cannot run here says why and is counted as skipped, not passed.
gtest_discover_tests(fb76_tests DISCOVERY_TIMEOUT 60 PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# The tests whose code runs on more than one thread (the render thread under the viewer's run
# control, the orbit's render thread, the memory read while written, the patches subdivided in parallel). They carry the label `threads`: the ThreadSanitizer
# leg builds and runs only these and the viewer's window tests (./fb76.sh test tsan), since a
# data race can only show where threads run.
add_executable(fb76_thread_tests
  emu/parallel_render_test.cpp
  emu/run_control_test.cpp
  emu/viewer/orbit_render_test.cpp
  framebuffer/memory_test.cpp
  renderer/fragment_list_test.cpp
  renderer/helper_threads_test.cpp
  renderer/ordered_work_test.cpp)
target_include_directories(fb76_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fb76_thread_tests PRIVATE fb76_emu fb76_view fb76_warnings GTest::gtest_main)
target_compile_definitions(fb76_thread_tests PRIVATE FB76_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fb76_thread_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threads
                     SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# Benchmarks: built with the tests, run by hand (docs/benchmarks.md), never timed in a test.
find_package(benchmark REQUIRED)
add_executable(fb76_bench benchmarks/render_benchmark.cpp)
target_link_libraries(fb76_bench PRIVATE fb76_emu fb76_warnings benchmark::benchmark)
target_compile_definitions(fb76_bench PRIVATE FB76_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The viewer's tests in a real window: each runs on an X server of its own (Xvfb + Mesa
# llvmpipe, tests/support/with_xvfb.sh), side by side with the other tests. In CI they must run:
# a missing Xvfb fails the configuration there.
if(FB76_VIEWER)
  add_executable(fb76_viewer_tests emu/viewer/viewer_window_test.cpp emu/viewer/orbit_window_test.cpp
                                  support/reference_tracer.cpp)
  target_include_directories(fb76_viewer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fb76_viewer_tests PRIVATE fb76_view fb76_warnings GTest::gtest_main)
  target_compile_definitions(fb76_viewer_tests PRIVATE
    FB76_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FB76_BINARY="$<TARGET_FILE:fb76>")
  add_dependencies(fb76_viewer_tests fb76)
  find_program(XVFB Xvfb)
  if(XVFB)
    set_property(TARGET fb76_viewer_tests PROPERTY CROSSCOMPILING_EMULATOR
                 ${CMAKE_CURRENT_SOURCE_DIR}/support/with_xvfb.sh)
  elseif("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "Xvfb is missing: in CI the viewer tests must run (install xvfb)")
  endif()
  # Leak checking is off in these tests' processes: on a fresh Debian 12 the window's process
  # ends with blocks that the X11/GL stack leaves at exit, allocated in code that has been
  # unloaded by then (Mesa's driver is dlclosed), so LeakSanitizer cannot name the library that
  # made them and tests/lsan.supp cannot match them (the slow unwinder, which would show the
  # whole stack, deadlocks with Mesa's threads). The rest of the suite keeps leak checking;
  # AddressSanitizer's other checks stay on here.
  gtest_discover_tests(fb76_viewer_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 120 LABELS threads
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
