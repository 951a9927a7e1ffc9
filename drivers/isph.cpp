// SPDX-License-Identifier: BSD-3-Clause
// isph DECK.yaml [--set key=value ...] [--output DIR] | isph --help
#include "Scene.hpp"
#include <Kokkos_Core.hpp>
#include <src/Deck.hpp>
#include <cstdio>
#include <malloc.h>
#include <iostream>
#include <vector>

namespace {

const char* usage = "usage: isph DECK.yaml [--set key=value ...] [--output DIR] [--restart CHECKPOINT.h5]\n       isph --help\n";

void printHelp() {
  std::printf("%s\nScenes (the deck's `scene` key) and their keys; --set takes the same keys, sublists joined by '.':\n", usage);
  for (const auto& [name, make] : Isph::sceneRegistry()) {
    const auto scene = make();
    std::printf("\nscene: %s — %s\n%s", name.c_str(), scene->description().c_str(), Isph::describeDeck(scene->validParameters()).c_str());
  }
}

int run(int argc, char** argv, int rank) {
  Isph::RunOptions options;
  std::vector<std::string> sets;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--set" || arg == "--output" || arg == "--restart") {
      if (a + 1 >= argc) throw Isph::DeckError(arg + " needs a value");
      (arg == "--set" ? sets.emplace_back() : arg == "--output" ? options.output_dir : options.restart) = argv[++a];
    } else if (arg.rfind("--set=", 0) == 0) {
      sets.push_back(arg.substr(6));
    } else if (arg.rfind("--", 0) == 0) {
      throw Isph::DeckError("unknown option '" + arg + "'\n" + usage);
    } else if (options.deck_path.empty()) {
      options.deck_path = arg;
    } else {
      throw Isph::DeckError("more than one deck given ('" + options.deck_path + "', '" + arg + "')\n" + usage);
    }
  }
  if (options.deck_path.empty()) throw Isph::DeckError(std::string("no deck given\n") + usage);
  const Teuchos::ParameterList user = Isph::readDeckFile(options.deck_path);
  if (!user.isParameter("scene") || !user.isType<std::string>("scene"))
    throw Isph::DeckError("deck '" + options.deck_path + "' has no `scene: NAME` key; run isph --help for the scenes");
  const std::string name = user.get<std::string>("scene");
  const auto& registry = Isph::sceneRegistry();
  const auto it = registry.find(name);
  if (it == registry.end()) {
    std::vector<std::string> names;
    for (const auto& kv : registry) names.push_back(kv.first);
    const std::string near = Isph::closestMatch(name, names);
    throw Isph::DeckError("unknown scene '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  const auto scene = it->second();
  Teuchos::ParameterList deck = Isph::resolveDeck(user, scene->validParameters(), scene->freeSublists());
  for (const auto& s : sets) Isph::applySetting(deck, s, scene->freeSublists());
  return scene->run(MPI_COMM_WORLD, deck, options);
}

}  // namespace

int main(int argc, char** argv) {
  // Large blocks from the heap, not from mmap: glibc returns every freed block above 32 MB to
  // the system, so each neighbour rebuild and each multigrid setup would fault its arrays in
  // page by page again (measured: a fifth of the 3D step's time). Freed memory is kept for reuse.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  for (int a = 1; a < argc; ++a) {  // before Kokkos, which would answer --help itself
    const std::string arg = argv[a];
    if (arg == "--help" || arg == "-h") {
      if (rank == 0) printHelp();
      MPI_Finalize();
      return 0;
    }
  }
  int code = 0;
  {
    Kokkos::ScopeGuard kokkos(argc, argv);
    try {
      code = run(argc, argv, rank);
    } catch (const Isph::DeckError& e) {
      if (rank == 0) std::cerr << "isph: error: " << e.what() << "\n";
      code = 2;
    } catch (const std::exception& e) {
      std::cerr << "isph: error on rank " << rank << ": " << e.what() << "\n";
      MPI_Abort(MPI_COMM_WORLD, 3);  // one rank failing alone must not hang the others
    }
  }
  MPI_Finalize();
  return code;
}
