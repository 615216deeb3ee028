# Tests of actors/: the simulation library, the built-in H1 and H1-hand models, the scenes and the
# collision-fitting tool.
# Tests that compare with Humanoid-Bench's own files read them from $FLAM_SHARED_DIR and skip
# without them.
flam_test(actors_tests
  SOURCES
    alloc_counter.cc
    test_support.cc
    models/h1_test.cc
    models/h1hand_test.cc
    scenes/scenes_test.cc
    sim/cartpole_test.cc
    sim/env_test.cc
    sim/hb_assets_test.cc
    sim/locomotion_tasks_test.cc
    sim/manipulation_tasks_test.cc
    sim/mujoco_util_test.cc
    sim/registry_test.cc
    sim/scripted_motion_test.cc
    sim/tolerance_test.cc
    tools/collision_fit_test.cc
  DEPS flam_sim flam_sim_tools
  LABELS unit
  TIMEOUT 600)
target_compile_definitions(actors_tests PRIVATE FLAM_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(FLAM_WITH_DDS AND FLAM_WITH_TORCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/actor/CMakeLists.txt)
  add_subdirectory(actor)
endif()
