# The house plan as a test: every file under src/<package>/ may include only
# its own package and the packages below it (docs/architecture.md):
#
#   core ← io, spatial ← design ← document ← solvers ← analysis ← fabrication ← operations ← report ← ui
#
# io and spatial stand side by side and do not include each other. Plugins
# see the solvers and what is below them. Run: cmake -DSOURCE_DIR=<repo> -P check_layering.cmake
set(levels core=0 io=1 spatial=1 design=2 document=3 solvers=4 analysis=5 fabrication=6 operations=7 report=8 ui=9)
foreach(entry IN LISTS levels)
  string(REPLACE "=" ";" kv "${entry}")
  list(GET kv 0 name)
  list(GET kv 1 level)
  set(level_${name} ${level})
  list(APPEND packages ${name})
endforeach()

set(violations "")
file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/src/*.h" "${SOURCE_DIR}/src/*.cpp"
     "${SOURCE_DIR}/plugins/*.h" "${SOURCE_DIR}/plugins/*.cpp")
foreach(file IN LISTS files)
  if(file MATCHES "^src/([a-z_]+)/")
    set(own ${CMAKE_MATCH_1})
    if(NOT DEFINED level_${own})
      string(APPEND violations "\n  ${file}: src/${own} is not a package of the plan")
      continue()
    endif()
    set(limit ${level_${own}})
  else()
    set(own plugins)
    set(limit ${level_solvers})
  endif()
  file(STRINGS "${SOURCE_DIR}/${file}" includes REGEX "^#include \"[a-z_]+/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" pkg "${line}")
    if(NOT DEFINED level_${pkg})
      continue()  # a header of a library, e.g. "OpenMesh/…"; those are <…> here
    endif()
    if(pkg STREQUAL own)
      continue()
    endif()
    if(level_${pkg} GREATER limit OR (level_${pkg} EQUAL limit AND NOT own STREQUAL "plugins"))
      string(APPEND violations "\n  ${file} (${own}) includes ${pkg}: ${line}")
    endif()
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "includes against the package order (docs/architecture.md):${violations}")
endif()
list(LENGTH files count)
message(STATUS "package order holds in ${count} files")
