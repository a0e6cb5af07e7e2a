// See riccati_status.hpp.
#include "solvers/riccati/finite_horizon/riccati_status.hpp"

namespace qsddre::riccati {

bool is_input_status(RiccatiStatus status) {
  using S = RiccatiStatus;
  return status == S::NonFiniteInput || status == S::DimensionMismatch || status == S::RNotPositiveDefinite ||
         status == S::QNotSymmetricPsd || status == S::FNotSymmetricPsd || status == S::NegativeHorizon;
}

std::string_view to_string(RiccatiStatus status) {
  switch (status) {
    case RiccatiStatus::Success:
      return "success";
    case RiccatiStatus::NonFiniteInput:
      return "non-finite-input";
    case RiccatiStatus::DimensionMismatch:
      return "dimension-mismatch";
    case RiccatiStatus::RNotPositiveDefinite:
      return "r-not-positive-definite";
    case RiccatiStatus::QNotSymmetricPsd:
      return "q-not-symmetric-psd";
    case RiccatiStatus::FNotSymmetricPsd:
      return "f-not-symmetric-psd";
    case RiccatiStatus::NegativeHorizon:
      return "negative-horizon";
    case RiccatiStatus::HamiltonianImaginaryAxis:
      return "hamiltonian-imaginary-axis";
    case RiccatiStatus::NoStabilizingSolution:
      return "no-stabilizing-solution";
    case RiccatiStatus::SingularTerminalDifference:
      return "singular-terminal-difference";
    case RiccatiStatus::ExponentialOverflow:
      return "exponential-overflow";
    case RiccatiStatus::NotConverged:
      return "not-converged";
    case RiccatiStatus::IntegratorFailure:
      return "integrator-failure";
    case RiccatiStatus::LossOfSymmetry:
      return "loss-of-symmetry";
    case RiccatiStatus::LossOfDefiniteness:
      return "loss-of-definiteness";
    case RiccatiStatus::InaccurateResult:
      return "inaccurate-result";
    case RiccatiStatus::SingularLyapunovOperator:
      return "singular-lyapunov-operator";
    case RiccatiStatus::NonFiniteIntermediate:
      return "non-finite-intermediate";
  }
  return "unknown";
}

}  // namespace qsddre::riccati
