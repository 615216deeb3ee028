// Names of the metrics processes put into ProcessStatus.metrics (and export to Prometheus with a
// "flam_" prefix). flam-top reads these; keeping them in one header keeps writers and the monitor
// in step. Rates are per second over the last 10 s; totals count since the process started.
#pragma once

#include <string_view>

namespace flam::msg::status {

// Roles (ProcessStatus.role).
inline constexpr std::string_view kRoleActor = "actor";
inline constexpr std::string_view kRoleReward = "reward";
inline constexpr std::string_view kRoleLearner = "learner";
inline constexpr std::string_view kRoleLauncher = "launcher";

// States (ProcessStatus.state).
inline constexpr std::string_view kStateStarting = "starting";
inline constexpr std::string_view kStateSeeding =
    "seeding";  // random actions / collecting seed data
inline constexpr std::string_view kStateRunning = "running";
inline constexpr std::string_view kStateStopping = "stopping";

// Every role.
inline constexpr std::string_view kUptimeS = "uptime_s";
// Prefix of per-reason rejection counts: "rejected.size_mismatch", ... (transport::ReasonName).
inline constexpr std::string_view kRejectedPrefix = "rejected.";

// Actors.
inline constexpr std::string_view kEnvSteps = "env_steps";
inline constexpr std::string_view kEnvStepsPerS = "env_steps_per_s";
inline constexpr std::string_view kSegmentsSent = "segments_sent";
inline constexpr std::string_view kSegmentsPerS = "segments_per_s";
inline constexpr std::string_view kEpisodes = "episodes";
inline constexpr std::string_view kPublishBlocked =
    "publish_blocked";  // writes that hit back-pressure
inline constexpr std::string_view kWeightsLatencyMs = "weights_latency_ms";  // publish -> applied

// Reward service.
inline constexpr std::string_view kSegmentsIn = "segments_in";
inline constexpr std::string_view kSegmentsLabelled = "segments_labelled";
inline constexpr std::string_view kQueueDepth = "queue_depth";
inline constexpr std::string_view kLabelMsPerSegment = "label_ms_per_segment";
inline constexpr std::string_view kMeanStabShare =
    "mean_stab_share";  // mean R_S>0 fraction of frames

// Learner.
inline constexpr std::string_view kUpdates = "updates";
inline constexpr std::string_view kUpdatesPerS = "updates_per_s";
inline constexpr std::string_view kEnvStepsIngested = "env_steps_ingested";
inline constexpr std::string_view kReplaySize = "replay_size";
inline constexpr std::string_view kDuplicates = "duplicates";
// Segments of episodes started beyond the actor's fair share (learner.fair_share_factor).
inline constexpr std::string_view kSegmentsOverShare = "segments_over_share";

}  // namespace flam::msg::status
