# renderer: patches, camera, scenes, Catmull subdivision, texture sources and filters, shading,
# through framebuffer/ (whose image library gives OpenImageIO's TextureSystem, the modern
# reference filters); FFTW3 for Fourier synthesis of patterns.
add_library(fb76_renderer
  anamorph.cpp
  arithmetic.cpp
  lane_builds.cpp
  band_renderer.cpp
  fragment_list.cpp
  huge_pages.cpp
  fragment_shader.cpp
  helper_threads.cpp
  bezier_patch.cpp
  camera.cpp
  depth_range.cpp
  environment.cpp
  fixed_point.cpp
  fp11_float.cpp
  net_projection.cpp
  newell_format.cpp
  newton_lanes.cpp
  oiio_texture_filter.cpp
  orbit_pose.cpp
  patch_frames.cpp
  piece_shape.cpp
  render_stats.cpp
  scene_reader.cpp
  scene_descent.cpp
  scene_tree.cpp
  screen_scene.cpp
  shading_in.cpp
  subdivision.cpp
  subdivision_in.cpp
  subdivision_end.cpp
  surface_texture.cpp
  texture.cpp
  texture_filter.cpp
  texture_columns.cpp
  texture_footprint.cpp
  texture_reconstruction.cpp
  texture_rows.cpp
  texture_sources.cpp
  toml_file.cpp
  working_set.cpp
  world_frame.cpp)
target_include_directories(fb76_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_renderer
  PUBLIC fb76_framebuffer glm::glm
  PRIVATE fb76_warnings tomlplusplus::tomlplusplus PkgConfig::FFTW3)

# The SIMD lanes (renderer/net_projection.hpp, renderer/piece_shape.hpp, renderer/newton_lanes.hpp,
# renderer/texture_rows.hpp, renderer/texture_columns.hpp, renderer/texture_reconstruction.hpp,
# renderer/patch_frames.hpp):
# two to a vector in the library itself, and on x86-64 four to a vector in a build of their own
# with AVX2 (and no FMA, which would round differently), and Newton's and the texture rows' and
# columns' eight to a vector in one with AVX-512 (whose own fused multiply-adds -ffp-contract=off
# keeps out; GCC 12 splits some 512-bit work in halves unless told to prefer that width), which
# the library chooses when the processor has them (renderer/lane_builds.hpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_library(fb76_lanes_4 OBJECT net_projection.cpp newton_lanes.cpp patch_frames.cpp piece_shape.cpp texture_columns.cpp texture_reconstruction.cpp texture_rows.cpp)
  target_compile_definitions(fb76_lanes_4 PRIVATE FB76_LANE_WIDTH=4)
  target_compile_options(fb76_lanes_4 PRIVATE -mavx2 -mno-fma)
  target_include_directories(fb76_lanes_4 PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fb76_lanes_4 PRIVATE fb76_warnings)
  target_sources(fb76_renderer PRIVATE $<TARGET_OBJECTS:fb76_lanes_4>)
  target_compile_definitions(fb76_renderer PRIVATE FB76_HAVE_AVX2_LANES)
  add_library(fb76_lanes_8 OBJECT newton_lanes.cpp texture_columns.cpp texture_rows.cpp)
  target_compile_definitions(fb76_lanes_8 PRIVATE FB76_LANE_WIDTH=8)
  target_compile_options(fb76_lanes_8 PRIVATE -mavx512f -mavx512dq -ffp-contract=off -mprefer-vector-width=512)
  target_include_directories(fb76_lanes_8 PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fb76_lanes_8 PRIVATE fb76_warnings)
  target_sources(fb76_renderer PRIVATE $<TARGET_OBJECTS:fb76_lanes_8>)
  target_compile_definitions(fb76_renderer PRIVATE FB76_HAVE_AVX512_LANES)
endif()

# The arithmetic core once more per arithmetic mode (renderer/real.hpp, docs/accuracy.md): only
# the subdivision and its entry point, each in the mode's own namespace, so that the modes add
# two small files' compilation each to the build.
foreach(mode IN ITEMS 1 2 3 4 5)  # float, fp11, fp11-chop, fixed, fixed-trunc: renderer/arith/mode_real.hpp
  add_library(fb76_arith_${mode} OBJECT subdivision.cpp arith/mode_entry.cpp)
  target_compile_definitions(fb76_arith_${mode} PRIVATE FB76_ARITH=${mode})
  target_include_directories(fb76_arith_${mode} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fb76_arith_${mode} PRIVATE glm::glm)
  if(mode EQUAL 1)
    # In host float every double constant and int of the core narrows to float: that is the
    # mode, so -Wconversion (of fb76_warnings) would flag the whole file.
    target_compile_options(fb76_arith_${mode} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                           $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> $<$<BOOL:${FB76_WERROR}>:-Werror>)
  else()
    target_link_libraries(fb76_arith_${mode} PRIVATE fb76_warnings)
  endif()
  target_sources(fb76_renderer PRIVATE $<TARGET_OBJECTS:fb76_arith_${mode}>)
endforeach()

