# flam_learner_service: the DDS learner (ingest, update schedule, weights, checkpoints, run log) and
# flam-learner, its thin main (flam_learner_main.cc). The task's sizes come from the
# task catalogue (tasks/), so the learner links no simulator.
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
    flam_checkpoint_store flam_learner flam_status flam_transport flam_tasks flam_common
)

flam_executable(flam-learner
  SOURCES flam_learner_main.cc
  DEPS flam_learner_service CLI11::CLI11
)
