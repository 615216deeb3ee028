# flam-bench-system: end-to-end env steps/s of 1, 2, 4 actors (learner, reward service and actors
# as processes on loopback) against the same actors stepping without DDS, and the weights latency
# from the learner's publication to each actor (JSON on stdout).
flam_library(flam_bench_system
  SOURCES system_bench.cc
  DEPS flam_actor flam_learner_service flam_sim flam_learner flam_transport flam_common
       nlohmann_json::nlohmann_json
)
flam_executable(flam-bench-system
  SOURCES bench_system_main.cc
  DEPS flam_bench_system CLI11::CLI11
)
# It starts these as processes (from its own directory, build/bin).
add_dependencies(flam-bench-system flam-actor flam-learner flam-reward)
