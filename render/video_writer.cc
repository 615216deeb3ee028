#include "render/video_writer.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "render/render_error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace flam::render {
namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return text;
}

}  // namespace

struct VideoWriter::Impl {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::filesystem::path partial;  // written here, renamed to the path when complete
  bool header_written = false;
  bool closed = false;
  bool renamed = false;  // the finished file is under its final name

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    // A writer that failed to open, failed to finish or was abandoned leaves no partial file.
    std::error_code ec;
    if (!renamed && !partial.empty()) std::filesystem::remove(partial, ec);
  }

  // Sends `f` (nullptr: flush) and writes every packet the encoder hands back.
  void Encode(const AVFrame* f, const std::filesystem::path& path) {
    int rc = avcodec_send_frame(codec, f);
    if (rc < 0)
      throw RenderError(fmt::format("{}: encoding failed: {}", path.string(), AvError(rc)));
    while ((rc = avcodec_receive_packet(codec, packet)) == 0) {
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format, packet);
      if (rc < 0) {
        throw RenderError(fmt::format("{}: writing failed: {}", path.string(), AvError(rc)));
      }
    }
    if (rc != AVERROR(EAGAIN) && rc != AVERROR_EOF) {
      throw RenderError(fmt::format("{}: encoding failed: {}", path.string(), AvError(rc)));
    }
  }
};

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height,
                         const VideoSettings& settings)
    : impl_(std::make_unique<Impl>()), path_(path) {
  av_log_set_level(AV_LOG_ERROR);  // x264's per-file statistics are not errors
  auto fail = [&](const std::string& why) {
    throw RenderError(fmt::format("cannot write video {}: {}", path.string(), why));
  };
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    fail(fmt::format("frame size {}x{} is not two positive even numbers", width, height));
  }
  if (!(settings.fps > 0 && settings.fps <= 1000)) fail("fps must be in (0, 1000]");
  const AVCodec* encoder = avcodec_find_encoder_by_name(settings.codec.c_str());
  if (encoder == nullptr) {
    fail(
        fmt::format("FFmpeg has no encoder '{}'; install the Debian package libavcodec59 (its "
                    "libx264 encoder comes with libx264-164)",
                    settings.codec));
  }
  Impl& v = *impl_;
  v.partial = path;
  v.partial += ".part";
  int rc = avformat_alloc_output_context2(&v.format, nullptr, "mp4", v.partial.c_str());
  if (rc < 0 || v.format == nullptr) fail("libavformat has no MP4 muxer: " + AvError(rc));
  v.stream = avformat_new_stream(v.format, nullptr);
  v.codec = avcodec_alloc_context3(encoder);
  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (!v.stream || !v.codec || !v.frame || !v.packet) fail("out of memory");
  // Time in frames: a rational close to 1/fps (fps such as 50 or 29.97 are exact).
  const AVRational rate = av_d2q(settings.fps, 100000);
  v.codec->width = width;
  v.codec->height = height;
  v.codec->time_base = av_inv_q(rate);
  v.codec->framerate = rate;
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  v.codec->gop_size = 50;
  v.codec->thread_count = settings.threads;
  if (v.format->oformat->flags & AVFMT_GLOBALHEADER) v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (settings.codec == "libx264") {
    av_opt_set(v.codec->priv_data, "preset", "veryfast", 0);
    av_opt_set_int(v.codec->priv_data, "crf", settings.crf, 0);
  }
  if ((rc = avcodec_open2(v.codec, encoder, nullptr)) < 0) {
    fail(fmt::format("the {} encoder did not open: {}", settings.codec, AvError(rc)));
  }
  avcodec_parameters_from_context(v.stream->codecpar, v.codec);
  v.stream->time_base = v.codec->time_base;
  v.stream->avg_frame_rate = rate;
  if ((rc = avio_open(&v.format->pb, v.partial.c_str(), AVIO_FLAG_WRITE)) < 0) {
    fail("cannot create the file: " + AvError(rc));
  }
  if ((rc = avformat_write_header(v.format, nullptr)) < 0) {
    fail("cannot write the MP4 header: " + AvError(rc));
  }
  v.header_written = true;
  v.frame->format = v.codec->pix_fmt;
  v.frame->width = width;
  v.frame->height = height;
  if ((rc = av_frame_get_buffer(v.frame, 0)) < 0) fail("out of memory: " + AvError(rc));
  v.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                         SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (v.sws == nullptr) fail("libswscale cannot convert RGB to yuv420p");
}

VideoWriter::~VideoWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

void VideoWriter::Write(const Image& image) {
  Impl& v = *impl_;
  if (v.closed) throw RenderError(path_.string() + ": the video is already closed");
  if (image.width != v.codec->width || image.height != v.codec->height) {
    throw RenderError(fmt::format("{}: a {}x{} frame for a {}x{} video", path_.string(),
                                  image.width, image.height, v.codec->width, v.codec->height));
  }
  int rc = av_frame_make_writable(v.frame);
  if (rc < 0) throw RenderError(path_.string() + ": " + AvError(rc));
  const uint8_t* src[1] = {image.rgb.data()};
  const int src_stride[1] = {3 * image.width};
  sws_scale(v.sws, src, src_stride, 0, image.height, v.frame->data, v.frame->linesize);
  v.frame->pts = frames_;
  v.Encode(v.frame, path_);
  ++frames_;
}

void VideoWriter::Close() {
  Impl& v = *impl_;
  if (v.closed || !v.header_written) return;
  v.closed = true;
  v.Encode(nullptr, path_);
  const int rc = av_write_trailer(v.format);
  if (rc < 0) throw RenderError(path_.string() + ": cannot finish the file: " + AvError(rc));
  avio_closep(&v.format->pb);
  std::error_code ec;
  std::filesystem::rename(v.partial, path_, ec);
  if (ec) throw RenderError(path_.string() + ": cannot rename the finished file: " + ec.message());
  v.renamed = true;
}

void VideoWriter::Abandon() {
  Impl& v = *impl_;
  v.closed = true;
  if (v.format != nullptr && v.format->pb != nullptr) avio_closep(&v.format->pb);
  std::error_code ec;
  std::filesystem::remove(v.partial, ec);
}

VideoInfo ProbeVideo(const std::filesystem::path& path) {
  auto fail = [&](const std::string& why) {
    throw RenderError(fmt::format("cannot read video {}: {}", path.string(), why));
  };
  av_log_set_level(AV_LOG_FATAL);  // a damaged file is reported by the exception
  AVFormatContext* format = nullptr;
  int rc = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
  if (rc < 0) fail(AvError(rc));
  struct Cleanup {
    AVFormatContext** format;
    AVCodecContext* codec = nullptr;
    AVPacket* packet = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    ~Cleanup() {
      av_frame_free(&frame);
      av_packet_free(&packet);
      avcodec_free_context(&codec);
      avformat_close_input(format);
    }
  } c{&format};
  if ((rc = avformat_find_stream_info(format, nullptr)) < 0) fail(AvError(rc));
  const AVCodec* decoder = nullptr;
  const int stream = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (stream < 0 || decoder == nullptr) fail("no video stream FFmpeg can decode");
  c.codec = avcodec_alloc_context3(decoder);
  if (!c.codec || !c.packet || !c.frame) fail("out of memory");
  avcodec_parameters_to_context(c.codec, format->streams[stream]->codecpar);
  c.codec->thread_count = 1;
  if ((rc = avcodec_open2(c.codec, decoder, nullptr)) < 0) fail(AvError(rc));
  VideoInfo info;
  info.codec = decoder->name;
  info.fps = av_q2d(format->streams[stream]->avg_frame_rate);
  auto drain = [&]() {
    while ((rc = avcodec_receive_frame(c.codec, c.frame)) == 0) {
      info.width = c.frame->width;
      info.height = c.frame->height;
      ++info.frames;
    }
    if (rc != AVERROR(EAGAIN) && rc != AVERROR_EOF) fail("decoding failed: " + AvError(rc));
  };
  while ((rc = av_read_frame(format, c.packet)) >= 0) {
    if (c.packet->stream_index == stream) {
      rc = avcodec_send_packet(c.codec, c.packet);
      av_packet_unref(c.packet);
      if (rc < 0) fail("decoding failed: " + AvError(rc));
      drain();
    } else {
      av_packet_unref(c.packet);
    }
  }
  avcodec_send_packet(c.codec, nullptr);
  drain();
  return info;
}

}  // namespace flam::render
