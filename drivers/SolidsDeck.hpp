// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Solids given as data in a deck's `solids` map: each entry a map with `type` (plane, box,
/// circle, cylinder, sphere, spheres_file) and its keys; every entry may set `velocity` (a list)
/// and `slip` (Robin beta, 1/length; absent: no-slip). Any problem is a DeckError naming the key.
#include <src/Deck.hpp>
#include <src/Geometry.hpp>
#include <Teuchos_Array.hpp>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

namespace Isph {

namespace Detail {

inline std::vector<double> numberList(const Teuchos::ParameterList& l, const std::string& key, const std::string& where, int n) {
  if (!l.isParameter(key)) throw DeckError("key '" + where + "." + key + "' is missing: expected a list of " + std::to_string(n) + " numbers");
  const auto& e = l.getEntry(key);
  std::vector<double> v;
  if (e.isType<Teuchos::Array<double>>())
    for (double x : Teuchos::getValue<Teuchos::Array<double>>(e)) v.push_back(x);
  else if (e.isType<Teuchos::Array<int>>())
    for (int x : Teuchos::getValue<Teuchos::Array<int>>(e)) v.push_back(x);
  else
    throw DeckError("key '" + where + "." + key + "' expects a list of " + std::to_string(n) + " numbers, e.g. [0.5, 0.5]");
  if (static_cast<int>(v.size()) != n)
    throw DeckError("key '" + where + "." + key + "' expects " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x)) throw DeckError("key '" + where + "." + key + "' has a non-finite number");
  return v;
}

inline double number(const Teuchos::ParameterList& l, const std::string& key, const std::string& where) {
  if (!l.isParameter(key)) throw DeckError("key '" + where + "." + key + "' is missing: expected a number");
  const auto& e = l.getEntry(key);
  if (e.isType<double>()) return Teuchos::getValue<double>(e);
  if (e.isType<int>()) return Teuchos::getValue<int>(e);
  throw DeckError("key '" + where + "." + key + "' expects a number");
}

inline void checkKeys(const Teuchos::ParameterList& l, const std::string& where, const std::vector<std::string>& allowed) {
  for (auto it = l.begin(); it != l.end(); ++it) {
    const std::string& k = l.name(it);
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      const std::string near = closestMatch(k, allowed);
      throw DeckError("unknown key '" + where + "." + k + "'" + (near.empty() ? "" : " (did you mean '" + where + "." + near + "'?)"));
    }
  }
}

}  // namespace Detail

/// The rows of the text file `path`, each `columns` (<= 4) finite numbers (blank lines and lines
/// starting with # skipped); a DeckError naming `key` if it cannot be read or a row is not that.
inline std::vector<std::array<double, 4>> readNumberRows(const std::string& path, const std::string& key, int columns) {
  std::ifstream in(path);
  if (!in) throw DeckError("key '" + key + "': cannot read '" + path + "'");
  std::vector<std::array<double, 4>> rows;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream row(line);
    std::array<double, 4> v{};
    for (int k = 0; k < columns; ++k)
      if (!(row >> v[k]) || !std::isfinite(v[k]))
        throw DeckError("key '" + key + "': line " + std::to_string(lineno) + " of '" + path + "' is not " + std::to_string(columns) + " numbers");
    rows.push_back(v);
  }
  return rows;
}

/// The solids of `list` (each entry one solid, or a file of spheres), in a Dim-dimensional scene.
inline std::vector<Solid> parseSolids(const Teuchos::ParameterList& list, int dim, const std::string& prefix = "solids") {
  using namespace Detail;
  std::vector<Solid> out;
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string name = list.name(it), where = prefix + "." + name;
    if (!list.entry(it).isList()) throw DeckError("key '" + where + "' expects a map with a type (plane, box, circle, cylinder, sphere, spheres_file)");
    const auto& l = Teuchos::getValue<Teuchos::ParameterList>(list.entry(it));
    if (!l.isType<std::string>("type")) throw DeckError("key '" + where + ".type' is missing: plane, box, circle, cylinder, sphere or spheres_file");
    const std::string type = l.get<std::string>("type");
    Solid s;
    if (l.isParameter("velocity")) {
      const auto v = numberList(l, "velocity", where, dim);
      for (int d = 0; d < dim; ++d) s.velocity[d] = v[d];
    }
    if (l.isParameter("slip")) {
      s.slip = number(l, "slip", where);
      if (s.slip < 0.0) throw DeckError("key '" + where + ".slip' must be >= 0 (Robin beta; leave it out for no-slip)");
    }
    auto copy = [&](double* to, const std::vector<double>& v) {
      for (int d = 0; d < dim; ++d) to[d] = v[d];
    };
    if (type == "plane") {
      checkKeys(l, where, {"type", "point", "normal", "velocity", "slip"});
      s.type = Solid::Plane;
      copy(s.a, numberList(l, "point", where, dim));
      auto n = numberList(l, "normal", where, dim);
      double norm = 0.0;
      for (double x : n) norm += x * x;
      if (norm == 0.0) throw DeckError("key '" + where + ".normal' must not be zero (it points into the fluid)");
      for (auto& x : n) x /= std::sqrt(norm);
      copy(s.b, n);
    } else if (type == "box") {
      checkKeys(l, where, {"type", "lo", "hi", "velocity", "slip"});
      s.type = Solid::BoxSolid;
      copy(s.a, numberList(l, "lo", where, dim));
      copy(s.b, numberList(l, "hi", where, dim));
      for (int d = 0; d < dim; ++d)
        if (!(s.b[d] > s.a[d])) throw DeckError("key '" + where + "': hi must exceed lo in every direction");
    } else if (type == "circle" || type == "sphere" || type == "cylinder") {
      const bool cyl3 = type == "cylinder" && dim == 3;
      if ((type == "circle" && dim != 2) || (type == "sphere" && dim != 3))
        throw DeckError("key '" + where + ".type': " + type + " needs a " + (type == "circle" ? "2D" : "3D") + " scene");
      checkKeys(l, where,
                cyl3 ? std::vector<std::string>{"type", "center", "radius", "axis", "velocity", "slip"}
                     : std::vector<std::string>{"type", "center", "radius", "velocity", "slip"});
      s.type = type == "sphere" ? Solid::Sphere : Solid::Cylinder;
      copy(s.a, numberList(l, "center", where, dim));
      s.radius = number(l, "radius", where);
      if (!(s.radius > 0.0)) throw DeckError("key '" + where + ".radius' must be > 0");
      if (cyl3) {
        auto a = numberList(l, "axis", where, 3);
        const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        if (norm == 0.0) throw DeckError("key '" + where + ".axis' must not be zero");
        for (int d = 0; d < 3; ++d) s.b[d] = a[d] / norm;
      }
    } else if (type == "spheres_file") {
      checkKeys(l, where, {"type", "path", "velocity", "slip"});
      if (!l.isType<std::string>("path")) throw DeckError("key '" + where + ".path' is missing: a text file with one sphere per line (x y [z] radius)");
      const std::string path = l.get<std::string>("path");
      int count = 0;
      for (const auto& v : readNumberRows(path, where + ".path", dim + 1)) {
        if (!(v[dim] > 0.0)) throw DeckError("key '" + where + ".path': sphere " + std::to_string(count + 1) + " of '" + path + "' has a radius <= 0");
        Solid b = s;
        b.type = dim == 3 ? Solid::Sphere : Solid::Cylinder;
        for (int d = 0; d < dim; ++d) b.a[d] = v[d];
        b.radius = v[dim];
        out.push_back(b);
        ++count;
      }
      if (count == 0) throw DeckError("key '" + where + ".path': '" + path + "' holds no spheres");
      continue;
    } else {
      throw DeckError("key '" + where + ".type' must be plane, box, circle, cylinder, sphere or spheres_file, got '" + type + "'");
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace Isph
