# Builds one include probe and checks the outcome: EXPECT=ok must compile, EXPECT=missing must fail
# because the compiler cannot find the forbidden header (not for any other reason).
if(NOT EXISTS ${HEADER})
  message(FATAL_ERROR "probe ${TARGET}: ${HEADER} does not exist, so the probe proves nothing")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} --target ${TARGET}
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(EXPECT STREQUAL "ok")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${TARGET} should compile but failed:\n${out}\n${err}")
  endif()
else()
  if(result EQUAL 0)
    message(FATAL_ERROR "${TARGET} compiled, but its include is forbidden by the layering rules")
  endif()
  if(NOT "${out}${err}" MATCHES "No such file or directory")
    message(FATAL_ERROR "${TARGET} failed for another reason than a hidden header:\n${out}\n${err}")
  endif()
endif()
