# The solver study (papers/solver-study/): problem set, accuracy evaluation.
target_sources(qsddre_experiments PRIVATE
  breakdown_theory.cpp
  closed_loop_matrix.cpp
  integrator_study.cpp
  open_loop_manoeuvre.cpp
  problem_set.cpp
  quadrotor_problems.cpp
  riccati_accuracy.cpp
  stress_family.cpp
  stress_study.cpp)
