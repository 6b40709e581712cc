#pragma once
// Owning handles and error text for libav objects; private to the video files.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <stdexcept>
#include <string>

namespace mrta::render {

struct AvDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
  void operator()(AVFrame* f) const { av_frame_free(&f); }
  void operator()(AVPacket* p) const { av_packet_free(&p); }
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};

/// Closes an input opened with avformat_open_input.
struct AvInputCloser {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};

/// Closes an output's file (when open) and frees the muxer.
struct AvOutputCloser {
  void operator()(AVFormatContext* f) const {
    if (f->pb != nullptr && !(f->oformat->flags & AVFMT_NOFILE)) avio_closep(&f->pb);
    avformat_free_context(f);
  }
};

using CodecContextPtr = std::unique_ptr<AVCodecContext, AvDeleter>;
using FramePtr = std::unique_ptr<AVFrame, AvDeleter>;
using PacketPtr = std::unique_ptr<AVPacket, AvDeleter>;
using SwsPtr = std::unique_ptr<SwsContext, AvDeleter>;
using InputPtr = std::unique_ptr<AVFormatContext, AvInputCloser>;
using OutputPtr = std::unique_ptr<AVFormatContext, AvOutputCloser>;

/// libav's message for an error code.
inline std::string av_error_text(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

/// Throws std::runtime_error "`what`: <libav message>" when `err` is negative; returns it otherwise.
inline int av_check(int err, const std::string& what) {
  if (err < 0) throw std::runtime_error(what + ": " + av_error_text(err));
  return err;
}

}  // namespace mrta::render
