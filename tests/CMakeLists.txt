find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (golden images, temporary dirs, running the CLI).
file(GLOB MM_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(mm_test_support STATIC ${MM_TEST_SUPPORT_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/golden.h)
set_target_properties(mm_test_support PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(mm_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mm_test_support PUBLIC mm_cli GTest::gtest)
target_compile_definitions(mm_test_support PUBLIC
  MM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  MM_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  MM_BINARY_DIR="${CMAKE_BINARY_DIR}"
  MM_BINARY="$<TARGET_FILE:multimat>")
# Test code is not what the tests measure: the library is built at -O3, the tests at a lighter
# level that compiles in about two thirds of the time.
set(MM_TEST_OPT_FLAGS "-O1" CACHE STRING "optimisation flags of the test sources in Release builds")
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(mm_test_support PUBLIC ${MM_TEST_OPT_FLAGS})
endif()
if(MM_PCH)
  # One precompiled header for every test executable (same flags as the support library).
  target_precompile_headers(mm_test_support PRIVATE ${MM_PCH_STD_HEADERS} <gtest/gtest.h>)
endif()

# MM_TEST_SHARDS = 0: one ctest test per gtest test (gtest_discover_tests). N > 0: each executable
# runs as N ctest tests (gtest sharding), each running the tests that MM_TEST_FILTER selects.
set(MM_TEST_SHARDS 0 CACHE STRING "ctest tests per test executable (0: one per gtest test)")
set(MM_TEST_FILTER "*" CACHE STRING "gtest filter of the sharded test runs")

# One test executable per folder under tests/ (tests/<area>/*.cpp -> test_<area>).
file(GLOB MM_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${MM_TEST_DIRS})
  get_filename_component(area ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR area STREQUAL "support" OR area STREQUAL "golden_data" OR
     area STREQUAL "standalone")
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(test_${area} ${sources})
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${area} PRIVATE mm_test_support GTest::gtest_main)
  if(MM_PCH)
    target_precompile_headers(test_${area} REUSE_FROM mm_test_support)
  endif()
  add_dependencies(test_${area} multimat)
  if(MM_TEST_SHARDS GREATER 0)
    # A few processes per executable instead of one per test: under the sanitizers, starting a
    # process costs about a quarter of a second, which over two thousand tests is minutes.
    math(EXPR last_shard "${MM_TEST_SHARDS} - 1")
    foreach(shard RANGE ${last_shard})
      add_test(NAME test_${area}/shard_${shard}
               COMMAND test_${area} "--gtest_filter=${MM_TEST_FILTER}"
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(test_${area}/shard_${shard} PROPERTIES LABELS ${area}
        ENVIRONMENT "GTEST_TOTAL_SHARDS=${MM_TEST_SHARDS};GTEST_SHARD_INDEX=${shard}")
    endforeach()
  else()
    gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area}
                         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endif()
endforeach()

# A program that links the library alone (mm_app, no command line) and renders a corpus file.
add_executable(render_package standalone/render_package.cpp)
target_link_libraries(render_package PRIVATE mm_app)
add_test(NAME standalone/render_package
         COMMAND render_package
                 ${CMAKE_SOURCE_DIR}/../shared/corpus/sbs/RedpathN__SDTemplate/Templates/CustomDefault.sbs
                 ${CMAKE_BINARY_DIR}/standalone_out 32
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(standalone/render_package PROPERTIES LABELS standalone
                     PASS_REGULAR_EXPRESSION "PBR_Graph_output_[0-9]+\\.png")
