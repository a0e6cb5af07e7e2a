// Prints "type sizeof alignof" for the public types whose layout a consumer
// and the library must agree on. Built twice (tests/solvers/kernels/
// CMakeLists.txt), as a consumer of qsddre::headers: with the project's flags
// and with -mavx2 -mfma; check_abi_layout.cmake runs both and requires the
// same lines. Eigen's default alignment follows the ISA flags (16 bytes at
// SSE2, 32 under -mavx2: SubsystemProblem 1088 -> 1120 bytes); qsddre::headers
// pins it to 16 (EIGEN_MAX_ALIGN_BYTES), which this test holds. With
// --cpu-runs-avx2-fma it prints yes or no instead (whether this CPU can run
// the -mavx2 -mfma build).
#include <cstdio>
#include <cstring>

#include "models/control/sddre_controller.hpp"
#include "models/control/sddre_options.hpp"
#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/care/sign_function_care.hpp"
#include "solvers/riccati/finite_horizon/backward_integration_solver.hpp"
#include "solvers/riccati/finite_horizon/care_root_tracker.hpp"
#include "solvers/riccati/finite_horizon/closed_form_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/finite_horizon/reference_solution.hpp"
#include "solvers/riccati/finite_horizon/riccati_solve_stats.hpp"
#include "solvers/riccati/finite_horizon/riccati_solver_options.hpp"
#include "solvers/riccati/finite_horizon/state_transition_solver.hpp"
#include "solvers/riccati/finite_horizon/steady_state_riccati_solver.hpp"

namespace qr = qsddre::riccati;

#define QSDDRE_PRINT_LAYOUT(...) std::printf("%s %zu %zu\n", #__VA_ARGS__, sizeof(__VA_ARGS__), alignof(__VA_ARGS__))

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--cpu-runs-avx2-fma") == 0) {
#if defined(__x86_64__)
    __builtin_cpu_init();
    std::puts(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? "yes" : "no");
#else
    std::puts("no");
#endif
    return 0;
  }
  // The largest alignment Eigen assumes for fixed-size members and for
  // dynamic (heap) storage.
  std::printf("EIGEN_MAX_STATIC_ALIGN_BYTES %d\nEIGEN_MAX_ALIGN_BYTES %d\n", EIGEN_MAX_STATIC_ALIGN_BYTES,
              EIGEN_MAX_ALIGN_BYTES);
  QSDDRE_PRINT_LAYOUT(qr::SubsystemProblem);
  QSDDRE_PRINT_LAYOUT(qr::DynamicProblem);
  QSDDRE_PRINT_LAYOUT(qr::RiccatiResult<6>);
  QSDDRE_PRINT_LAYOUT(qr::RiccatiResult<Eigen::Dynamic>);
  QSDDRE_PRINT_LAYOUT(qr::RiccatiDiagnostics);
  QSDDRE_PRINT_LAYOUT(qr::RiccatiCounters);
  QSDDRE_PRINT_LAYOUT(qr::RiccatiSolveStats);
  QSDDRE_PRINT_LAYOUT(qr::RiccatiSolverOptions);
  QSDDRE_PRINT_LAYOUT(qr::BackwardIntegrationOptions);
  QSDDRE_PRINT_LAYOUT(qr::StateTransitionSteppedOptions);
  QSDDRE_PRINT_LAYOUT(qr::CareOptions);
  QSDDRE_PRINT_LAYOUT(qr::CareReport);
  QSDDRE_PRINT_LAYOUT(qr::SignCareReport);
  QSDDRE_PRINT_LAYOUT(qr::SignFunctionCare<6>);
  QSDDRE_PRINT_LAYOUT(qr::ReferenceSolution);
  QSDDRE_PRINT_LAYOUT(qr::CareRootTracker<6, 3>);
  QSDDRE_PRINT_LAYOUT(qr::ClosedFormHardness);
  QSDDRE_PRINT_LAYOUT(qr::SubsystemRiccatiSolver);
  QSDDRE_PRINT_LAYOUT(qr::ClosedFormRiccatiSolver<6, 3>);
  QSDDRE_PRINT_LAYOUT(qr::StateTransitionSolver<6, 3>);
  QSDDRE_PRINT_LAYOUT(qr::SteadyStateRiccatiSolver<6, 3>);
  QSDDRE_PRINT_LAYOUT(qr::BackwardIntegrationSolver<6, 3>);
  QSDDRE_PRINT_LAYOUT(qsddre::control::SddreOptions);
  QSDDRE_PRINT_LAYOUT(qsddre::control::SddreController);
  return 0;
}
