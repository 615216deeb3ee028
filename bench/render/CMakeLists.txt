# flam-bench-render: off-screen rendering and H.264 encoding per frame on one core vs the env step.
flam_library(flam_bench_render
  SOURCES render_bench.cc
  DEPS flam_render_episode flam_sim nlohmann_json::nlohmann_json
)
flam_executable(flam-bench-render
  SOURCES bench_render_main.cc
  DEPS flam_bench_render CLI11::CLI11
)
