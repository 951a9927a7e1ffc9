# SPDX-License-Identifier: BSD-3-Clause
# Trilinos, MPI and HDF5 code. Headers that pull in Tpetra/Belos/MueLu/Zoltan2 stay in few .cpp files.
add_library(isph_core
  ExchangePlan.cpp
  Partitioner.cpp)
target_include_directories(isph_core PUBLIC ${PROJECT_SOURCE_DIR} ${Trilinos_TPL_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(isph_core PUBLIC isph_kernels ${Trilinos_LIBRARIES} ${HDF5_C_LIBRARIES} MPI::MPI_CXX)
