# actors/: the simulation library (models, Humanoid-Bench tasks, env API), flam-env, and the tool that
# fits the built-in H1's and H1-hand's collision primitives. The actor process is in actors/actor/.

flam_library(flam_sim
  SOURCES
    sim/cartpole.cc
    sim/env.cc
    sim/hb_assets.cc
    sim/humanoid.cc
    sim/locomotion_tasks.cc
    sim/manipulation_tasks.cc
    sim/mujoco_util.cc
    sim/registry.cc
    sim/scripted_motion.cc
    sim/task.cc
    sim/tolerance.cc
  DEPS
    flam_common flam_mujoco flam_tasks
  PRIVATE_DEPS
    tinyxml2::tinyxml2
)

flam_library(flam_sim_tools
  SOURCES
    tools/collision_fit.cc
  DEPS
    Eigen3::Eigen
)

flam_executable(flam-fit-collision
  SOURCES tools/fit_collision_main.cc
  DEPS flam_sim_tools CLI11::CLI11
)

flam_executable(flam-env
  SOURCES apps/flam_env_main.cc
  DEPS flam_sim CLI11::CLI11 nlohmann_json::nlohmann_json
)

# The actor process (flam-actor): the sim library + the learner's acting policy + the transport.
if(FLAM_WITH_DDS AND FLAM_WITH_TORCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/actor/CMakeLists.txt)
  add_subdirectory(actor)
endif()
