# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks print figures; each also runs at tiny size in ctest (label perf) so it cannot rot.
add_executable(kernels_throughput kernels_throughput.cpp)
target_link_libraries(kernels_throughput PRIVATE isph_kernels)
if(ISPH_ENABLE_TESTS)
  add_test(NAME perf.kernels_throughput_tiny COMMAND kernels_throughput --tiny)
  set_tests_properties(perf.kernels_throughput_tiny PROPERTIES LABELS perf ENVIRONMENT "${ISPH_TEST_ENV}")
endif()
