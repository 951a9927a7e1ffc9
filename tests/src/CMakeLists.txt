# SPDX-License-Identifier: BSD-3-Clause
isph_add_gtest(distributed
  SOURCES MpiMain.cpp test_distributed.cpp
  LIBS isph_core
  RANKS 1 2 4
  LABELS src)
