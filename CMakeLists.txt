cmake_minimum_required(VERSION 3.25)
project(multimat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MM_BUILD_TESTS "Build the unit tests" ON)
option(MM_BUILD_BENCH "Build the benchmarks" ON)
option(MM_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(MM_CCACHE "Compile through ccache when it is installed" ON)
# Every translation unit parses the same standard (and, in tests, GoogleTest) headers: about a
# second each of a cold build's compile time.
option(MM_PCH "Precompile the standard and GoogleTest headers" ON)

# Several build trees (release, asan, per-developer) compile the same sources: ccache shares them.
if(MM_CCACHE)
  find_program(MM_CCACHE_PROGRAM ccache)
  if(MM_CCACHE_PROGRAM AND MM_PCH)
    # ccache caches compiles that use a precompiled header only with these sloppiness settings.
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
        CCACHE_SLOPPINESS=pch_defines,time_macros ${MM_CCACHE_PROGRAM})
  elseif(MM_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${MM_CCACHE_PROGRAM}")
  endif()
endif()

if(MM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Aggregates with default member initializers are initialised partially on purpose.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3 -march=x86-64-v2)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
# Graph pictures, Text and SVG nodes: Cairo (PNG and SVG surfaces) with FreeType fonts.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-svg cairo-png freetype2)
# The OpenAI-compatible client and server: Debian's compiled cpp-httplib (its pkg-config flags
# give the OpenSSL/zlib/Brotli macros the library was built with; every user must see them).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# Derivative-free parameter optimization (BOBYQA): Debian's NLopt.
find_package(NLopt REQUIRED)

# Catalog YAML embedded into the library.
file(GLOB_RECURSE MM_CATALOG_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/catalog/*.yaml)
set(MM_CATALOG_CPP ${CMAKE_BINARY_DIR}/generated/catalog_data.cpp)
add_custom_command(
  OUTPUT ${MM_CATALOG_CPP}
  COMMAND ${CMAKE_COMMAND} -DCATALOG_DIR=${CMAKE_SOURCE_DIR}/catalog -DOUTPUT=${MM_CATALOG_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_catalog.cmake
  DEPENDS ${MM_CATALOG_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_catalog.cmake
  COMMENT "Embedding the node catalog")

# The standard headers most library sources include (docs/architecture.md, "Build").
set(MM_PCH_STD_HEADERS <algorithm> <cmath> <cstdint> <cstdio> <cstring> <filesystem> <functional>
    <map> <memory> <optional> <set> <string> <string_view> <variant> <vector>)

# One library per layer, bottom up (docs/architecture.md). Each links only the layers below it,
# and a build-time check refuses any include of a folder it does not link.
include(cmake/mm_layer.cmake)
add_library(mm_core STATIC)
mm_layer(mm_core DIRS core LINK Threads::Threads)
target_compile_definitions(mm_core PUBLIC MM_VERSION="${PROJECT_VERSION}"
                           MM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_library(mm_ir STATIC)
mm_layer(mm_ir DIRS catalog graph DEPS mm_core SOURCES ${MM_CATALOG_CPP}
         LINK yaml-cpp nlohmann_json::nlohmann_json)
if(MM_PCH)
  set_source_files_properties(${MM_CATALOG_CPP} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
add_library(mm_fn STATIC)
mm_layer(mm_fn DIRS fn DEPS mm_ir)
# Image files, safe paths, fonts and SVG rasterising: only core below.
add_library(mm_raster STATIC)
mm_layer(mm_raster DIRS io raster DEPS mm_core
         LINK PNG::PNG ZLIB::ZLIB PkgConfig::OPENEXR PkgConfig::CAIRO pugixml::pugixml)
add_library(mm_engine STATIC)
mm_layer(mm_engine DIRS engine nodes DEPS mm_fn mm_raster)
# The formats, side by side: they meet only through the IR.
add_library(mm_sbs STATIC)
mm_layer(mm_sbs DIRS sbs DEPS mm_fn mm_raster LINK pugixml::pugixml)
add_library(mm_compact STATIC)
mm_layer(mm_compact DIRS compact DEPS mm_fn LINK yaml-cpp)
# The pictures: they know no file format.
add_library(mm_render STATIC)
mm_layer(mm_render DIRS render DEPS mm_engine)
add_library(mm_viz STATIC)
mm_layer(mm_viz DIRS viz DEPS mm_render)
add_library(mm_dataset STATIC)
mm_layer(mm_dataset DIRS dataset DEPS mm_sbs mm_compact mm_engine)
add_library(mm_eval STATIC)
mm_layer(mm_eval DIRS eval DEPS mm_render)
add_library(mm_optimize STATIC)
mm_layer(mm_optimize DIRS optimize DEPS mm_eval LINK NLopt::nlopt)
add_library(mm_synth STATIC)
mm_layer(mm_synth DIRS synth DEPS mm_optimize mm_viz mm_compact)
add_library(mm_models STATIC)
mm_layer(mm_models DIRS models DEPS mm_synth mm_dataset LINK PkgConfig::HTTPLIB)
# Library services of a whole program: open any supported file, render packages, reports.
add_library(mm_app STATIC)
mm_layer(mm_app DIRS app DEPS mm_models mm_dataset mm_sbs mm_viz mm_optimize)

# The command line (argument parsing and printing over the library), and the executable.
add_library(mm_cli STATIC)
mm_layer(mm_cli DIRS cli DEPS mm_app)
add_executable(multimat src/cli/main.cpp)
target_link_libraries(multimat PRIVATE mm_cli)

# The default embedded model (docs/embedded_model.md): trained by the freshly built multimat from
# the repository's graphs, held-out materials excluded; the same inputs give the same bytes.
set(MM_DEFAULT_MODEL ${CMAKE_BINARY_DIR}/models/default_model.json)
set(MM_TRAIN_DIRS examples)
foreach(dir materials data/corpus_prepped)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir})
    list(APPEND MM_TRAIN_DIRS ${dir})
  endif()
endforeach()
set(MM_TRAIN_SPLIT "")
if(EXISTS ${CMAKE_SOURCE_DIR}/materials/split.yaml)
  set(MM_TRAIN_SPLIT --exclude-split materials/split.yaml)
endif()
file(GLOB_RECURSE MM_TRAIN_INPUTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.yaml
     ${CMAKE_SOURCE_DIR}/materials/*.yaml ${CMAKE_SOURCE_DIR}/data/corpus_prepped/*.yaml)
add_custom_command(
  OUTPUT ${MM_DEFAULT_MODEL}
  COMMAND multimat train ${MM_TRAIN_DIRS} ${MM_TRAIN_SPLIT} -o ${MM_DEFAULT_MODEL} --quiet
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  DEPENDS multimat ${MM_TRAIN_INPUTS}
  COMMENT "Training the default embedded model")
add_custom_target(default_model ALL DEPENDS ${MM_DEFAULT_MODEL})
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/models/embedded.cpp PROPERTIES
  COMPILE_DEFINITIONS "MM_DEFAULT_MODEL_PATH=\"${MM_DEFAULT_MODEL}\"")

if(MM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(TARGET test_models)
    add_dependencies(test_models default_model)
  endif()
endif()
if(MM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
