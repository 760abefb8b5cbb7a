# idl: the topic types only. fastddsgen generates them at build time into the build tree (never
# committed), compiled into roadrig_types. Generated code is compiled without our warnings and
# included as a system header, so that -Werror applies to the project's own code only.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(IDL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/roadrig.idl)
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/idl)
set(GEN_SOURCES ${GEN_DIR}/roadrig.cxx ${GEN_DIR}/roadrigPubSubTypes.cxx)
set(GEN_HEADERS ${GEN_DIR}/roadrig.h ${GEN_DIR}/roadrigPubSubTypes.h)
add_custom_command(
  OUTPUT ${GEN_SOURCES} ${GEN_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN_DIR}
  # No -typeobject: with it Cyclone DDS refuses the discovery data of keyed types (docs/fast-dds.md).
  COMMAND ${FASTDDSGEN} -d ${GEN_DIR} -replace ${IDL_FILE}
  DEPENDS ${IDL_FILE}
  COMMENT "fastddsgen roadrig.idl"
  VERBATIM)
# Two libraries: the types themselves (roadrig_idl_types: Fast CDR only, so that what handles
# messages without DDS links no Fast DDS library; the generated header uses Fast DDS's
# header-only fixed_string) and their DDS type support (roadrig_types, the PubSubTypes: Fast DDS).
get_target_property(fastrtps_includes fastrtps INTERFACE_INCLUDE_DIRECTORIES)
add_library(roadrig_idl_types STATIC ${GEN_DIR}/roadrig.cxx)
target_compile_options(roadrig_idl_types PRIVATE -w)
target_include_directories(roadrig_idl_types SYSTEM PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<BUILD_INTERFACE:${fastrtps_includes}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(roadrig_idl_types PUBLIC fastcdr)
set_target_properties(roadrig_idl_types PROPERTIES EXPORT_NAME idl_types)
add_library(roadrig::idl_types ALIAS roadrig_idl_types)
add_library(roadrig_types STATIC ${GEN_DIR}/roadrigPubSubTypes.cxx)
target_compile_options(roadrig_types PRIVATE -w)
target_link_libraries(roadrig_types PUBLIC roadrig_idl_types fastrtps)
# Installed and exported as roadrig::types (cmake/RoadrigPackage.cmake): the generated headers
# under the one prefix of the installed headers, <roadrig/idl/roadrig.h> and
# <roadrig/idl/roadrigPubSubTypes.h>, the IDL beside them.
set_target_properties(roadrig_types PROPERTIES EXPORT_NAME types)
add_library(roadrig::types ALIAS roadrig_types)
install(FILES ${GEN_HEADERS} ${IDL_FILE} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roadrig/idl)
