# Laid out like reward_service/. One binary for the reward library's tests (each libtorch link is
# slow on this machine).
flam_test(reward_service_tests
  SOURCES
    skeleton/rotation_test.cc
    skeleton/skeleton_test.cc
    motion/retarget_test.cc
    mapping/robot_to_human_test.cc
    prior/model_file_test.cc
    prior/motion_prior_test.cc
    prior/stable_windows_test.cc
    reward/stabilizing_reward_test.cc
    reward/segment_labeler_test.cc
    reward/score_file_test.cc
  DEPS flam_reward
  LABELS reward
  TIMEOUT 600
)
target_compile_definitions(reward_service_tests PRIVATE FLAM_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The reward view (flam-reward --score --render): drawing and writing, no prior needed.
if(TARGET flam_reward_view)
  flam_test(reward_view_tests SOURCES reward/reward_view_test.cc DEPS flam_reward_view flam_video
            LABELS reward)
endif()

# The DDS labelling service, on loopback in the test's own domain and partition.
if(TARGET flam_reward_service)
  flam_test(reward_service_dds_tests
    SOURCES service/reward_service_test.cc
    DEPS flam_reward_service
    LABELS reward dds
    TIMEOUT 300
  )
endif()
