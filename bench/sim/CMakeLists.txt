# flam-bench-sim: env steps/s per task vs bare mj_step, built-in H1 / H1-hand vs Humanoid-Bench's.
flam_library(flam_bench_sim SOURCES sim_bench.cc DEPS flam_sim nlohmann_json::nlohmann_json)
flam_executable(flam-bench-sim
  SOURCES bench_sim_main.cc
  DEPS flam_bench_sim CLI11::CLI11
)
