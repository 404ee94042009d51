# emu: the machine that runs a job (band scheduler) and the fb76 command-line program.
add_library(fb76_emu
  band_scheduler.cpp
  render_command.cpp)
target_include_directories(fb76_emu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_emu
  PUBLIC fb76_renderer fb76_framebuffer CLI11::CLI11
  PRIVATE fb76_warnings)

add_executable(fb76 main.cpp)
target_link_libraries(fb76 PRIVATE fb76_emu fb76_warnings)
