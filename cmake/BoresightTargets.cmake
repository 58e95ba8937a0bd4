# Helpers that give every library target its own include root.
#
# For a folder NAME, ${CMAKE_BINARY_DIR}/include_roots/NAME holds a single link NAME -> the source
# folder. A target that may use NAME gets that root through target_link_libraries; a target that
# may not, never sees it, so `#include "NAME/..."` fails to compile there.

function(boresight_include_root name out_var)
  set(root ${CMAKE_BINARY_DIR}/include_roots/${name})
  file(MAKE_DIRECTORY ${root})
  if(NOT EXISTS ${root}/${name})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${name} ${root}/${name} SYMBOLIC)
  endif()
  set(${out_var} ${root} PARENT_SCOPE)
endfunction()

# Project warnings: errors in the project's own code. -Wrestrict is off because g++ 12 reports
# false positives inside std::string at -O3 (GCC bug 105329); deprecations come from Ceres' and
# OpenCV's own headers.
function(boresight_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
    -Wno-deprecated-declarations -Wno-restrict)
endfunction()

# boresight_library(NAME DIR dir DEPS deps...) builds every .cc below DIR into NAME.
function(boresight_library name)
  cmake_parse_arguments(ARG "" "DIR" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${ARG_DIR}/*.cc)
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cc$")
  boresight_include_root(${ARG_DIR} root)
  if(NOT sources)
    # A folder with headers only.
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${root})
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
    return()
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${root})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  boresight_warnings(${name})
endfunction()
