# controllers (models/control): the SDDRE / SDRE cascade, PD and SMC baselines,
# and the controller registry.
target_sources(qsddre_models PRIVATE
  cascade.cpp
  controller.cpp
  controller_registry.cpp
  controller_stats.cpp
  euler_baseline.cpp
  euler_pd_controller.cpp
  euler_smc_controller.cpp
  hover_controller.cpp
  sddre_controller.cpp)
