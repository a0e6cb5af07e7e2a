# The solver study (issue 6): problem set, accuracy evaluation.
target_sources(qsddre_experiments PRIVATE
  problem_set.cpp
  quadrotor_problems.cpp
  riccati_accuracy.cpp)
