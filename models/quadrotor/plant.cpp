#include "models/quadrotor/plant.hpp"

#include <stdexcept>

namespace qsddre::quadrotor {

QuadrotorPlant::QuadrotorPlant(const QuadrotorParameters& parameters, const ActuatorLimits& limits)
    : parameters_(parameters), limits_(limits) {
  if (const std::string error = validation_error(parameters); !error.empty())
    throw std::invalid_argument("QuadrotorPlant: " + error);
  if (const std::string error = validation_error(limits); !error.empty())
    throw std::invalid_argument("QuadrotorPlant: " + error);
}

}  // namespace qsddre::quadrotor
