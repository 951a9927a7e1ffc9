# SPDX-License-Identifier: BSD-3-Clause
isph_add_gtest(kernels
  SOURCES main.cpp test_wendland.cpp test_neighbor_list.cpp test_operators_exact.cpp test_operators_convergence.cpp
          test_backends.cpp test_labels.cpp test_walls.cpp test_step_kernels.cpp test_mls.cpp test_open_boundaries.cpp test_multiphase.cpp test_pairwise.cpp
  LIBS isph_kernels
  LABELS kernels)
