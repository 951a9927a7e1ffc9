// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The execution spaces this build of Kokkos offers, for typed tests.
#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

namespace IsphTest {
using Spaces = ::testing::Types<Kokkos::Serial
#ifdef KOKKOS_ENABLE_OPENMP
                                ,
                                Kokkos::OpenMP
#endif
                                >;

template <class View> auto toHost(const View& v) {
  auto h = Kokkos::create_mirror_view(v);
  Kokkos::deep_copy(h, v);
  return h;
}
}  // namespace IsphTest
