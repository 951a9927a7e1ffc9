// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The spaces and ordinals isph runs with: Tpetra's defaults, so that particle Views and
/// Tpetra's matrices share memory (no copies between the particle code and the solvers).
#include <Tpetra_Details_DefaultTypes.hpp>
#include <kernels/Types.hpp>

namespace Isph {
using GO = Tpetra::Details::DefaultTypes::global_ordinal_type;  ///< == Tpetra::Map<>::global_ordinal_type
using ExecSpace = Tpetra::Details::DefaultTypes::execution_space;
using MemSpace = ExecSpace::memory_space;
}  // namespace Isph
