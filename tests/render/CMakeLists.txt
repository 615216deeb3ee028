flam_test(render_tests
  SOURCES canvas_test.cc font_test.cc gl_context_test.cc image_test.cc scene_renderer_test.cc
          video_writer_test.cc ../actors/test_support.cc
  DEPS flam_render flam_video flam_sim
  LABELS unit
  TIMEOUT 600)
target_compile_definitions(render_tests PRIVATE FLAM_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# flam-render as a user runs it (the binary, flam-env for a recorded file, a learner checkpoint).
if(TARGET flam-render AND TARGET flam_process_test_support)
  flam_test(flam_render_tests
    SOURCES flam_render_test.cc
    DEPS flam_render flam_sim flam_learner flam_process_test_support
    LABELS unit
    TIMEOUT 600)
  add_dependencies(flam_render_tests flam-render flam-env)
endif()
