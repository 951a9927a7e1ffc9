#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Kernel throughput on every backend this machine has: the Trilinos build (Kokkos Serial) and
# the standalone Kokkos OpenMP build at 1 and 2 threads. Extra arguments go to the benchmark,
# e.g. perf/kernels_throughput.sh --dim 2 --repeats 3. Builds what is missing first.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMP_PROC_BIND=${OMP_PROC_BIND:-false} OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
prefix=${ISPH_KOKKOS_OPENMP_PREFIX:-/opt/isph/kokkos-openmp}
[ -x build/perf/kernels_throughput ] || { cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null && cmake --build build -j"$(nproc)" --target kernels_throughput; }
if [ ! -x build-openmp/perf/kernels_throughput ]; then
  ci/build-kokkos-openmp "$prefix"
  cmake -S . -B build-openmp -DCMAKE_BUILD_TYPE=Release -DISPH_KERNELS_ONLY=ON -DKokkos_ROOT="$prefix" >/dev/null
  cmake --build build-openmp -j"$(nproc)" --target kernels_throughput
fi
echo "# Trilinos Kokkos (Serial)"; build/perf/kernels_throughput "$@"
for t in 1 2; do
  echo "# standalone Kokkos, OMP_NUM_THREADS=$t (Serial rows repeat the single-thread baseline)"
  OMP_NUM_THREADS=$t build-openmp/perf/kernels_throughput "$@"
done
