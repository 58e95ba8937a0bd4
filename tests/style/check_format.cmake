# Fails when any C++ file of the project is not formatted as .clang-format says.
file(GLOB_RECURSE files
  ${SOURCE_DIR}/calib/*.cc ${SOURCE_DIR}/calib/*.h
  ${SOURCE_DIR}/io/*.cc ${SOURCE_DIR}/io/*.h
  ${SOURCE_DIR}/sfm_bridge/*.cc ${SOURCE_DIR}/sfm_bridge/*.h
  ${SOURCE_DIR}/apps/*.cc ${SOURCE_DIR}/apps/*.h
  ${SOURCE_DIR}/tests/*.cc ${SOURCE_DIR}/tests/*.h)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${files}
  RESULT_VARIABLE result ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "clang-format would change these files "
    "(run: clang-format -i <file>):\n${errors}")
endif()
list(LENGTH files count)
message(STATUS "${count} files formatted as .clang-format says")
