// SPDX-License-Identifier: BSD-3-Clause
// Diagnostic (not a test): does this Trilinos' Amesos2 KLU2 solve a matrix held by the ranks it
// runs on? Builds a nonsymmetric tridiagonal matrix (2.5 on the diagonal, -1 below, -1.2 above;
// or reads a MatrixMarket file) spread over the ranks, solves A x = b for a random b with KLU2
// and prints ||b - A x|| / ||b||. Debian's Trilinos 13.2 gives 4e-16 on one rank and 0.64 on two
// (README, "the coarse solve on more than one rank"): why the decks put MueLu's coarsest level on
// one rank of its own communicator (setCoarsestOnOneRank).
//   mpirun -np P amesos2_klu2 [--rows N | --file A.mtx]
#include <Amesos2.hpp>
#include <MatrixMarket_Tpetra.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {
using Matrix = Tpetra::CrsMatrix<double, int, long long>;
using Vectors = Tpetra::MultiVector<double, int, long long>;
using Map = Tpetra::Map<int, long long>;

Teuchos::RCP<Matrix> tridiagonal(long long rows, const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  auto map = Teuchos::rcp(new Map(rows, 0, comm));
  auto A = Teuchos::rcp(new Matrix(map, 3));
  for (size_t k = 0; k < map->getNodeNumElements(); ++k) {
    const long long r = map->getGlobalElement(k);
    std::vector<long long> cols;
    std::vector<double> vals;
    if (r > 0) cols.push_back(r - 1), vals.push_back(-1.0);
    cols.push_back(r), vals.push_back(2.5);
    if (r + 1 < rows) cols.push_back(r + 1), vals.push_back(-1.2);
    A->insertGlobalValues(r, Teuchos::ArrayView<const long long>(cols), Teuchos::ArrayView<const double>(vals));
  }
  A->fillComplete();
  return A;
}
}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard tpetra(&argc, &argv);
  long long rows = 100;
  std::string file;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--rows") && a + 1 < argc)
      rows = std::atoll(argv[++a]);
    else if (!std::strcmp(argv[a], "--file") && a + 1 < argc)
      file = argv[++a];
    else {
      std::fprintf(stderr, "usage: amesos2_klu2 [--rows N | --file A.mtx]\n");
      return 2;
    }
  }
  auto comm = Tpetra::getDefaultComm();
  const Teuchos::RCP<Matrix> A = file.empty() ? tridiagonal(rows, comm) : Tpetra::MatrixMarket::Reader<Matrix>::readSparseFile(file, comm);
  Vectors b(A->getRangeMap(), 1), x(A->getDomainMap(), 1), r(A->getRangeMap(), 1);
  b.randomize();
  auto solver = Amesos2::create<Matrix, Vectors>("klu2", A, Teuchos::rcpFromRef(x), Teuchos::rcpFromRef(b));
  solver->symbolicFactorization().numericFactorization().solve();
  A->apply(x, r);
  r.update(1.0, b, -1.0);
  std::vector<double> rn(1), bn(1);
  r.norm2(rn);
  b.norm2(bn);
  if (comm->getRank() == 0)
    std::printf("KLU2 on %d rank(s), %lld rows: relative residual %.3e\n", comm->getSize(), static_cast<long long>(A->getGlobalNumRows()), rn[0] / bn[0]);
  return 0;
}
