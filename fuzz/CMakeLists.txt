# libFuzzer targets: every fuzz/*.cpp is its own executable fuzz_<name> (LLVMFuzzerTestOneInput).
# Needs clang. The library is instrumented too (coverage feedback and sanitizers inside it).
# Run: build/fuzz/fuzz/fuzz_<name> -max_total_time=60 fuzz/corpus/<area>/
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MM_BUILD_FUZZ needs clang (e.g. cmake --preset fuzz)")
endif()

set(MM_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
foreach(lib ${MM_LIBRARIES})
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer)
endforeach()

file(GLOB MM_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${MM_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(fuzz_${name} ${src})
  target_compile_options(fuzz_${name} PRIVATE ${MM_FUZZ_FLAGS})
  target_link_options(fuzz_${name} PRIVATE ${MM_FUZZ_FLAGS})
  target_link_libraries(fuzz_${name} PRIVATE mm_app)
endforeach()
