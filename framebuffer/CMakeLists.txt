# framebuffer: the 256 KiB memory of 16-bit words, word formats, band layout, dumps, the
# reading and writing of picture files (PNG with libpng; the others with OpenImageIO, through a
# module loaded when first needed: framebuffer/image_library.hpp), and the outputs of a run,
# written all or none.
add_library(fb76_framebuffer
  band_layout.cpp
  file_identity.cpp
  film.cpp
  image_library.cpp
  input_file.cpp
  interruption.cpp
  memory.cpp
  memory_image.cpp
  output_file.cpp
  output_set.cpp
  picture_export.cpp
  picture_import.cpp
  png_file.cpp
  rgb_image.cpp)
target_include_directories(fb76_framebuffer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_framebuffer PRIVATE fb76_warnings PNG::PNG ${CMAKE_DL_LIBS})

# The module that holds every use of OpenImageIO, loaded with dlopen: beside the fb76 program
# (build/PRESET/emu), and found there or where the build put it (FB76_IMAGE_MODULE).
add_library(fb76_oiio MODULE oiio_image_library.cpp)
target_include_directories(fb76_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fb76_oiio PRIVATE fb76_warnings PkgConfig::OIIO)
set_target_properties(fb76_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/emu
                      CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(fb76_framebuffer PRIVATE FB76_IMAGE_MODULE="$<TARGET_FILE:fb76_oiio>")
# Whatever links the frame buffer can read and write pictures: the module is built with it.
add_dependencies(fb76_framebuffer fb76_oiio)
