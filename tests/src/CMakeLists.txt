# SPDX-License-Identifier: BSD-3-Clause
isph_add_gtest(distributed
  SOURCES MpiMain.cpp test_distributed.cpp
  LIBS isph_core
  RANKS 1 2 4
  LABELS src)
isph_add_gtest(linear_systems
  SOURCES MpiMain.cpp test_linear_systems.cpp
  LIBS isph_core
  RANKS 1 2 4
  LABELS src)
isph_add_gtest(step_hygiene
  SOURCES MpiMain.cpp test_step_hygiene.cpp
  LIBS isph_core
  RANKS 1 2 4
  LABELS src)
isph_add_gtest(voxel_image
  SOURCES test_voxel_image.cpp
  LIBS isph_core
  LABELS src)
