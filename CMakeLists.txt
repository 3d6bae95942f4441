cmake_minimum_required(VERSION 3.22)
project(velarium VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: velarium is a bandwidth-bound simulation code; a Debug
# build is 10-50x slower and only useful under a debugger.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VELARIUM_NATIVE "Compile for the host CPU (-march=native)" ON)
option(VELARIUM_BUILD_TESTS "Build the unit and validation tests" ON)

if(VELARIUM_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VelariumDependencies)

# One library per folder; sources are globbed so a new file needs no edit here.
function(velarium_library name folder)
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER _src EXCLUDE REGEX "/test/|/tests/")
  if(NOT _src)
    set(_src ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)  # header-only so far
  endif()
  add_library(${name} STATIC ${_src})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

configure_file(app/version.hpp.in ${PROJECT_BINARY_DIR}/generated/velarium/version.hpp @ONLY)

add_subdirectory(lbm)
add_subdirectory(membrane)
add_subdirectory(io)
add_subdirectory(ibm)
add_subdirectory(coupling)
add_subdirectory(app)

if(VELARIUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
