# SPDX-License-Identifier: BSD-3-Clause
# Trilinos, MPI and HDF5 code. Headers that pull in Tpetra/Belos/MueLu/Zoltan2 stay in few .cpp files.
set(build_info "${CMAKE_CURRENT_BINARY_DIR}/BuildInfo.cpp")
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
set(flags "${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}")
add_custom_target(isph_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_info}
          -DCMAKE_CXX_COMPILER_ID=${CMAKE_CXX_COMPILER_ID} -DCMAKE_CXX_COMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION}
          "-DISPH_FLAGS=${flags}" -P ${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${build_info}
  COMMENT "isph: build provenance")

add_library(isph_core
  ${build_info}
  Deck.cpp
  ExchangePlan.cpp
  Checkpoint.cpp
  Hdf5Rows.cpp
  VoxelImage.cpp
  LinearSystems.cpp
  ScalarSystem.cpp
  SystemSettings.cpp
  ParticleOutput.cpp
  Partitioner.cpp)
add_dependencies(isph_core isph_build_info)
target_include_directories(isph_core PUBLIC ${PROJECT_SOURCE_DIR} ${Trilinos_TPL_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(isph_core PUBLIC isph_kernels ${Trilinos_LIBRARIES} ${HDF5_C_LIBRARIES} MPI::MPI_CXX)
