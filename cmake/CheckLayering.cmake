# The layering of the libraries, checked (cmake -DSOURCE_DIR=<repository> -P CheckLayering.cmake):
# every `#include "<library>/..."` of a library, application or test suite names a library that its
# CMakeLists.txt declares (periSlide_add_library / periSlide_add_application /
# periSlide_add_test_suite ... DEPENDS, or target_link_libraries), so that a dependency cannot
# creep in through the shared include path; and doc/layering.md lists each library with exactly
# the project libraries it declares. CMake itself refuses a cycle among the shared libraries, so
# declared dependencies that pass here form the layering as documented.
#
# Fails with one line per offence: file:line, what it includes, what its folder declares.

cmake_minimum_required(VERSION 3.20)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "CheckLayering.cmake: give -DSOURCE_DIR=<the repository>")
endif()

file(GLOB libraryLists RELATIVE ${SOURCE_DIR}/libraries ${SOURCE_DIR}/libraries/*/CMakeLists.txt)
set(libraries "")
foreach(l ${libraryLists})
  get_filename_component(name ${l} DIRECTORY)
  list(APPEND libraries ${name})
endforeach()

# The project libraries a CMakeLists.txt declares for its target(s).
function(declaredLibraries cmakeList outVar)
  file(READ ${cmakeList} text)
  string(REGEX REPLACE "#[^\n]*" "" text "${text}")
  string(REGEX MATCHALL "(periSlide_add_library|periSlide_add_application|periSlide_add_test_suite|periSlide_add_fuzzer|target_link_libraries)\\([^)]*\\)" calls "${text}")
  set(found "")
  foreach(call ${calls})
    string(REGEX REPLACE "^[a-zA-Z_]+\\(" "" args "${call}")
    string(REGEX REPLACE "\\)$" "" args "${args}")
    string(REGEX REPLACE "[ \t\r\n]+" ";" args "${args}")
    list(POP_FRONT args) # the target's own name
    foreach(a ${args})
      if(a IN_LIST libraries)
        list(APPEND found ${a})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES found)
  set(${outVar} "${found}" PARENT_SCOPE)
endfunction()

set(offences "")

# The folders whose sources are checked against their own CMakeLists.txt: every library, every
# application, every test suite (tests/support is a helper library of the suites, which declare
# what its headers include).
file(GLOB_RECURSE applicationLists ${SOURCE_DIR}/applications/*/CMakeLists.txt)
file(GLOB suiteLists ${SOURCE_DIR}/tests/*/CMakeLists.txt)
list(FILTER suiteLists EXCLUDE REGEX "/tests/support/")
set(folders "")
foreach(l ${libraryLists})
  list(APPEND folders ${SOURCE_DIR}/libraries/${l})
endforeach()
list(APPEND folders ${applicationLists} ${suiteLists})

foreach(cmakeList ${folders})
  get_filename_component(dir ${cmakeList} DIRECTORY)
  declaredLibraries(${cmakeList} declared)
  file(RELATIVE_PATH relDir ${SOURCE_DIR} ${dir})
  # A library may include itself.
  if(relDir MATCHES "^libraries/([^/]+)$")
    list(APPEND declared ${CMAKE_MATCH_1})
  endif()
  file(GLOB_RECURSE sources ${dir}/*.cpp ${dir}/*.hpp)
  foreach(source ${sources})
    file(STRINGS ${source} lines REGEX "^[ \t]*#[ \t]*include[ \t]+\"[a-zA-Z]+/")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"([a-zA-Z]+)/.*" "\\1" included "${line}")
      if(included IN_LIST libraries AND NOT included IN_LIST declared)
        file(RELATIVE_PATH relSource ${SOURCE_DIR} ${source})
        string(REPLACE ";" " " declaredText "${declared}")
        list(APPEND offences "${relSource}: ${line} - ${relDir}/CMakeLists.txt declares only: ${declaredText}")
      endif()
    endforeach()
  endforeach()
endforeach()

# doc/layering.md: one line "- `name`: dep, dep" (or "- `name`: none") per library.
set(doc ${SOURCE_DIR}/doc/layering.md)
if(NOT EXISTS ${doc})
  list(APPEND offences "doc/layering.md is missing")
else()
  file(STRINGS ${doc} docLines REGEX "^- `[a-zA-Z]+`:")
  set(documented "")
  foreach(line ${docLines})
    string(REGEX REPLACE "^- `([a-zA-Z]+)`:.*" "\\1" name "${line}")
    string(REGEX REPLACE "^- `[a-zA-Z]+`:[ \t]*([^.(]*).*" "\\1" depsText "${line}")
    string(REGEX MATCHALL "[a-zA-Z]+" docDeps "${depsText}")
    list(REMOVE_ITEM docDeps none)
    list(SORT docDeps)
    if(NOT name IN_LIST libraries)
      list(APPEND offences "doc/layering.md lists `${name}`, which is not a library (libraries/*/CMakeLists.txt)")
      continue()
    endif()
    list(APPEND documented ${name})
    declaredLibraries(${SOURCE_DIR}/libraries/${name}/CMakeLists.txt declared)
    list(REMOVE_ITEM declared ${name})
    list(SORT declared)
    if(NOT "${docDeps}" STREQUAL "${declared}")
      string(REPLACE ";" " " a "${docDeps}")
      string(REPLACE ";" " " b "${declared}")
      list(APPEND offences "doc/layering.md: `${name}` depends on '${a}', its CMakeLists.txt declares '${b}'")
    endif()
  endforeach()
  foreach(name ${libraries})
    if(NOT name IN_LIST documented)
      list(APPEND offences "doc/layering.md does not list the library `${name}`")
    endif()
  endforeach()
endif()

if(offences)
  list(LENGTH offences n)
  string(REPLACE ";" "\n  " text "${offences}")
  message(FATAL_ERROR "layering: ${n} offence(s):\n  ${text}")
endif()
list(LENGTH libraries nLibraries)
message(STATUS "layering: ${nLibraries} libraries, every include declared, doc/layering.md in step")
