# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks print figures; each also runs at tiny size in ctest (label perf) so it cannot rot.
# a benchmark on the kernels alone, with its tiny-size ctest
function(isph_kernel_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE isph_kernels)
  if(ISPH_ENABLE_TESTS)
    add_test(NAME perf.${name}_tiny COMMAND ${name} --tiny)
    set_tests_properties(perf.${name}_tiny PROPERTIES LABELS perf ENVIRONMENT "${ISPH_TEST_ENV}")
  endif()
endfunction()
isph_kernel_benchmark(kernels_throughput)
isph_kernel_benchmark(mls_cost)
if(NOT ISPH_KERNELS_ONLY)  # KokkosBatched comes with Trilinos' Kokkos Kernels, not with a standalone Kokkos
  isph_kernel_benchmark(mls_solve)
  # does Amesos2 KLU2 solve a matrix spread over ranks? (mpirun -np P amesos2_klu2)
  add_executable(amesos2_klu2 amesos2_klu2.cpp)
  target_link_libraries(amesos2_klu2 PRIVATE isph_core)
  if(ISPH_ENABLE_TESTS)  # on one rank it must be exact (on more, Trilinos 13.2's is not: README)
    add_test(NAME perf.amesos2_klu2_np1 COMMAND amesos2_klu2)
    set_tests_properties(perf.amesos2_klu2_np1 PROPERTIES LABELS perf ENVIRONMENT "${ISPH_TEST_ENV}"
                         PASS_REGULAR_EXPRESSION "relative residual [0-9.]+e-1[0-9]")
  endif()
endif()

# Kokkos Tools library: kernel times and allocations by label (KOKKOS_PROFILE_LIBRARY=...)
add_library(isph_kokkos_profile MODULE kokkos_profile.cpp)
if(ISPH_ENABLE_TESTS)
  add_test(NAME perf.kokkos_profile_tiny COMMAND ${CMAKE_COMMAND} -E env KOKKOS_PROFILE_LIBRARY=$<TARGET_FILE:isph_kokkos_profile>
                                                 $<TARGET_FILE:kernels_throughput> --tiny)
  set_tests_properties(perf.kokkos_profile_tiny PROPERTIES LABELS perf ENVIRONMENT "${ISPH_TEST_ENV}"
                       PASS_REGULAR_EXPRESSION "kokkos_profile: +[0-9.]+ s  Isph::[^~]*kokkos_profile: +[0-9.]+ MB  Isph::")
endif()
