# roadrig_pure_core(TARGET DIR [ALLOW folder...]): the build checks that the core library TARGET,
# whose sources are in DIR, is pure (cmake/check_purity.cmake). The check is part of ALL and
# TARGET depends on it, so a core that includes a forbidden header fails the build, naming file,
# line and header. It re-runs when a file of DIR (or the checker) changes. ALLOW: other cores'
# folders (as included, e.g. road/core) that DIR may include.
set(ROADRIG_PURITY_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/check_purity.cmake)

function(roadrig_pure_core target dir)
  cmake_parse_arguments(PARSE_ARGV 2 PURE "" "" "ALLOW")
  get_filename_component(dir "${dir}" ABSOLUTE)
  file(RELATIVE_PATH core "${ROADRIG_SOURCE_ROOT}" "${dir}")
  string(REPLACE ";" "|" allow "${PURE_ALLOW}")
  file(GLOB_RECURSE files CONFIGURE_DEPENDS "${dir}/*.h" "${dir}/*.cc")
  set(stamp "${CMAKE_CURRENT_BINARY_DIR}/${target}.purity.stamp")
  add_custom_command(
    OUTPUT "${stamp}"
    COMMAND "${CMAKE_COMMAND}" "-DDIR=${dir}" "-DCORE=${core}" "-DALLOW=${allow}"
            "-DSTAMP=${stamp}" -P "${ROADRIG_PURITY_SCRIPT}"
    DEPENDS ${files} "${ROADRIG_PURITY_SCRIPT}"
    COMMENT "Checking that ${core} is pure (no DDS, node, device, terminal or file I/O headers)"
    VERBATIM)
  add_custom_target(${target}_purity ALL DEPENDS "${stamp}")
  add_dependencies(${target} ${target}_purity)
endfunction()
