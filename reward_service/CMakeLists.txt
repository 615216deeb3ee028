# flam_reward: skeleton, robot -> human mapping, motion prior, stabilizing reward, and the DDS
# labelling service. Depends on common/ and libtorch (and on the transport for the service only);
# never on actors/ or learner/.
flam_library(flam_reward
  SOURCES
    skeleton/rotation.cc
    skeleton/skeleton.cc
    motion/asf_amc.cc
    motion/bvh.cc
    motion/clip.cc
    motion/representation.cc
    motion/retarget.cc
    mapping/human_to_robot.cc
    mapping/robot_to_human.cc
    prior/corruption.cc
    prior/dataset.cc
    prior/diffusion.cc
    prior/model_file.cc
    prior/stable_windows.cc
    prior/motion_prior.cc
    prior/network.cc
    prior/trainer.cc
    prior/weights.cc
    reward/score_file.cc
    reward/segment_labeler.cc
    reward/separation.cc
    reward/stabilizing_reward.cc
    reward/window_scorer.cc
  DEPS
    flam_common flam_tasks Eigen3::Eigen ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json
)
target_include_directories(flam_reward PUBLIC ${TORCH_INCLUDE_DIRS})

flam_executable(flam-prior-train SOURCES apps/prior_train_main.cc DEPS flam_reward)

# The reward view (flam-reward --score --render): stick figures drawn in 2-D and written with the
# video library alone (no MuJoCo, no OpenGL), kept out of flam_reward so that the service and the
# learner do not link FFmpeg.
if(TARGET flam_video)
  flam_library(flam_reward_view SOURCES reward/reward_view.cc DEPS flam_reward flam_video
               PRIVATE_DEPS fmt::fmt)
endif()

# The labelling service needs the transport; without DDS flam-reward only scores files offline.
if(TARGET flam_transport)
  flam_library(flam_reward_service SOURCES service/reward_service.cc DEPS flam_reward flam_transport flam_status)
  flam_executable(flam-reward SOURCES apps/reward_main.cc DEPS flam_reward_service)
  target_compile_definitions(flam-reward PRIVATE FLAM_REWARD_WITH_DDS=1)
else()
  flam_executable(flam-reward SOURCES apps/reward_main.cc DEPS flam_reward)
  target_compile_definitions(flam-reward PRIVATE FLAM_REWARD_WITH_DDS=0)
endif()
if(TARGET flam_reward_view)
  target_link_libraries(flam-reward PRIVATE flam_reward_view)
  target_compile_definitions(flam-reward PRIVATE FLAM_REWARD_WITH_VIEW=1)
else()
  target_compile_definitions(flam-reward PRIVATE FLAM_REWARD_WITH_VIEW=0)
endif()
