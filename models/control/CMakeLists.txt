# controllers (models/control): added with the controllers issue
target_sources(qsddre_models PRIVATE
  hover_controller.cpp)
