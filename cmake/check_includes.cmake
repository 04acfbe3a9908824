# The layer check of one library (run at build time by mm_layer): every `#include "dir/..."`
# in the library's folders must name one of its own folders or a folder of a library it links.
# A wrong include fails the build here, naming file, line, header and the folders allowed.
# Inputs: NAME (the library), SOURCE_DIR (src/), DIRS and ALLOWED (lists separated by commas),
# STAMP (written on success).
string(REPLACE "," ";" dirs "${DIRS}")
string(REPLACE "," ";" allowed "${ALLOWED}")
set(errors "")
foreach(dir ${dirs})
  file(GLOB files "${SOURCE_DIR}/${dir}/*.cpp" "${SOURCE_DIR}/${dir}/*.h")
  foreach(f ${files})
    file(STRINGS "${f}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"[^\"]+/[^\"]+\"")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"/]+)/[^\"]*\".*$" "\\1" target "${line}")
      list(FIND allowed "${target}" found)
      if(found EQUAL -1)
        file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
        string(STRIP "${line}" shown)
        string(APPEND errors "  src/${rel}: ${shown}: layer '${target}' is not below ${NAME}\n")
      endif()
    endforeach()
  endforeach()
endforeach()
if(errors)
  string(REPLACE ";" ", " shown_allowed "${allowed}")
  message(FATAL_ERROR "include layering: ${NAME} may include only ${shown_allowed}:\n${errors}")
endif()
file(WRITE "${STAMP}" "ok\n")
