# flam-bench-learning: FLAM vs plain TD-MPC2 learning curves through flam-train-local (PNG + JSON).
flam_library(flam_bench_learning
  SOURCES learning_curves.cc learning_runs.cc learning_summary.cc
  DEPS flam_common flam_tasks nlohmann_json::nlohmann_json
)
flam_executable(flam-bench-learning
  SOURCES bench_learning_main.cc
  DEPS flam_bench_learning CLI11::CLI11
)
add_dependencies(flam-bench-learning flam-train-local)
