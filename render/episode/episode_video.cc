#include "render/episode/episode_video.h"

#include <chrono>
#include <cmath>
#include <exception>

#include "actors/sim/mujoco_util.h"
#include "render/episode/episode_recorder.h"

namespace flam::render {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void AppendState(const sim::Env& env, EpisodeStates& out) {
  out.qpos.insert(out.qpos.end(), env.qpos().begin(), env.qpos().end());
  const size_t at = out.pose.size();
  out.pose.resize(at + msg::kRobotPoseDim);
  env.WriteRobotPose(std::span<float, msg::kRobotPoseDim>(&out.pose[at], msg::kRobotPoseDim));
}

}  // namespace

RenderSettings EpisodeRenderSettings(const sim::EnvSpec& spec, int width, int height) {
  RenderSettings rs;
  rs.width = width;
  rs.height = height;
  if (!spec.has_robot_pose()) rs.camera.track_body = "";
  return rs;
}

VideoSettings EpisodeVideoSettings(const sim::EnvSpec& spec) {
  VideoSettings vs;
  vs.fps = 1.0 / spec.control_dt;
  return vs;
}

EpisodeStates PlayEpisode(sim::Env& env, uint64_t seed, int max_steps, const ActionSource& act) {
  EpisodeStates out;
  out.nq = env.model().nq;
  const int limit = max_steps > 0 ? max_steps : env.spec().max_episode_steps;
  std::span<const float> obs = env.Reset(seed);
  AppendState(env, out);
  std::vector<float> action(env.spec().action_dim);
  for (int t = 0; t < limit; ++t) {
    act(obs, t == 0, action);  // the view into the env's buffer is valid until the Step below
    const sim::StepResult& r = env.Step(action);
    out.task_reward.push_back(static_cast<float>(r.reward));
    AppendState(env, out);
    obs = r.obs;
    if (r.terminated || r.truncated) {
      out.terminated = r.terminated;
      break;
    }
  }
  return out;
}

EpisodeStates StatesFromPoses(sim::Env& env, uint64_t seed, std::span<const float> poses,
                              std::span<const double> task_reward_into_row) {
  const size_t rows = poses.size() / msg::kRobotPoseDim;
  if (rows == 0 || rows * msg::kRobotPoseDim != poses.size() ||
      task_reward_into_row.size() != rows) {
    throw std::invalid_argument("recorded poses and rewards do not describe whole rows");
  }
  env.Reset(seed);
  EpisodeStates out;
  out.nq = env.model().nq;
  std::vector<double> qpos(env.qpos().begin(), env.qpos().end());
  for (size_t r = 0; r < rows; ++r) {
    env.WriteQposFromRobotPose(std::span<const float, msg::kRobotPoseDim>(
                                   &poses[r * msg::kRobotPoseDim], msg::kRobotPoseDim),
                               qpos);
    out.qpos.insert(out.qpos.end(), qpos.begin(), qpos.end());
    out.pose.insert(out.pose.end(), &poses[r * msg::kRobotPoseDim],
                    &poses[(r + 1) * msg::kRobotPoseDim]);
    if (r > 0) {
      const double rt = task_reward_into_row[r];
      out.task_reward.push_back(std::isfinite(rt) ? static_cast<float>(rt) : 0.0f);
    }
  }
  return out;
}

EpisodeVideoResult RenderEpisodeVideo(const mjModel& model, const EpisodeStates& states,
                                      const RewardTrace* reward, const EpisodeVideoJob& job) {
  if (states.nq != model.nq || states.rows() == 0) {
    throw std::invalid_argument("the episode's states do not belong to this model");
  }
  if (reward != nullptr && reward->r_s.size() != states.steps()) {
    throw std::invalid_argument("the reward trace does not cover the episode's transitions");
  }
  SceneRenderer renderer(model, job.render);
  sim::DataPtr data = sim::MakeData(model);
  std::optional<VideoWriter> video;
  if (!job.mp4.empty()) video.emplace(job.mp4, job.render.width, job.render.height, job.video);

  const size_t rows = states.rows();
  const std::vector<size_t> sheet_rows =
      job.sheet.empty() ? std::vector<size_t>{} : EvenlySpaced(job.sheet_frames, rows);
  std::vector<Image> sheet_frames;
  EpisodeVideoResult result;
  std::vector<OverlayLine> overlay;
  Image frame;
  double episode_return = 0;
  // A failure half-way abandons the video: no truncated file under the final name.
  struct AbandonOnError {
    std::optional<VideoWriter>& video;
    int exceptions = std::uncaught_exceptions();
    ~AbandonOnError() {
      if (video && std::uncaught_exceptions() > exceptions) video->Abandon();
    }
  } guard{video};
  for (size_t r = 0; r < rows; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    std::copy_n(&states.qpos[r * states.nq], states.nq, data->qpos);
    mj_forward(&model, data.get());
    if (r == 0) renderer.ChooseView(*data);
    std::optional<double> r_s;
    std::optional<std::pair<int, int>> similar;
    double rt = std::nan("");
    if (r > 0) {
      rt = states.task_reward[r - 1];
      episode_return += rt;
      if (reward != nullptr) {
        r_s = reward->r_s[r - 1];
        similar = std::pair<int, int>(reward->similar_joints[r - 1], reward->joints);
      }
    } else if (reward != nullptr) {
      r_s = 0.0;  // shown as "-" on the reset state
      similar = std::pair<int, int>(0, reward->joints);
    }
    overlay = FrameCaption(job.header, static_cast<int>(r), rt, episode_return, r_s, similar);
    renderer.Render(*data, overlay, {}, frame);
    result.render_s += Seconds(t0);
    if (video) {
      t0 = std::chrono::steady_clock::now();
      video->Write(frame);
      result.encode_s += Seconds(t0);
    }
    if (std::find(sheet_rows.begin(), sheet_rows.end(), r) != sheet_rows.end()) {
      sheet_frames.push_back(frame);
    }
    ++result.frames;
  }
  if (video) {
    const auto t0 = std::chrono::steady_clock::now();
    video->Close();
    result.encode_s += Seconds(t0);
  }
  if (!sheet_frames.empty()) {
    WritePng(ContactSheet(sheet_frames, job.sheet_columns, job.sheet_tile_width), job.sheet);
  }
  return result;
}

}  // namespace flam::render
