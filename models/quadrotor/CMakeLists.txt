target_sources(qsddre_models PRIVATE
  actuator_limits.cpp
  euler_plant.cpp
  parameters.cpp
  plant.cpp
  quaternion.cpp
  quaternion_plant.cpp
  rigid_body_dynamics.cpp
  sdc_factorisation.cpp)
