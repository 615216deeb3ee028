# flam-bench-reward: labelling speed (reward library only) and the reward's quality on H1 rollouts
# (needs the simulation library), as libraries with a thin main.
if(TARGET flam_sim)
  flam_library(flam_bench_reward
    SOURCES reward_quality.cc reward_speed.cc
    DEPS flam_reward flam_sim nlohmann_json::nlohmann_json
  )
  flam_executable(flam-bench-reward
    SOURCES reward_bench_main.cc
    DEPS flam_bench_reward CLI11::CLI11
  )
endif()
