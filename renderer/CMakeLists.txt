# renderer: patches, camera, scenes, Catmull subdivision, texture sources and filters, shading,
# through framebuffer/. OpenImageIO only for its TextureSystem (the modern reference filters);
# FFTW3 for Fourier synthesis of patterns.
add_library(fb76_renderer
  anamorph.cpp
  band_renderer.cpp
  bezier_patch.cpp
  camera.cpp
  environment.cpp
  newell_format.cpp
  oiio_texture_filter.cpp
  render_stats.cpp
  scene_reader.cpp
  screen_scene.cpp
  subdivision.cpp
  surface_texture.cpp
  texture.cpp
  texture_filter.cpp
  texture_footprint.cpp
  texture_sources.cpp
  toml_file.cpp)
target_include_directories(fb76_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_renderer
  PUBLIC fb76_framebuffer glm::glm
  PRIVATE fb76_warnings tomlplusplus::tomlplusplus PkgConfig::OIIO PkgConfig::FFTW3)
