# One static library per layer of the code base (docs/architecture.md). After
# `add_library(NAME STATIC)`, mm_layer(NAME DIRS folder... [DEPS mm_lib...] [LINK external...]
# [SOURCES extra...]) builds the .cpp files of the src/ folders into NAME, links the libraries
# below it, and checks at build time that the folders include nothing but themselves and the
# folders of those libraries (transitively).
set(MM_LIBRARIES "" CACHE INTERNAL "")

function(mm_layer name)
  cmake_parse_arguments(A "" "" "DIRS;DEPS;LINK;SOURCES" ${ARGN})
  set(srcs ${A_SOURCES})
  set(checked)
  foreach(d ${A_DIRS})
    file(GLOB s CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${d}/*.cpp)
    list(FILTER s EXCLUDE REGEX "/main\\.cpp$")  # executables' entry points
    file(GLOB h CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${d}/*.h)
    list(APPEND srcs ${s})
    list(APPEND checked ${s} ${h})
  endforeach()
  target_sources(${name} PRIVATE ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${A_DEPS} ${A_LINK})
  set(allowed ${A_DIRS})
  foreach(dep ${A_DEPS})
    get_property(dep_dirs GLOBAL PROPERTY MM_DIRS_${dep})
    list(APPEND allowed ${dep_dirs})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_property(GLOBAL PROPERTY MM_DIRS_${name} ${allowed})
  string(REPLACE ";" "," dirs_arg "${A_DIRS}")
  string(REPLACE ";" "," allowed_arg "${allowed}")
  set(stamp ${CMAKE_BINARY_DIR}/layers/${name}.ok)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/src
            -DDIRS=${dirs_arg} -DALLOWED=${allowed_arg} -DSTAMP=${stamp}
            -P ${CMAKE_SOURCE_DIR}/cmake/check_includes.cmake
    DEPENDS ${checked} ${CMAKE_SOURCE_DIR}/cmake/check_includes.cmake
    COMMENT "Checking the include layering of ${name}"
    VERBATIM)
  add_custom_target(${name}_layering DEPENDS ${stamp})
  add_dependencies(${name} ${name}_layering)
  if(MM_PCH)
    target_precompile_headers(${name} PRIVATE ${MM_PCH_STD_HEADERS})
  endif()
  set(MM_LIBRARIES ${MM_LIBRARIES} ${name} CACHE INTERNAL "")
endfunction()
