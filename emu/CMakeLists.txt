# emu: the machine. The frame buffer's address map, the Unibus and the frame buffer's device on
# its I/O page, the program's driver of it, the band program, the emulated clock and its cost
# table, the run control, memory dumps' descriptions, the files a scene reads, the console, and
# how the host's allocator keeps what a picture frees.
# The fb76 program's commands and the viewer live in the folders below.
add_library(fb76_emu
  address_map.cpp
  band_scheduler.cpp
  clock.cpp
  console.cpp
  console_numbers.cpp
  cost_table.cpp
  dump_description.cpp
  frame_buffer_device.cpp
  frame_buffer_driver.cpp
  host_memory.cpp
  job_warnings.cpp
  machine.cpp
  run_control.cpp
  scene_inputs.cpp
  stop_description.cpp
  unibus.cpp)
target_include_directories(fb76_emu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_emu
  PUBLIC fb76_renderer fb76_framebuffer
  PRIVATE fb76_warnings tomlplusplus::tomlplusplus)

add_subdirectory(viewer)
add_subdirectory(commands)
