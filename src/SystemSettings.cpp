// SPDX-License-Identifier: BSD-3-Clause
// The deck's solver settings of one implicit system, checked (kept apart from LinearSystems.cpp:
// no Tpetra, Belos or MueLu header is needed to read them).
#include "LinearSystems.hpp"
#include <stdexcept>
#include <string>

namespace Isph {

const Choices<KrylovSolver>& krylovSolvers() {
  static const Choices<KrylovSolver> c{{"GMRES", KrylovSolver::GMRES}, {"CG", KrylovSolver::CG}};
  return c;
}
const Choices<PreconditionerReuse>& preconditionerReuses() {
  static const Choices<PreconditionerReuse> c{
      {"refresh", PreconditionerReuse::Refresh}, {"keep", PreconditionerReuse::Keep}, {"rebuild", PreconditionerReuse::Rebuild}};
  return c;
}

const Choices<PreconditionerType>& preconditionerTypes() {
  static const Choices<PreconditionerType> c{{"amg", PreconditionerType::Amg}, {"chebyshev", PreconditionerType::Chebyshev}};
  return c;
}

void setCoarsestOnOneRank(Teuchos::ParameterList& muelu) {
  // Amesos2's KLU2 in Trilinos 13.2 solves a matrix distributed over (or merely held in a
  // communicator of) more than one rank wrongly: relative residual 0.18-0.64 on 2 and 4 ranks,
  // 1e-13 on one (README "The coarse solve on more than one rank"); it made the Poisson
  // iterations grow with the rank count. A level with fewer than 800 rows per rank goes onto
  // fewer ranks, the coarsest (<= coarse: max size rows) onto one, in a communicator of its own.
  muelu.set("repartition: enable", true);
  muelu.set("repartition: start level", 1);
  muelu.set("repartition: min rows per proc", 800);
  muelu.set("repartition: use subcommunicators", true);
  muelu.set("repartition: partitioner", std::string("zoltan2"));
}

SystemSettings systemSettings(const std::string& name, const Teuchos::ParameterList& p) {
  SystemSettings s;
  s.solver = choose("solver." + name + ".solver", p.get<std::string>("solver"), krylovSolvers());
  s.reuse = choose("solver." + name + ".preconditioner.reuse", p.sublist("preconditioner").get<std::string>("reuse"), preconditionerReuses());
  if (p.sublist("preconditioner").isParameter("type"))
    s.type = choose("solver." + name + ".preconditioner.type", p.sublist("preconditioner").get<std::string>("type"), preconditionerTypes());
  s.belos = p.sublist("Belos");
  s.muelu = p.sublist("MueLu");
  if (s.reuse == PreconditionerReuse::Refresh) {  // the fine pattern changes every step: nothing symbolic of it may be kept
    const std::string t = s.muelu.get<std::string>("reuse: type", "RAP");
    if (t != "RAP")  // tP keeps the prolongator's pattern and fails on the next step's graph (measured)
      throw std::invalid_argument("solver." + name + ".MueLu.reuse: type is '" + t +
                                  "': with preconditioner.reuse refresh it must be RAP (coarse levels kept, fine smoother on the new matrix), since "
                                  "the pattern changes every step");
  }
  if (p.sublist("preconditioner").isParameter("filter")) {
    s.filter = p.sublist("preconditioner").get<double>("filter");
    if (!(s.filter >= 0.0 && s.filter < 1.0))
      throw std::invalid_argument("solver." + name + ".preconditioner.filter is " + std::to_string(s.filter) +
                                  ": it must be in [0, 1) (0: the preconditioner on the matrix itself)");
  }
  const Teuchos::ParameterList& pre = p.sublist("preconditioner");
  if (pre.isParameter("refresh_every")) {
    s.refresh_every = pre.get<int>("refresh_every");
    const std::string key = "solver." + name + ".preconditioner.refresh_every is " + std::to_string(s.refresh_every);
    if (s.refresh_every < 1) throw std::invalid_argument(key + ": it must be >= 1 (1: a refresh before every solve)");
    if (s.refresh_every > 1 && !(s.filter > 0.0 && s.reuse == PreconditionerReuse::Refresh))
      throw std::invalid_argument(key + ": > 1 needs preconditioner.reuse refresh and preconditioner.filter > 0 (the hierarchy applied between refreshes "
                                        "keeps the filtered matrix it was built on; the full matrix's storage is refilled every step)");
  }
  if (s.type == PreconditionerType::Amg && parameterOr(s.muelu, "repartition: enable", false) &&
      parameterOr<std::string>(s.muelu, "coarse: type", "") == "KLU2") {  // the coarsest level on one rank (setCoarsestOnOneRank)
    const int coarse = parameterOr(s.muelu, "coarse: max size", 2000), per_rank = parameterOr(s.muelu, "repartition: min rows per proc", 800);
    if (coarse >= per_rank)
      throw std::invalid_argument("solver." + name + ".MueLu.coarse: max size is " + std::to_string(coarse) +
                                  ": with KLU2 and repartitioning it must be below repartition: min rows per proc (" + std::to_string(per_rank) +
                                  "), so that the coarsest level goes onto one rank (KLU2 of Trilinos 13.2 solves a matrix across ranks wrongly); "
                                  "raise that one too");
  }
  if (s.type == PreconditionerType::Chebyshev) {  // MueLu's one level is its "coarse" solver: a Chebyshev smoother
    s.muelu.set("max levels", 1);
    s.muelu.set("coarse: type", std::string("CHEBYSHEV"));
    // its largest eigenvalue from 3 power iterations unless the deck says otherwise: Ifpack2's 10
    // cost more than the solve (bench_3d, 216k: setup/solve 0.56 -> 0.20, same iterations)
    Teuchos::ParameterList& coarse = s.muelu.sublist("coarse: params");
    if (!coarse.isParameter("chebyshev: eigenvalue max iterations")) coarse.set("chebyshev: eigenvalue max iterations", 3);
  }
  return s;
}

}  // namespace Isph
