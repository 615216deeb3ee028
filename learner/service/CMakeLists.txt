# flam_learner_service: the DDS learner (ingest, update schedule, weights, checkpoints, run log) and
# flam-learner, its thin main (learner/apps/flam_learner_main.cc). With the simulation library the
# learner looks the task's sizes up in the task registry; without it they come from the config.
# The checkpoint directories with their manifests: plain C++ on flam_common, so that tools and
# the system tests can verify checkpoints without the learner.
flam_library(flam_checkpoint_store SOURCES checkpoint_store.cc DEPS flam_common)

flam_library(flam_learner_service
  SOURCES
    ingest.cc
    learner_config.cc
    learner_service.cc
    plot_trigger.cc
    run_log.cc
    task_dims.cc
    update_schedule.cc
  DEPS
    flam_checkpoint_store flam_learner flam_status flam_transport flam_common
)
if(TARGET flam_sim)
  target_link_libraries(flam_learner_service PRIVATE flam_sim)
  target_compile_definitions(flam_learner_service PRIVATE FLAM_LEARNER_WITH_SIM=1)
endif()

flam_executable(flam-learner
  SOURCES ../apps/flam_learner_main.cc
  DEPS flam_learner_service CLI11::CLI11
)
