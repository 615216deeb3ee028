# flam-bench-learning: FLAM vs plain TD-MPC2 learning curves through flam-train-local (PNG + JSON).
flam_library(flam_bench_learning SOURCES learning_curves.cc DEPS flam_common nlohmann_json::nlohmann_json)
flam_executable(flam-bench-learning
  SOURCES bench_learning_main.cc
  DEPS flam_bench_learning flam_sim CLI11::CLI11 nlohmann_json::nlohmann_json
)
add_dependencies(flam-bench-learning flam-train-local)
