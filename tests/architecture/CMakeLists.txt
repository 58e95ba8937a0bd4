# The dependency rules of architecture.md, proven by compiling: a file that includes what its
# folder may use must build; one that includes a folder further out must fail to find it.
# boresight_include_probe(NAME SOURCE LIB HEADER EXPECT): SOURCE includes HEADER (which must exist
# in the source tree) and is compiled with LIB's include roots; EXPECT is ok or missing.
function(boresight_include_probe name source lib header expect)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE ${lib})
  add_test(NAME architecture.${name}
    COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR} -DTARGET=${name}
            -DHEADER=${CMAKE_SOURCE_DIR}/${header} -DEXPECT=${expect}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_probe.cmake)
  # The probes build in the project's build tree: one build at a time.
  set_tests_properties(architecture.${name} PROPERTIES RESOURCE_LOCK build_tree)
endfunction()

boresight_include_probe(calib_sees_calib calib_includes_calib.cc boresight_calib
  calib/geometry/rigid3.h ok)
boresight_include_probe(io_sees_calib io_includes_calib.cc boresight_io
  calib/geometry/rigid3.h ok)
boresight_include_probe(calib_hides_io calib_includes_io.cc boresight_calib io/csv_table.h missing)
boresight_include_probe(calib_hides_sfm_bridge calib_includes_sfm_bridge.cc boresight_calib
  sfm_bridge/colmap_camera.h missing)
boresight_include_probe(io_hides_apps io_includes_apps.cc boresight_io apps/command.h missing)
boresight_include_probe(io_hides_sfm_bridge io_includes_sfm_bridge.cc boresight_io
  sfm_bridge/colmap_camera.h missing)
boresight_include_probe(sfm_bridge_hides_io sfm_bridge_includes_io.cc boresight_sfm_bridge
  io/csv_table.h missing)
