# Tests of the benchmarks' analysis code (the benchmarks themselves are never run by the tests).
if(TARGET flam_bench_learning)
  flam_test(bench_learning_tests
    SOURCES learning/learning_curves_test.cc
    DEPS flam_bench_learning
  )
endif()
