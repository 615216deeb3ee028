# flam_actor: the actor process's library (segment builder, weights receiver, stepping loop) and
# flam-actor, its thin main (flam_actor_main.cc).
flam_library(flam_actor
  SOURCES
    actor.cc
    segment_builder.cc
    weights_receiver.cc
  DEPS
    flam_sim flam_learner flam_status flam_transport flam_common flam_render_episode
)

flam_executable(flam-actor
  SOURCES flam_actor_main.cc
  DEPS flam_actor CLI11::CLI11
)
