# The viewer: how views map the memory to pictures, the values behind them, their statistics,
# the comparison with a reference picture, the pixel inspector, the value labels, the memory
# window's rows, the placement of the picture in the window and the live render with its
# reload (no window library: the tests use them), and the live window itself with its panel
# and memory window (GLFW, OpenGL 2.1, Dear ImGui), optional.
add_library(fb76_view
  input_watch.cpp
  live_render.cpp
  memory_rows.cpp
  orbit_render.cpp
  orbit_session.cpp
  picture_rate.cpp
  pixel_inspector.cpp
  plane_statistics.cpp
  reference_comparison.cpp
  value_label.cpp
  view_mapping.cpp
  view_values.cpp
  viewport.cpp)
target_link_libraries(fb76_view PUBLIC fb76_emu PRIVATE fb76_warnings)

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

  add_library(fb76_viewer machine_panel.cpp memory_window.cpp viewer_window.cpp)
  target_link_libraries(fb76_viewer
    PUBLIC fb76_view
    PRIVATE fb76_warnings fb76_imgui_backends)
endif()
