#pragma once

// Names of the rollout format (docs/data-format.md), shared by the reader and the writer so the
// two can never disagree on a spelling.
namespace failurespot::format {

inline constexpr char kFormatAttribute[] = "fs_format";
inline constexpr char kFormatName[] = "failurespot-rollouts";
inline constexpr char kVersionAttribute[] = "fs_version";
inline constexpr int kVersion = 1;

inline constexpr char kPolicy[] = "policy";
inline constexpr char kChunkSize[] = "chunk_size";
inline constexpr char kExecSteps[] = "exec_steps";
inline constexpr char kEnvArgs[] = "env_args";
inline constexpr char kProblemInfo[] = "problem_info";

inline constexpr char kNumSamples[] = "num_samples";
inline constexpr char kTaskId[] = "task_id";
inline constexpr char kTask[] = "task";
inline constexpr char kSuccess[] = "success";
inline constexpr char kGtTDev[] = "gt_t_dev";
inline constexpr char kGtTRec[] = "gt_t_rec";
inline constexpr char kGtMode[] = "gt_mode";
inline constexpr char kVideo[] = "video";              // the default camera's external video
inline constexpr char kVideoCameraPrefix[] = "video_"; // video_<camera>: a further camera's video
inline constexpr char kVideoCameraName[] = "video";    // the camera that `video` holds

inline constexpr char kActions[] = "actions";
inline constexpr char kStates[] = "states";
inline constexpr char kFramesLibero[] = "obs/agentview_rgb";
inline constexpr char kFramesRobomimic[] = "obs/agentview_image";
inline constexpr char kObs[] = "obs";
inline constexpr char kDefaultCamera[] = "agentview";
inline constexpr char kCameraSuffix[] = "_rgb";        // the writer stores camera C as obs/C_rgb
inline constexpr char kFeatures[] = "vla/features";
inline constexpr char kChunks[] = "vla/action_chunks";
inline constexpr char kEnvStep[] = "vla/env_step";
inline constexpr char kSignals[] = "vla/signals"; // optional named per-timestamp signals, (T) float32

} // namespace failurespot::format
