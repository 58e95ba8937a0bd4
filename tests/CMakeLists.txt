# Tests mirror the source tree. One GoogleTest binary per top-level folder.
find_package(GTest REQUIRED)
include(GoogleTest)

set(BORESIGHT_TEST_DEFINITIONS
  BORESIGHT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  BORESIGHT_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  BORESIGHT_BINARY="$<TARGET_FILE:boresight>")

# boresight_test_binary(NAME DIR dir DEPS deps...): every *_test.cc below tests/DIR.
function(boresight_test_binary name)
  cmake_parse_arguments(ARG "FLAT" "DIR" "DEPS" ${ARGN})
  if(ARG_FLAT)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_DIR}/*_test.cc)
  else()
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_DIR}/*_test.cc)
  endif()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE ${BORESIGHT_TEST_DEFINITIONS})
  boresight_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# calib gets one binary per sub-folder (geometry, camera, estimate, ...).
file(GLOB calib_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/calib/*)
foreach(dir ${calib_test_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(part ${dir} NAME)
    boresight_test_binary(calib_${part}_tests DIR calib/${part} DEPS boresight_calib)
  endif()
endforeach()
# io: the files directly in tests/io, and one binary per format sub-folder (tests/io/nmea, ...).
boresight_test_binary(io_tests FLAT DIR io DEPS boresight_io)
file(GLOB io_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/io/*)
foreach(dir ${io_test_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(part ${dir} NAME)
    boresight_test_binary(io_${part}_tests DIR io/${part} DEPS boresight_io)
  endif()
endforeach()
boresight_test_binary(sfm_bridge_tests DIR sfm_bridge DEPS boresight_sfm_bridge)
boresight_test_binary(apps_tests DIR apps DEPS boresight_apps)
boresight_test_binary(integration_tests DIR integration DEPS boresight_apps)
if(TARGET integration_tests)
  add_dependencies(integration_tests boresight)
endif()

# House rules checked by the test suite.
add_subdirectory(architecture)
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME style.clang_format
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.cmake)
endif()

find_program(RUN_CLANG_TIDY NAMES run-clang-tidy run-clang-tidy-14)
if(RUN_CLANG_TIDY)
  cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
  add_test(NAME style.clang_tidy
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DBINARY_DIR=${CMAKE_BINARY_DIR}
            -DRUN_CLANG_TIDY=${RUN_CLANG_TIDY} -DJOBS=${cores}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/style/check_tidy.cmake)
  set_tests_properties(style.clang_tidy PROPERTIES TIMEOUT 1800 PROCESSORS ${cores})
endif()

if(BORESIGHT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
