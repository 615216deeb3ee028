// An episode as pictures: the states of a played or recorded episode, rendered frame by frame with
// an overlay (step, task reward, R_S, similar joints) into an MP4 and a contact-sheet PNG
// (docs/render.md). flam-render is its command line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "actors/sim/env.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace flam::render {

// How an episode of a task is shown: `width` x `height` frames from the camera that tracks the
// pelvis (a fixed view for the cart-pole, which has none), played at the task's control rate.
RenderSettings EpisodeRenderSettings(const sim::EnvSpec& spec, int width, int height);
VideoSettings EpisodeVideoSettings(const sim::EnvSpec& spec);

// The states of one episode: row 0 the reset state, row t + 1 the state step t reached.
struct EpisodeStates {
  int nq = 0;
  std::vector<double> qpos;        // rows x nq
  std::vector<float> pose;         // rows x msg::kRobotPoseDim (what the reward service maps)
  std::vector<float> task_reward;  // rows - 1: R_T of each transition
  bool terminated = false;         // the task's termination ended it

  size_t rows() const { return nq > 0 ? qpos.size() / nq : 0; }
  size_t steps() const { return rows() > 0 ? rows() - 1 : 0; }
};

// Chooses the action for `obs` (t0: the episode's first step); `action` has action_dim entries.
using ActionSource =
    std::function<void(std::span<const float> obs, bool t0, std::span<float> action)>;

// Plays `env` from Reset(seed) until it terminates, truncates or has taken `max_steps` steps
// (0: the task's episode length).
EpisodeStates PlayEpisode(sim::Env& env, uint64_t seed, int max_steps, const ActionSource& act);

// A recorded episode (segment-file rows: robot poses, the task reward into each row) as states of
// `env`'s model: the reset state of `seed` with the pose's entries written over it (hand joints and
// objects stay where the reset put them).
EpisodeStates StatesFromPoses(sim::Env& env, uint64_t seed, std::span<const float> poses,
                              std::span<const double> task_reward_into_row);

// The stabilizing reward per transition (steps entries each), when it was computed.
struct RewardTrace {
  std::vector<float> r_s;
  std::vector<uint8_t> similar_joints;
  int joints = 0;  // the joints the similarity counts (12 for world_pose, 19 for joint_angles)
};

struct EpisodeVideoJob {
  RenderSettings render;
  VideoSettings video;
  std::filesystem::path mp4;    // "": no video
  std::filesystem::path sheet;  // "": no contact sheet
  int sheet_frames = 12;        // frames on the sheet, evenly spaced over the episode
  int sheet_columns = 4;
  int sheet_tile_width = 320;
  std::vector<OverlayLine> header;  // lines above the per-frame ones (task, policy)
};

struct EpisodeVideoResult {
  int frames = 0;
  double render_s = 0;  // rendering and reading back the frames
  double encode_s = 0;  // H.264 encoding and writing
};

// Renders every row of `states` (row t captioned with step t, the reward of the transition into
// it and, when `reward` is given, its R_S and similar joints). Needs a GlContext current on this
// thread. Throws RenderError (rendering, encoding) or std::runtime_error (writing the sheet).
EpisodeVideoResult RenderEpisodeVideo(const mjModel& model, const EpisodeStates& states,
                                      const RewardTrace* reward, const EpisodeVideoJob& job);

}  // namespace flam::render
