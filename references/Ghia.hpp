// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Ghia, Ghia & Shin (J. Comput. Phys. 48, 1982), lid-driven cavity: u/U on the vertical
/// centreline x = L/2 at the 15 interior points of their table (docs/REFERENCES.md §5). Re = 100
/// as in the reference notes; Re = 400 and 1000 from the same table, compared value by value
/// with three independent public copies.

namespace Isph::Ghia {

struct Table {
  int reynolds;
  double y[15], u[15];  ///< y / L and u / U
};

inline constexpr int points = 15;

inline const Table tables[] = {
    {100,
     {0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547},
     {0.84123, 0.78871, 0.73722, 0.68717, 0.23151, 0.00332, -0.13641, -0.20581, -0.21090, -0.15662, -0.10150, -0.06434, -0.04775, -0.04192, -0.03717}},
    {400,
     {0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547},
     {0.75837, 0.68439, 0.61756, 0.55892, 0.29093, 0.16256, 0.02135, -0.11477, -0.17119, -0.32726, -0.24299, -0.14612, -0.10338, -0.09266, -0.08186}},
    {1000,
     {0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547},
     {0.65928, 0.57492, 0.51117, 0.46604, 0.33304, 0.18719, 0.05702, -0.06080, -0.10648, -0.27805, -0.38289, -0.29730, -0.22220, -0.20196, -0.18109}},
};

/// The table at this Reynolds number, or nullptr.
inline const Table* table(int reynolds) {
  for (const auto& t : tables)
    if (t.reynolds == reynolds) return &t;
  return nullptr;
}

}  // namespace Isph::Ghia
