# emu: the machine that runs a job (band scheduler, run control), the fb76 command-line
# program, and the live viewer window (its own target, optional).
add_library(fb76_emu
  band_scheduler.cpp
  dump_description.cpp
  figures_command.cpp
  generate_command.cpp
  pixel_inspector.cpp
  render_command.cpp
  run_control.cpp
  view_mapping.cpp
  viewport.cpp)
target_include_directories(fb76_emu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_emu
  PUBLIC fb76_renderer fb76_framebuffer CLI11::CLI11
  PRIVATE fb76_warnings tomlplusplus::tomlplusplus)

add_executable(fb76 main.cpp)
target_link_libraries(fb76 PRIVATE fb76_emu fb76_warnings)

if(FB76_VIEWER)
  find_package(glfw3 3.3 REQUIRED)
  find_package(OpenGL REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  # Debian's libimgui-dev ships the platform and renderer backends as sources among its examples.
  set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
  if(NOT EXISTS ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp OR NOT EXISTS ${IMGUI_BACKENDS}/imgui_impl_opengl2.cpp)
    message(FATAL_ERROR "Dear ImGui's GLFW and OpenGL2 backends are missing from ${IMGUI_BACKENDS}: "
                        "install libimgui-dev, or configure with -DFB76_VIEWER=OFF")
  endif()
  add_library(fb76_imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl2.cpp)
  target_include_directories(fb76_imgui_backends PUBLIC /usr/include/imgui PRIVATE /usr/include/imgui/backends)
  target_link_libraries(fb76_imgui_backends PUBLIC PkgConfig::IMGUI glfw OpenGL::GL)

  add_library(fb76_viewer
    view_command.cpp
    viewer_window.cpp)
  target_link_libraries(fb76_viewer
    PUBLIC fb76_emu
    PRIVATE fb76_warnings fb76_imgui_backends)
  target_link_libraries(fb76 PRIVATE fb76_viewer)
  target_compile_definitions(fb76 PRIVATE FB76_HAVE_VIEWER)
endif()
