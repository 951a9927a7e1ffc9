# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

# isph_add_gtest(NAME SOURCES ... LIBS ... [RANKS n ...] [LABELS ...])
# Without RANKS: each GoogleTest case becomes a ctest test. With RANKS: the whole executable
# runs under mpirun once per rank count, as NAME_npN.
function(isph_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;RANKS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest)
  if(NOT T_RANKS)
    gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES ENVIRONMENT "${ISPH_TEST_ENV}" LABELS "${T_LABELS}"
                         DISCOVERY_TIMEOUT 60)
  else()
    foreach(np ${T_RANKS})
      add_test(NAME ${name}_np${np}
               COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe --bind-to none
                       $<TARGET_FILE:${name}>)
      set_tests_properties(${name}_np${np} PROPERTIES ENVIRONMENT
                           "${ISPH_TEST_ENV};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
                           PROCESSORS ${np} LABELS "mpi;${T_LABELS}")
    endforeach()
  endif()
endfunction()

add_subdirectory(kernels)
if(NOT ISPH_KERNELS_ONLY)
  add_subdirectory(src)
  add_subdirectory(drivers)
endif()
