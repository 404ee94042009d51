# renderer: patches, camera, scenes, Catmull subdivision and shading, through framebuffer/.
add_library(fb76_renderer
  band_renderer.cpp
  bezier_patch.cpp
  camera.cpp
  newell_format.cpp
  render_stats.cpp
  scene_reader.cpp
  screen_scene.cpp
  subdivision.cpp)
target_include_directories(fb76_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_renderer
  PUBLIC fb76_framebuffer glm::glm
  PRIVATE fb76_warnings tomlplusplus::tomlplusplus)
