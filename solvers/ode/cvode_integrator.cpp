// SUNDIALS CVODE wrapped once, in RAII; see cvode_integrator.hpp.
#include "solvers/ode/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>

namespace qsddre::ode {
namespace {

// CVodeGetReturnFlagName returns a malloc'd string the caller must free.
std::string flag_name(int flag) {
  char* raw = CVodeGetReturnFlagName(flag);
  std::string name = raw != nullptr ? raw : "unknown flag";
  std::free(raw);
  return name;
}

// Set-up calls must succeed; a failure there is a broken installation or a
// programmer error, not a numerical outcome.
void require(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string("cvode: ") + call + " failed with " + flag_name(flag));
}

template <class T>
T* require_ptr(T* ptr, const char* call) {
  if (ptr == nullptr) throw std::runtime_error(std::string("cvode: ") + call + " returned null");
  return ptr;
}

struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinearSolverDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct CvodeMemDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

}  // namespace

/// Everything SUNDIALS owns for one dimension. Members are destroyed in
/// reverse order: CVODE memory first, the context last.
struct CvodeIntegrator::Workspace {
  Workspace(Eigen::Index dimension, const IntegratorOptions& options);

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data);
  static void error_handler(int error_code, const char* module, const char* function, char* message, void* user_data);

  Eigen::Index dimension;
  std::unique_ptr<_SUNContext, ContextDeleter> context;
  std::unique_ptr<_generic_N_Vector, VectorDeleter> state;
  std::unique_ptr<_generic_SUNMatrix, MatrixDeleter> jacobian;
  std::unique_ptr<_generic_SUNLinearSolver, LinearSolverDeleter> linear_solver;
  std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter> nonlinear_solver;
  std::unique_ptr<void, CvodeMemDeleter> memory;

  // Per call:
  const OdeSystem* system = nullptr;
  bool non_finite_rhs = false;
  double non_finite_rhs_t = 0.0;
  std::exception_ptr rhs_exception;
  std::string last_error;  ///< CVODE's own error text of the current call
  long creations = 0;
};

CvodeIntegrator::Workspace::Workspace(Eigen::Index n, const IntegratorOptions& options) : dimension(n) {
  SUNContext raw_context = nullptr;
  require(SUNContext_Create(nullptr, &raw_context), "SUNContext_Create");
  context.reset(raw_context);
  state.reset(require_ptr(N_VNew_Serial(static_cast<sunindextype>(n), raw_context), "N_VNew_Serial"));
  N_VConst(0.0, state.get());
  const int lmm = options.cvode_method == CvodeMethod::Bdf ? CV_BDF : CV_ADAMS;
  memory.reset(require_ptr(CVodeCreate(lmm, raw_context), "CVodeCreate"));
  void* mem = memory.get();
  require(CVodeSetErrHandlerFn(mem, &Workspace::error_handler, this), "CVodeSetErrHandlerFn");
  require(CVodeInit(mem, &Workspace::rhs, 0.0, state.get()), "CVodeInit");
  require(CVodeSStolerances(mem, options.relative_tolerance, options.absolute_tolerance), "CVodeSStolerances");
  require(CVodeSetUserData(mem, this), "CVodeSetUserData");
  require(CVodeSetMaxNumSteps(mem, options.max_steps), "CVodeSetMaxNumSteps");
  if (options.max_step_s > 0.0) require(CVodeSetMaxStep(mem, options.max_step_s), "CVodeSetMaxStep");
  if (options.cvode_method == CvodeMethod::Bdf) {
    // Stiff: Newton iteration (CVODE's default) with a dense direct solve.
    const auto size = static_cast<sunindextype>(n);
    jacobian.reset(require_ptr(SUNDenseMatrix(size, size, raw_context), "SUNDenseMatrix"));
    linear_solver.reset(require_ptr(SUNLinSol_Dense(state.get(), jacobian.get(), raw_context), "SUNLinSol_Dense"));
    require(CVodeSetLinearSolver(mem, linear_solver.get(), jacobian.get()), "CVodeSetLinearSolver");
  } else {
    // Non-stiff: fixed-point iteration, no Jacobian, no Anderson acceleration.
    nonlinear_solver.reset(
        require_ptr(SUNNonlinSol_FixedPoint(state.get(), 0, raw_context), "SUNNonlinSol_FixedPoint"));
    require(CVodeSetNonlinearSolver(mem, nonlinear_solver.get()), "CVodeSetNonlinearSolver");
  }
}

int CvodeIntegrator::Workspace::rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& ws = *static_cast<Workspace*>(user_data);
  const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), ws.dimension);
  Eigen::Map<Eigen::VectorXd> dxdt(N_VGetArrayPointer(ydot), ws.dimension);
  try {
    ws.system->rhs(t, x, dxdt);
  } catch (...) {
    // Exceptions must not cross the C library; rethrown after CVode returns.
    ws.rhs_exception = std::current_exception();
    return -1;
  }
  if (!dxdt.allFinite()) {
    // Unrecoverable: f undefined at a state means the model is, and a
    // recoverable flag only makes CVODE creep up to the point in ever smaller
    // steps until mxstep. CVode returns CV_UNREC_RHSFUNC_ERR at once.
    ws.non_finite_rhs = true;
    ws.non_finite_rhs_t = t;
    return -1;
  }
  return 0;
}

void CvodeIntegrator::Workspace::error_handler(int error_code, const char* module, const char* function, char* message,
                                               void* user_data) {
  if (error_code == CV_WARNING) return;  // warnings are not failures; library code never prints
  auto& ws = *static_cast<Workspace*>(user_data);
  ws.last_error = std::string(module) + "/" + function + ": " + message;
}

CvodeIntegrator::CvodeIntegrator(const IntegratorOptions& options) : options_(options) {
  if (!(options.relative_tolerance > 0.0) || !(options.absolute_tolerance > 0.0))
    throw std::invalid_argument("cvode: relative_tolerance and absolute_tolerance must be positive, got " +
                                std::to_string(options.relative_tolerance) + " and " +
                                std::to_string(options.absolute_tolerance));
  if (options.max_steps <= 0)
    throw std::invalid_argument("cvode: max_steps must be positive, got " + std::to_string(options.max_steps));
  if (!(options.max_step_s >= 0.0))
    throw std::invalid_argument("cvode: max_step_s must be >= 0 (0 = no limit), got " +
                                std::to_string(options.max_step_s));
}

CvodeIntegrator::~CvodeIntegrator() = default;

long CvodeIntegrator::memory_creations() const {
  return workspace_ ? workspace_->creations : 0;
}

namespace {

IntegratorStatus status_of(int flag, bool non_finite_rhs) {
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      return IntegratorStatus::TooMuchWork;
    case CV_TOO_MUCH_ACC:
    case CV_ERR_FAILURE:
      return IntegratorStatus::ErrorTestFailure;
    case CV_CONV_FAILURE:
    case CV_NLS_FAIL:
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL:
      return non_finite_rhs ? IntegratorStatus::NonFiniteState : IntegratorStatus::ConvergenceFailure;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
      return non_finite_rhs ? IntegratorStatus::NonFiniteState : IntegratorStatus::SolverFailure;
    default:
      return IntegratorStatus::SolverFailure;
  }
}

long counter(int (*getter)(void*, long*), void* mem) {
  long value = 0;
  return getter(mem, &value) == CV_SUCCESS ? value : 0;  // absent module (e.g. no linear solver): 0
}

}  // namespace

IntegrationResult CvodeIntegrator::do_integrate(const OdeSystem& system, double t0, double t1,
                                                Eigen::Ref<Eigen::VectorXd> x) {
  if (!workspace_ || workspace_->dimension != x.size()) {
    const long creations = memory_creations();
    workspace_.reset();  // free the old SUNDIALS objects before creating new ones
    workspace_ = std::make_unique<Workspace>(x.size(), options_);
    workspace_->creations = creations + 1;
  }
  Workspace& ws = *workspace_;
  ws.system = &system;
  ws.non_finite_rhs = false;
  ws.rhs_exception = nullptr;
  ws.last_error.clear();
  void* mem = ws.memory.get();
  Eigen::Map<Eigen::VectorXd> y(N_VGetArrayPointer(ws.state.get()), x.size());
  y = x;

  IntegrationResult result;
  auto fail = [&](IntegratorStatus status, const std::string& call, int flag) {
    std::ostringstream os;
    os << "cvode: " << call << " returned " << flag_name(flag) << " (" << flag << ")";
    if (status == IntegratorStatus::NonFiniteState)
      os << "; the right-hand side was non-finite at t = " << ws.non_finite_rhs_t;
    if (!ws.last_error.empty()) os << "; " << ws.last_error;
    result.status = status;
    result.message = os.str();
  };
  int flag = CVodeReInit(mem, t0, ws.state.get());
  if (flag < 0) {
    fail(IntegratorStatus::SolverFailure, "CVodeReInit", flag);
    return result;
  }
  flag = CVodeSetStopTime(mem, t1);
  if (flag < 0) {
    fail(IntegratorStatus::SolverFailure, "CVodeSetStopTime", flag);
    return result;
  }
  realtype t_reached = t0;
  flag = CVode(mem, t1, ws.state.get(), &t_reached, CV_NORMAL);
  if (ws.rhs_exception) std::rethrow_exception(ws.rhs_exception);

  result.stats.steps = counter(&CVodeGetNumSteps, mem);
  // Every evaluation of f: the integrator's plus the difference-quotient Jacobian's.
  result.stats.rhs_evaluations = counter(&CVodeGetNumRhsEvals, mem) + counter(&CVodeGetNumLinRhsEvals, mem);
  result.stats.error_test_failures = counter(&CVodeGetNumErrTestFails, mem);
  result.stats.jacobian_evaluations = counter(&CVodeGetNumJacEvals, mem);
  result.stats.nonlinear_iterations = counter(&CVodeGetNumNonlinSolvIters, mem);

  if (flag < 0) {
    fail(status_of(flag, ws.non_finite_rhs), "CVode", flag);
    if (y.allFinite()) x = y;  // last state CVODE reached (at t_reached)
    return result;
  }
  if (!y.allFinite()) {
    std::ostringstream os;
    os << "cvode: state became non-finite by t = " << t_reached;
    result.status = IntegratorStatus::NonFiniteState;
    result.message = os.str();
    return result;
  }
  x = y;
  return result;
}

}  // namespace qsddre::ode
