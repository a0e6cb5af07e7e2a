// The Riccati solver registries. A new built-in solver is one class plus one
// registration line in add_builtins() below.
#include "solvers/riccati/finite_horizon_solver.hpp"

namespace qsddre::riccati {
namespace {

template <int N, int M>
void add_builtins(RiccatiSolverRegistry<N, M>& registry) {
  (void)registry;  // built-in solvers are registered here
}

}  // namespace

template <int N, int M>
RiccatiSolverRegistry<N, M>& riccati_solver_registry() {
  static RiccatiSolverRegistry<N, M> registry = [] {
    RiccatiSolverRegistry<N, M> r("riccati solver");
    add_builtins(r);
    return r;
  }();
  return registry;
}

template RiccatiSolverRegistry<Eigen::Dynamic, Eigen::Dynamic>& riccati_solver_registry();
template RiccatiSolverRegistry<6, 3>& riccati_solver_registry();

}  // namespace qsddre::riccati
