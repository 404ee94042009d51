# framebuffer: the 256 KiB memory of 16-bit words, word formats, band layout, dumps, the
# reading and writing of picture files (OpenImageIO), and the outputs of a run, written all or none.
add_library(fb76_framebuffer
  band_layout.cpp
  file_identity.cpp
  film.cpp
  input_file.cpp
  interruption.cpp
  memory.cpp
  memory_image.cpp
  output_file.cpp
  output_set.cpp
  picture_export.cpp
  picture_import.cpp)
target_include_directories(fb76_framebuffer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_framebuffer PRIVATE fb76_warnings PkgConfig::OIIO)
