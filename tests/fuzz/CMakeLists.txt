# libFuzzer targets of fb76's readers (docs/robustness.md): built in the asan preset
# (clang, -fsanitize=fuzzer-no-link,address,undefined on every library) and run by
# `./fb76.sh fuzz SECONDS`. Each target links only the libraries its readers live in.
add_library(fb76_fuzz_files STATIC fuzz_files.cpp)
target_include_directories(fb76_fuzz_files PUBLIC ${PROJECT_SOURCE_DIR})

function(fb76_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fb76_fuzz_files ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

fb76_fuzzer(fb76_fuzz_patches patches_fuzzer.cpp fb76_renderer)
fb76_fuzzer(fb76_fuzz_scene scene_fuzzer.cpp fb76_emu)
fb76_fuzzer(fb76_fuzz_dump dump_fuzzer.cpp fb76_view)
fb76_fuzzer(fb76_fuzz_render render_fuzzer.cpp fb76_renderer)
