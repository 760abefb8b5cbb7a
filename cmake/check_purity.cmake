# Checks that a core folder is pure (docs/architecture.md "Cores are pure"): every .h/.cc in it includes only
# the C++ standard library, Eigen, its own folder and the other cores it is allowed. Refuses, with
# file, line and header, anything of Fast DDS / Fast CDR, the generated IDL types, the runtime,
# any role's node, device / terminal / OS or file I/O headers, yaml-cpp and spdlog.
#
#   cmake -DDIR=<folder> [-DCORE=<folder as included, e.g. driver/core>]
#         [-DALLOW=<other folders it may include, separated by |>] [-DSTAMP=<file>]
#         -P check_purity.cmake
#
# Run by the build for every core (cmake/RoadrigPurity.cmake, STAMP touched when pure) and by the
# purity.* tests on fixture folders.

if(NOT DEFINED DIR OR NOT IS_DIRECTORY "${DIR}")
  message(FATAL_ERROR "check_purity: DIR='${DIR}' is not a folder")
endif()
if(NOT DEFINED CORE OR CORE STREQUAL "")
  get_filename_component(CORE "${DIR}" NAME)
endif()
set(allowed_dirs "${CORE}")
if(DEFINED ALLOW AND NOT ALLOW STREQUAL "")
  string(REPLACE "|" ";" allow_list "${ALLOW}")
  list(APPEND allowed_dirs ${allow_list})
endif()

# Why a header is refused: the first pattern that matches the include's target (with its <> or "").
set(refusals
  "^[<\"](fastdds|fastrtps|fastcdr)/" "Fast DDS / Fast CDR (only node/ code talks DDS)"
  "^[<\"]idl/" "the generated IDL types (adapters in node/ convert them)"
  "^[<\"]runtime/" "the runtime layer (node/ code only)"
  "^[<\"]([^>\"]*/)?node/" "a role's node/ (the edge, not a core)"
  "^<(linux|sys|asm)/" "a device / OS I/O header (node/ code only)"
  "^<(termios|fcntl|unistd|poll|stdio)\\.h>$" "a terminal / OS / file I/O header (node/ code only)"
  "^<(cstdio|fstream|iostream|filesystem)>$" "file or stream I/O (a core formats and parses text, the edge does the files)"
  "^[<\"]yaml-cpp/" "yaml-cpp (configuration is loaded by scenario/ and plant/config/)"
  "^[<\"]spdlog/" "spdlog (a core does not log)")

file(GLOB_RECURSE sources LIST_DIRECTORIES false "${DIR}/*.h" "${DIR}/*.cc")
list(SORT sources)
set(problems "")
foreach(file ${sources})
  file(READ "${file}" rest)
  file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include")
  set(line_number 1)
  foreach(include ${includes})
    # The line number: count the newlines up to this include (searching on from the last one).
    string(FIND "${rest}" "${include}" at)
    if(at GREATER 0)
      string(SUBSTRING "${rest}" 0 ${at} before)
      string(REGEX MATCHALL "\n" newlines "${before}")
      list(LENGTH newlines n)
      math(EXPR line_number "${line_number} + ${n}")
    endif()
    if(at GREATER_EQUAL 0)
      string(LENGTH "${include}" length)
      math(EXPR after "${at} + ${length}")
      string(SUBSTRING "${rest}" ${after} -1 rest)
    endif()
    if(NOT include MATCHES "#[ \t]*include[ \t]*([<\"][^>\"]*[>\"])")
      continue()
    endif()
    set(header "${CMAKE_MATCH_1}")
    set(reason "")
    list(LENGTH refusals count)
    math(EXPR last "${count} - 1")
    foreach(i RANGE 0 ${last} 2)
      math(EXPR j "${i} + 1")
      list(GET refusals ${i} pattern)
      if(header MATCHES "${pattern}")
        list(GET refusals ${j} reason)
        break()
      endif()
    endforeach()
    if(reason STREQUAL "")
      # Not refused by name: still only the standard library, Eigen and the allowed folders.
      set(ok FALSE)
      if(header MATCHES "^<[a-z_0-9]+>$" OR header MATCHES "^<Eigen/")
        set(ok TRUE)
      endif()
      foreach(d ${allowed_dirs})
        if(header MATCHES "^\"${d}/")
          set(ok TRUE)
        endif()
      endforeach()
      # A header beside the file, by its name (installed headers include each other so).
      if(header MATCHES "^\"([a-z_0-9]+\\.h)\"$")
        get_filename_component(here "${file}" DIRECTORY)
        if(EXISTS "${here}/${CMAKE_MATCH_1}")
          set(ok TRUE)
        endif()
      endif()
      if(NOT ok)
        string(REPLACE ";" ", " allowed_text "${allowed_dirs}")
        set(reason "not the standard library, Eigen or ${allowed_text}")
      endif()
    endif()
    if(NOT reason STREQUAL "")
      file(RELATIVE_PATH shown "${DIR}" "${file}")
      list(APPEND problems "${CORE}/${shown}:${line_number}: includes ${header}: ${reason}")
    endif()
  endforeach()
endforeach()

if(problems)
  list(LENGTH problems n)
  string(REPLACE ";" "\n  " text "${problems}")
  message(FATAL_ERROR
    "${CORE} is not pure: ${n} forbidden include(s) (docs/architecture.md: cores do no I/O and talk no DDS)\n"
    "  ${text}\n")
endif()
if(DEFINED STAMP AND NOT STAMP STREQUAL "")
  file(TOUCH "${STAMP}")
endif()
