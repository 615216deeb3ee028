# Tests of the benchmarks' analysis and measurement code (the benchmark programs themselves are never
# run by the tests).
if(TARGET flam_bench_learning)
  flam_test(bench_learning_tests
    SOURCES learning/learning_curves_test.cc learning/learning_summary_test.cc
    DEPS flam_bench_learning
  )
endif()

# The stabilizing reward on simulated H1 rollouts, with the committed default prior.
if(TARGET flam_bench_reward)
  flam_test(bench_reward_tests
    SOURCES reward/reward_quality_test.cc
    DEPS flam_bench_reward
    LABELS reward
    TIMEOUT 600
  )
endif()
