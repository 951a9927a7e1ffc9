# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks print figures; each also runs at tiny size in ctest (label perf) so it cannot rot.
add_executable(kernels_throughput kernels_throughput.cpp)
target_link_libraries(kernels_throughput PRIVATE isph_kernels)
if(ISPH_ENABLE_TESTS)
  add_test(NAME perf.kernels_throughput_tiny COMMAND kernels_throughput --tiny)
  set_tests_properties(perf.kernels_throughput_tiny PROPERTIES LABELS perf ENVIRONMENT "${ISPH_TEST_ENV}")
endif()

add_executable(mls_cost mls_cost.cpp)
target_link_libraries(mls_cost PRIVATE isph_kernels)
if(ISPH_ENABLE_TESTS)
  add_test(NAME perf.mls_cost_tiny COMMAND mls_cost --tiny)
  set_tests_properties(perf.mls_cost_tiny PROPERTIES LABELS perf ENVIRONMENT "${ISPH_TEST_ENV}")
endif()

# Kokkos Tools library: kernel times and allocations by label (KOKKOS_PROFILE_LIBRARY=...)
add_library(isph_kokkos_profile MODULE kokkos_profile.cpp)
if(ISPH_ENABLE_TESTS)
  add_test(NAME perf.kokkos_profile_tiny COMMAND ${CMAKE_COMMAND} -E env KOKKOS_PROFILE_LIBRARY=$<TARGET_FILE:isph_kokkos_profile>
                                                 $<TARGET_FILE:kernels_throughput> --tiny)
  set_tests_properties(perf.kokkos_profile_tiny PROPERTIES LABELS perf ENVIRONMENT "${ISPH_TEST_ENV}"
                       PASS_REGULAR_EXPRESSION "kokkos_profile: +[0-9.]+ s  Isph::[^~]*kokkos_profile: +[0-9.]+ MB  Isph::")
endif()
