// MP4 files of rendered frames: H.264 (libx264 through FFmpeg's libavcodec, yuv420p, constant
// quality) in an MP4 container written by libavformat, and a probe that decodes a file back
// (docs/render.md).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "render/image.h"
#include "render/render_error.h"

namespace flam::render {

struct VideoSettings {
  double fps = 50;                // frames per second of the file (the control rate plays 1:1)
  std::string codec = "libx264";  // an FFmpeg encoder name
  int crf = 23;                   // x264's constant rate factor: 0 lossless .. 51 worst
  int threads = 1;                // encoder threads (a host's cores belong to training)
};

class VideoWriter {
 public:
  // Opens `path` for frames of width x height (even). Throws RenderError naming the problem: an
  // encoder FFmpeg does not have (the Debian package to install), a file that cannot be created.
  VideoWriter(const std::filesystem::path& path, int width, int height,
              const VideoSettings& settings = {});
  // Closes the file if Close was not called (errors are logged, not thrown).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Encodes one frame; throws RenderError for a frame of another size or an encoder failure.
  void Write(const Image& frame);
  // Flushes the encoder and finishes the file (written as PATH.part until then, so a crash never
  // leaves a truncated file under the final name); throws RenderError on failure. Idempotent.
  void Close();

  // Gives the file up: nothing is written under the final name and the partial file is removed.
  // For a recording that failed half-way. Idempotent; Close afterwards does nothing.
  void Abandon();

  int frames_written() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path path_;
  int frames_ = 0;
};

struct VideoInfo {
  int width = 0;
  int height = 0;
  int frames = 0;  // frames decoded
  double fps = 0;  // the stream's average frame rate
  std::string codec;
};

// Decodes every frame of a video file. Throws RenderError when it cannot be opened or decoded.
VideoInfo ProbeVideo(const std::filesystem::path& path);

}  // namespace flam::render
