# Fails when clang-tidy (.clang-tidy at the top of the project) reports anything in the project's
# own sources. Needs the compile_commands.json of BINARY_DIR. (g++-only warning flags such as
# -Wno-restrict are unknown to clang: that alone is not a finding.)
#
# A clean run leaves a stamp with the hash of every checked file, every project header and the
# configuration; while that hash is unchanged the check passes at once (clang-tidy takes minutes).
file(GLOB_RECURSE inputs
  ${SOURCE_DIR}/calib/*.cc ${SOURCE_DIR}/calib/*.h ${SOURCE_DIR}/io/*.cc ${SOURCE_DIR}/io/*.h
  ${SOURCE_DIR}/sfm_bridge/*.cc ${SOURCE_DIR}/sfm_bridge/*.h
  ${SOURCE_DIR}/apps/*.cc ${SOURCE_DIR}/apps/*.h)
list(SORT inputs)
set(fingerprint "")
foreach(input ${inputs} ${SOURCE_DIR}/.clang-tidy)
  file(SHA256 ${input} hash)
  string(APPEND fingerprint "${input} ${hash}\n")
endforeach()
string(SHA256 fingerprint "${fingerprint}")
set(stamp ${BINARY_DIR}/clang_tidy_clean.stamp)
if(EXISTS ${stamp})
  file(READ ${stamp} previous)
  if(previous STREQUAL fingerprint)
    message(STATUS "clang-tidy: no findings (sources unchanged since the last clean run)")
    return()
  endif()
endif()

execute_process(
  COMMAND ${RUN_CLANG_TIDY} -p ${BINARY_DIR} -quiet -j ${JOBS}
          -extra-arg=-Wno-unknown-warning-option
          "${SOURCE_DIR}/(calib|io|sfm_bridge|apps)/.*\\.cc$"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "[^\n]*(error|warning): [^\n]*\\[[a-z-]+[^\n]*" findings "${out}${err}")
list(LENGTH findings count)
if(count GREATER 0 OR NOT result EQUAL 0)
  list(JOIN findings "\n" text)
  file(REMOVE ${stamp})
  message(FATAL_ERROR "clang-tidy found ${count} problem(s) (exit ${result}):\n${text}")
endif()
file(WRITE ${stamp} "${fingerprint}")
message(STATUS "clang-tidy: no findings")
