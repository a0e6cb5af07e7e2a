#pragma once
// The finite-horizon Riccati solvers by name: one registration serves every
// size the toolkit solves at, Dynamic x Dynamic (riccati_accuracy, riccati_solve,
// the typed tests) and 6 x 3 (the quadrotor subsystems in the SDDRE loop).
//
//   registry.add(name, description, dynamic_factory)
//       a solver written for any size (a DynamicRiccatiSolver): the 6 x 3 loop
//       gets it through DynamicSizeAdapter (copies in and out of preallocated
//       dynamic matrices; its cost: bench_riccati_core's adapter-overhead/* and
//       adapter/* rows, bench/README.md);
//   registry.add(name, description, dynamic_factory, subsystem_factory), or
//   registry.add_template<S>(name, description, []<class Solver>(const
//       RiccatiSolverOptions& o) { return std::make_unique<Solver>(o); })
//       a solver written as a template (class S<N, M>): each size gets its own
//       instantiation (fixed-size, allocation-free at 6 x 3);
//   registry.create<DynamicRiccatiSolver>(name, options),
//   registry.create<SubsystemRiccatiSolver>(name, options)
//       the solver at that size; UnknownNameError lists the valid names and
//       suggests the nearest one.
// The contract a solver must satisfy is solvers/riccati/README.md.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "solvers/common/registry.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"

namespace qsddre::riccati {

/// Serves a dynamic-size solver at the fixed size N x M: the problem is
/// copied into dynamic matrices allocated once (at construction), the inner
/// solver's result (K, status, diagnostics, message) copied back.
template <int N, int M>
class DynamicSizeAdapter final : public FiniteHorizonRiccatiSolver<N, M> {
 public:
  using Base = FiniteHorizonRiccatiSolver<N, M>;
  using typename Base::Problem;
  using typename Base::Result;

  explicit DynamicSizeAdapter(std::unique_ptr<DynamicRiccatiSolver> inner);
  [[nodiscard]] std::string_view name() const override { return inner_->name(); }
  void reset() override { inner_->reset(); }
  [[nodiscard]] const DynamicRiccatiSolver& inner() const { return *inner_; }

 protected:
  void do_solve(const Problem& problem, double horizon_s, Result& result) override;

 private:
  std::unique_ptr<DynamicRiccatiSolver> inner_;
  DynamicProblem problem_;
};

class RiccatiSolverRegistry {
 public:
  template <class Solver>
  using Factory = std::function<std::unique_ptr<Solver>(const RiccatiSolverOptions&)>;

  explicit RiccatiSolverRegistry(std::string kind) : dynamic_(kind), subsystem_(std::move(kind)) {}

  /// A solver written for any size; served at 6 x 3 by DynamicSizeAdapter.
  void add(std::string name, std::string description, Factory<DynamicRiccatiSolver> dynamic_factory);
  /// A solver with its own 6 x 3 instantiation (a template solver).
  void add(std::string name, std::string description, Factory<DynamicRiccatiSolver> dynamic_factory,
           Factory<SubsystemRiccatiSolver> subsystem_factory);
  /// add(name, description, make<S<Dynamic, Dynamic>>, make<S<6, 3>>) for a
  /// template solver S; make is a lambda templated on the solver class.
  template <template <int, int> class S, class Make>
  void add_template(std::string name, std::string description, Make make) {
    add(
        std::move(name), std::move(description),
        [make](const RiccatiSolverOptions& o) -> std::unique_ptr<DynamicRiccatiSolver> {
          return make.template operator()<S<Eigen::Dynamic, Eigen::Dynamic>>(o);
        },
        [make](const RiccatiSolverOptions& o) -> std::unique_ptr<SubsystemRiccatiSolver> {
          return make.template operator()<S<6, 3>>(o);
        });
  }

  /// The solver registered under name at the size of Solver
  /// (DynamicRiccatiSolver or SubsystemRiccatiSolver).
  template <class Solver>
  [[nodiscard]] std::unique_ptr<Solver> create(std::string_view name, const RiccatiSolverOptions& options = {}) const {
    if constexpr (std::is_same_v<Solver, SubsystemRiccatiSolver>)
      return subsystem_.create(name, options);
    else
      return dynamic_.create(name, options);
  }

  [[nodiscard]] bool contains(std::string_view name) const { return dynamic_.contains(name); }
  [[nodiscard]] std::vector<std::string> names() const { return dynamic_.names(); }
  [[nodiscard]] const std::string& description(std::string_view name) const { return dynamic_.description(name); }
  [[nodiscard]] std::string joined_names(std::string_view separator = ", ") const {
    return dynamic_.joined_names(separator);
  }
  [[nodiscard]] std::string unknown_name_message(std::string_view name) const {
    return dynamic_.unknown_name_message(name);
  }
  [[nodiscard]] const std::string& kind() const { return dynamic_.kind(); }

  /// Declares the options solver `name` honours: RiccatiSolverOptions field
  /// names, or its own keys (read from options.extra). --solver-option and a
  /// scenario's solver_options accept only declared keys (solver_options.hpp).
  void declare_options(std::string_view name, std::vector<std::string> keys);
  /// The declared option keys of `name`, sorted (none declared: empty).
  [[nodiscard]] std::vector<std::string> option_keys(std::string_view name) const;

 private:
  Registry<DynamicRiccatiSolver, RiccatiSolverOptions> dynamic_;
  Registry<SubsystemRiccatiSolver, RiccatiSolverOptions> subsystem_;
  std::map<std::string, std::vector<std::string>, std::less<>> option_keys_;
};

/// The registry with every built-in solver already added; add() your own.
RiccatiSolverRegistry& riccati_solver_registry();

extern template class DynamicSizeAdapter<6, 3>;

}  // namespace qsddre::riccati
