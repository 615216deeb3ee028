# Learner tests. learner_tests are unit tests (a few seconds each); learner_learning_tests trains a
# tiny TD-MPC2 on DMC cart-pole swing-up (label slow, about 5 minutes on one core).
# The torch-including test sources compile in about 20 s each; keep their number small.
flam_test(learner_tests
  SOURCES
    tdmpc2/agent_test.cc
    tdmpc2/config_test.cc
    tdmpc2/planner_test.cc
    tdmpc2/replay_buffer_test.cc
    tdmpc2/world_model_test.cc
    train/trainer_test.cc
  DEPS flam_learner flam_common ${TORCH_LIBRARIES}
  LABELS unit
  TIMEOUT 600)


if(FLAM_WITH_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/service/CMakeLists.txt)
  add_subdirectory(service)
endif()

if(TARGET flam_learner_apps)
  flam_test(learner_learning_tests
    SOURCES learning_test.cc
    DEPS flam_learner_apps
    LABELS slow
    TIMEOUT 1200)
  target_compile_definitions(learner_learning_tests PRIVATE FLAM_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The adapter flam-train-local uses to train on the simulation library's tasks.
if(TARGET flam_learner_apps)
  flam_test(learner_app_tests
    SOURCES apps/sim_env_adapter_test.cc apps/episode_labeler_test.cc apps/eval_video_test.cc
    DEPS flam_learner_apps
    LABELS unit)
endif()
