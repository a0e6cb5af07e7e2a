// Kernel status -> RiccatiStatus (kernel_status.hpp).
#include "solvers/riccati/finite_horizon/kernel_status.hpp"

namespace qsddre::riccati {

RiccatiStatus to_riccati_status(CareStatus status) {
  switch (status) {
    case CareStatus::Success:
      return RiccatiStatus::Success;
    case CareStatus::HamiltonianImaginaryAxis:
      return RiccatiStatus::HamiltonianImaginaryAxis;
    case CareStatus::NoStabilizingSolution:
      return RiccatiStatus::NoStabilizingSolution;
    case CareStatus::NotConverged:
      return RiccatiStatus::NotConverged;
    case CareStatus::InaccurateResult:
      return RiccatiStatus::InaccurateResult;
    case CareStatus::NonFiniteIntermediate:
      return RiccatiStatus::NonFiniteIntermediate;
  }
  return RiccatiStatus::NotConverged;
}

RiccatiStatus to_riccati_status(LyapunovStatus status) {
  switch (status) {
    case LyapunovStatus::Success:
      return RiccatiStatus::Success;
    case LyapunovStatus::SchurNotConverged:
      return RiccatiStatus::NotConverged;
    case LyapunovStatus::SingularOperator:
      return RiccatiStatus::SingularLyapunovOperator;
    case LyapunovStatus::NonFiniteIntermediate:
      return RiccatiStatus::NonFiniteIntermediate;
  }
  return RiccatiStatus::NotConverged;
}

RiccatiStatus to_riccati_status(ExponentialStatus status) {
  switch (status) {
    case ExponentialStatus::Success:
      return RiccatiStatus::Success;
    case ExponentialStatus::Overflow:
      return RiccatiStatus::ExponentialOverflow;
  }
  return RiccatiStatus::ExponentialOverflow;
}

RiccatiDiagnostics to_riccati_diagnostics(const CareReport& care) {
  RiccatiDiagnostics d;
  d.relative_residual = care.relative_residual;
  d.care_relative_residual = care.relative_residual;
  d.rcond_u11 = care.rcond_u11;
  d.closed_loop_spectral_abscissa = care.closed_loop_spectral_abscissa;
  d.iterations = care.iterations;
  d.warm_started = care.warm_started;
  d.fell_back = care.fell_back;
  return d;
}

}  // namespace qsddre::riccati
