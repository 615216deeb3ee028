# learner/: the TD-MPC2 library (world model, planner, replay buffer, updates, checkpoints, policy
# export) and the trainer loop. The DDS learner (flam-learner) and its main are in learner/service/,
# flam-train-local in learner/apps/.
#
# Only world_model.cc, planner.cc, policy.cc and agent.cc include <torch/torch.h> (about 20 s and
# 1.2 GB each to compile); the public headers agent.h, policy.h, replay_buffer.h, config.h, runtime.h and train/*.h
# are plain C++.
flam_library(flam_learner
  SOURCES
    tdmpc2/agent.cc
    tdmpc2/config.cc
    tdmpc2/mish_kernel.cc
    tdmpc2/model_spec.cc
    tdmpc2/planner.cc
    tdmpc2/policy.cc
    tdmpc2/replay_buffer.cc
    tdmpc2/runtime.cc
    tdmpc2/world_model.cc
    train/trainer.cc
  DEPS
    flam_common
  PRIVATE_DEPS
    ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} mvec
)
# Only the Mish loops: fast-math lets GCC vectorise exp through glibc's libmvec (see mish_kernel.h).
set_source_files_properties(tdmpc2/mish_kernel.cc PROPERTIES COMPILE_OPTIONS "-O3;-ffast-math")

# The learner process (flam-learner): the TD-MPC2 library + the transport.
if(FLAM_WITH_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt)
  add_subdirectory(service)
endif()

# flam-train-local trains on the simulation library's tasks, through the adapter in apps/, with FLAM's
# stabilizing reward from reward_service/ (kept out of flam_learner so that the library depends on
# neither).
if(TARGET flam_sim)
  flam_library(flam_learner_apps
    SOURCES apps/sim_env_adapter.cc apps/episode_labeler.cc apps/eval_video.cc
    DEPS flam_learner flam_sim flam_reward flam_render_episode
  )
  flam_executable(flam-train-local
    SOURCES apps/train_local_main.cc
    DEPS flam_learner_apps CLI11::CLI11
  )
endif()
