# flam_video: images, 2-D drawing, PNG contact sheets and H.264 MP4 files (FFmpeg's libraries),
# without MuJoCo or OpenGL: the reward view (reward_service/) draws with it alone.
flam_library(flam_video
  SOURCES
    canvas.cc
    font.cc
    image.cc
    video_writer.cc
  DEPS
    flam_common
  PRIVATE_DEPS
    PkgConfig::FLAM_LIBAV PNG::PNG spdlog::spdlog fmt::fmt
)

# flam_render: off-screen MuJoCo rendering (headless EGL), overlays, markers and segmentation. Used
# by flam-render and the evaluation videos (docs/render.md). libEGL is opened at run time, so only
# rendering needs it there.
flam_library(flam_render
  SOURCES
    gl_context.cc
    scene_renderer.cc
  DEPS
    flam_video flam_sim flam_mujoco
  PRIVATE_DEPS
    fmt::fmt ${CMAKE_DL_LIBS}
)
target_include_directories(flam_render PRIVATE ${FLAM_EGL_INCLUDE_DIR})

# An episode as pictures (render/episode/) and flam-render, its command line: acting with a learner
# checkpoint and labelling R_S need the learner's and the reward service's libraries (libtorch).
flam_library(flam_render_episode
  SOURCES episode/episode_recorder.cc episode/episode_video.cc
  DEPS flam_render flam_sim
  PRIVATE_DEPS fmt::fmt spdlog::spdlog
)
if(FLAM_WITH_TORCH)
  flam_executable(flam-render
    SOURCES apps/flam_render_main.cc
    DEPS flam_render_episode flam_learner flam_reward CLI11::CLI11 spdlog::spdlog
  )
endif()
