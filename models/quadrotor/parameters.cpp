#include "models/quadrotor/parameters.hpp"

#include <cmath>
#include <sstream>

namespace qsddre::quadrotor {

std::string validation_error(const QuadrotorParameters& p) {
  std::ostringstream os;
  if (!std::isfinite(p.mass_kg) || p.mass_kg <= 0.0)
    os << "mass_kg = " << p.mass_kg << " must be finite and > 0";
  else if (!std::isfinite(p.gravity_m_per_s2) || p.gravity_m_per_s2 < 0.0)
    os << "gravity_m_per_s2 = " << p.gravity_m_per_s2 << " must be finite and >= 0";
  else if (!p.drag_kg_per_s.allFinite() || (p.drag_kg_per_s.array() < 0.0).any())
    os << "drag_kg_per_s = [" << p.drag_kg_per_s.transpose() << "] must be finite and >= 0";
  else if (!p.inertia_kg_m2.allFinite() || (p.inertia_kg_m2.array() <= 0.0).any())
    os << "inertia_kg_m2 = [" << p.inertia_kg_m2.transpose() << "] must be finite and > 0";
  return os.str();
}

}  // namespace qsddre::quadrotor
