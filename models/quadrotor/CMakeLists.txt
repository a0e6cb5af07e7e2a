target_sources(qsddre_models PRIVATE
  parameters.cpp)
