# One binary for the reward service's tests (each libtorch link is slow on this machine).
flam_test(reward_service_tests
  SOURCES
    rotation_test.cc
    skeleton_test.cc
    retarget_test.cc
    robot_to_human_test.cc
    model_file_test.cc
    motion_prior_test.cc
    stabilizing_reward_test.cc
    segment_labeler_test.cc
    stable_windows_test.cc
    score_file_test.cc
  DEPS flam_reward
  LABELS reward
  TIMEOUT 600
)
target_compile_definitions(reward_service_tests PRIVATE FLAM_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The reward view (flam-reward --score --render): drawing and writing, no prior needed.
if(TARGET flam_reward_view)
  flam_test(reward_view_tests SOURCES reward_view_test.cc DEPS flam_reward_view flam_video
            LABELS reward)
endif()

# The DDS labelling service, on loopback in the test's own domain and partition.
if(TARGET flam_reward_service)
  flam_test(reward_service_dds_tests
    SOURCES reward_service_test.cc
    DEPS flam_reward_service
    LABELS reward dds
    TIMEOUT 300
  )
endif()
