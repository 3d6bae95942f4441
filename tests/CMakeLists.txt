include(GoogleTest)

# Open MPI refuses to run as root unless told; CI and the setup script run as
# root, so the test harness (never the user's shell) sets these.
set(VELARIUM_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# velarium_test(NAME SOURCES a.cpp b.cpp LIBS velarium_lbm [RANKS 1 2] [LABELS long])
# RANKS lists the MPI layouts the test runs with; each becomes a CTest test
# named NAME.np<N> and labelled mpi<N>.
function(velarium_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;RANKS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest MPI::MPI_CXX)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(NOT T_RANKS)
    set(T_RANKS 1)
  endif()
  foreach(np ${T_RANKS})
    if(np EQUAL 1)
      add_test(NAME ${name} COMMAND ${name})
      set(_test ${name})
    else()
      add_test(NAME ${name}.np${np} COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:${name}>)
      set(_test ${name}.np${np})
    endif()
    set_tests_properties(${_test} PROPERTIES ENVIRONMENT "${VELARIUM_TEST_ENV}"
      LABELS "mpi${np};${T_LABELS}" TIMEOUT ${T_TIMEOUT}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
endfunction()

add_library(velarium_test_main STATIC test_main.cpp)
target_link_libraries(velarium_test_main PUBLIC GTest::gtest MPI::MPI_CXX)

# Each room keeps its tests in its own sub-folder.
file(GLOB _test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
