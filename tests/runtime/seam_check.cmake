# The seam between the roles and Fast DDS, checked on what the toolchain really did
# (docs/architecture.md, "Libraries"):
#
#   cmake -DMODE=includes -DBUILD_DIR=<build> -DOBJECTS=<obj|obj|...> [-DEXPECT=found] -P seam_check.cmake
#     Every header the compiler read for each object (ninja's dependency log) is outside Fast DDS,
#     but for the generated types' header-only fixed_string. EXPECT=found turns the verdict round:
#     the check must find Fast DDS in objects that do use it (that it can fail at all).
#   cmake -DMODE=links -DBINARY=<executable> [-DEXPECT=found] -P seam_check.cmake
#     The executable needs no Fast DDS library (libfastrtps) at run time (ldd).

set(fast_dds "/(fastdds|fastrtps)/")
set(allowed "/fastrtps/utils/fixed_size_string\\.hpp$")
cmake_minimum_required(VERSION 3.20)
set(reaches "")

if(MODE STREQUAL "includes")
  find_program(NINJA NAMES ninja ninja-build REQUIRED)
  string(REPLACE "|" ";" objects "${OBJECTS}")
  foreach(object ${objects})
    file(RELATIVE_PATH relative "${BUILD_DIR}" "${object}")
    execute_process(COMMAND ${NINJA} -C "${BUILD_DIR}" -t deps "${relative}"
                    OUTPUT_VARIABLE deps RESULT_VARIABLE code)
    if(NOT code EQUAL 0 OR NOT deps MATCHES "#deps [1-9]")
      message(FATAL_ERROR "seam_check: ninja has no dependencies recorded for ${relative}")
    endif()
    string(REPLACE "\n" ";" lines "${deps}")
    foreach(line ${lines})
      string(STRIP "${line}" header)
      if(header MATCHES "${fast_dds}" AND NOT header MATCHES "${allowed}")
        list(APPEND reaches "${relative} includes ${header}")
      endif()
    endforeach()
  endforeach()
elseif(MODE STREQUAL "links")
  execute_process(COMMAND ldd "${BINARY}" OUTPUT_VARIABLE libs RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "seam_check: ldd ${BINARY} failed")
  endif()
  string(REPLACE "\n" ";" lines "${libs}")
  foreach(line ${lines})
    if(line MATCHES "libfastrtps")
      string(STRIP "${line}" line)
      list(APPEND reaches "${BINARY} needs ${line}")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "seam_check: MODE is includes or links")
endif()

list(LENGTH reaches n)
if(EXPECT STREQUAL "found")
  if(n EQUAL 0)
    message(FATAL_ERROR "seam_check: no Fast DDS found where it is used: the check is blind")
  endif()
  message(STATUS "seam_check: Fast DDS found where it is used (${n})")
elseif(n GREATER 0)
  list(SUBLIST reaches 0 10 first)
  string(REPLACE ";" "\n  " text "${first}")
  message(FATAL_ERROR "seam_check: ${n} reach(es) into Fast DDS across the seam:\n  ${text}")
endif()
