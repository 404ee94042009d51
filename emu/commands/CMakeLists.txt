# The fb76 program: one file per command, and main.cpp that gathers them.
# The independent double-precision reference of the tests, for `fb76 accuracy` too.
add_library(fb76_reference STATIC ${PROJECT_SOURCE_DIR}/tests/support/reference_tracer.cpp)
target_include_directories(fb76_reference PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fb76_reference PUBLIC fb76_renderer PRIVATE fb76_warnings)

add_library(fb76_commands
  accuracy_command.cpp
  arithmetic_accuracy.cpp
  camera_orbit.cpp
  city_scene.cpp
  console_commands.cpp
  depth_study.cpp
  depth_study_command.cpp
  fidelity_command.cpp
  fidelity_report.cpp
  figures_command.cpp
  generate_command.cpp
  hierarchy_study_command.cpp
  line_fit.cpp
  patch_file_text.cpp
  picture_strip.cpp
  plot.cpp
  render_command.cpp
  render_outputs.cpp
  time_ratio.cpp)
target_link_libraries(fb76_commands
  PUBLIC fb76_emu fb76_reference CLI11::CLI11
  PRIVATE fb76_warnings)

add_executable(fb76 main.cpp)
# Where the README and the set-up script say it is: build/PRESET/emu/fb76.
set_target_properties(fb76 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/emu)
target_link_libraries(fb76 PRIVATE fb76_commands fb76_warnings)
if(FB76_VIEWER)
  target_sources(fb76 PRIVATE view_command.cpp)
  target_link_libraries(fb76 PRIVATE fb76_viewer)
  target_compile_definitions(fb76 PRIVATE FB76_HAVE_VIEWER)
endif()
