# Fails when clang-tidy (.clang-tidy at the top of the project) reports anything in the project's
# own sources. Needs the compile_commands.json of BINARY_DIR.
execute_process(
  COMMAND ${RUN_CLANG_TIDY} -p ${BINARY_DIR} -quiet -j ${JOBS}
          "${SOURCE_DIR}/(calib|io|sfm_bridge|apps)/.*\\.cc$"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "[^\n]*(error|warning): [^\n]*\\[[a-z-]+[^\n]*" findings "${out}${err}")
list(LENGTH findings count)
if(count GREATER 0 OR NOT result EQUAL 0)
  list(JOIN findings "\n" text)
  message(FATAL_ERROR "clang-tidy found ${count} problem(s) (exit ${result}):\n${text}")
endif()
message(STATUS "clang-tidy: no findings")
