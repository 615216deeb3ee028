# Tests mirror the sources: tests/<component>/<file>_test.cc.
# FLAM_SHARED_DIR points at the shared reference data (assets, mocap); tests that need it skip with a
# message when it is absent, so a user's fresh clone passes without it.
set(FLAM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared reference data used by some tests")

add_subdirectory(common)
add_subdirectory(tasks)
add_subdirectory(style)
if(FLAM_WITH_DDS)
  add_subdirectory(idl)
  add_subdirectory(transport)
  add_subdirectory(deploy)
endif()
if(FLAM_WITH_SIM)
  add_subdirectory(actors)
endif()
if(FLAM_WITH_TORCH)
  add_subdirectory(learner)
  add_subdirectory(reward_service)
endif()
# After learner/: the flam-render tests use its process test support.
if(FLAM_WITH_SIM)
  add_subdirectory(render)
endif()
add_subdirectory(bench)
if(FLAM_WITH_DDS AND FLAM_WITH_SIM AND FLAM_WITH_TORCH)
  add_subdirectory(system)
endif()
