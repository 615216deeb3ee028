# flam-bench-learner: TD-MPC2 update / planning time against the same GEMMs done raw (JSON).
flam_library(flam_bench_learner
  SOURCES learner_bench.cc
  DEPS flam_learner nlohmann_json::nlohmann_json
  PRIVATE_DEPS ${TORCH_LIBRARIES}
)
flam_executable(flam-bench-learner
  SOURCES bench_learner_main.cc
  DEPS flam_bench_learner flam_common CLI11::CLI11
)
