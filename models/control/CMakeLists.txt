# controllers (models/control): the SDDRE / SDRE cascade, PD and SMC baselines,
# and the controller registry.
target_sources(qsddre_models PRIVATE
  controller_registry.cpp
  hover_controller.cpp)
