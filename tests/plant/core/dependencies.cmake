# plant/core links Eigen only (docs/architecture.md).
# Checks every #include of plant/core: the standard library, Eigen, and plant/core itself.
file(GLOB sources ${SOURCE_DIR}/plant/core/*.h ${SOURCE_DIR}/plant/core/*.cc)
set(bad "")
foreach(f ${sources})
  file(STRINGS ${f} includes REGEX "^#include")
  foreach(line ${includes})
    # A header of its own folder, by path or (the installed headers) by its file name.
    if(line MATCHES "^#include <Eigen/" OR line MATCHES "^#include \"plant/core/" OR
       line MATCHES "^#include \"[a-z_]+\\.h\"")
      continue()
    endif()
    if(line MATCHES "^#include <([a-z_]+)>$")
      continue()  # a standard header: <cmath>, <optional>, ...
    endif()
    list(APPEND bad "${f}: ${line}")
  endforeach()
endforeach()
if(bad)
  string(REPLACE ";" "\n" bad "${bad}")
  message(FATAL_ERROR "plant/core includes more than the standard library and Eigen:\n${bad}")
endif()
# And its CMake target links nothing but Eigen.
file(READ ${SOURCE_DIR}/plant/core/CMakeLists.txt lists)
string(REGEX MATCHALL "target_link_libraries\\([^)]*\\)" links "${lists}")
foreach(l ${links})
  string(REGEX REPLACE "target_link_libraries\\(roadrig_plant_core|PUBLIC|PRIVATE|INTERFACE|Eigen3::Eigen|[ \n\\)]" "" rest "${l}")
  if(NOT rest STREQUAL "")
    message(FATAL_ERROR "roadrig_plant_core links more than Eigen: ${l}")
  endif()
endforeach()
