// Test helper: decodes a video with alpha (ProRes 4444 in MOV, VP9 in WebM) with
// libavformat/libavcodec and gives every frame's colour and alpha as 8-bit planes.
// Header-only, so the render tests can include it.
//
// FFmpeg's own VP9 decoder ignores the alpha, which WebM carries as a second VP9 stream
// in each block's BlockAdditional; libavcodec's libvpx-vp9 decoder decodes both and
// gives yuva420p, so a VP9 stream is decoded with that one.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "mp4_probe.h"

namespace omokage::testing {

struct AlphaFrame {
  double time = 0;  ///< seconds
  cv::Mat bgr;      ///< CV_8UC3
  cv::Mat alpha;    ///< CV_8U; a 10-bit plane rounded to 8 bits
};

struct ProbedAlphaVideo {
  StreamCounts streams;
  std::string codec;         ///< of the video stream, e.g. "prores"
  std::string decoder;       ///< the decoder used, e.g. "libvpx-vp9"
  std::string pixel_format;  ///< what the decoder gave, e.g. "yuva444p10le"
  std::string audio_codec;   ///< of the first audio stream, empty without one
  std::vector<AlphaFrame> frames;
};

/// The alpha plane of a decoded frame as 8 bits (empty when the format has none).
inline cv::Mat AlphaPlane(const AVFrame* frame) {
  const AVPixFmtDescriptor* d = av_pix_fmt_desc_get(static_cast<AVPixelFormat>(frame->format));
  if (!d || !(d->flags & AV_PIX_FMT_FLAG_ALPHA)) return {};
  const int plane = d->comp[3].plane, depth = d->comp[3].depth;
  cv::Mat alpha(frame->height, frame->width, CV_8U);
  for (int y = 0; y < frame->height; ++y) {
    const std::uint8_t* row = frame->data[plane] + std::ptrdiff_t(y) * frame->linesize[plane];
    for (int x = 0; x < frame->width; ++x) {
      if (depth == 8) {
        alpha.at<std::uint8_t>(y, x) = row[x];
      } else {
        const int v = reinterpret_cast<const std::uint16_t*>(row)[x];
        const int top = (1 << depth) - 1;
        alpha.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((v * 255 + top / 2) / top);
      }
    }
  }
  return alpha;
}

/// Decodes every video frame of `path`. Throws std::runtime_error.
inline ProbedAlphaVideo ProbeAlphaVideo(const std::string& path) {
  const OpenedMp4 file(path);
  AVFormatContext* fmt = file.get();
  const int vi = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (vi < 0) throw std::runtime_error("no video stream in " + path);
  ProbedAlphaVideo out;
  out.streams = file.Counts();
  const int ai = av_find_best_stream(fmt, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (ai >= 0) out.audio_codec = avcodec_get_name(fmt->streams[ai]->codecpar->codec_id);
  AVStream* st = fmt->streams[vi];
  out.codec = avcodec_get_name(st->codecpar->codec_id);
  const AVCodec* codec = st->codecpar->codec_id == AV_CODEC_ID_VP9
                             ? avcodec_find_decoder_by_name("libvpx-vp9")
                             : avcodec_find_decoder(st->codecpar->codec_id);
  if (!codec) throw std::runtime_error("no decoder for " + out.codec);
  out.decoder = codec->name;
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, st->codecpar);
  if (avcodec_open2(dec, codec, nullptr) < 0) throw std::runtime_error("cannot open decoder");
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto drain = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      const auto format = static_cast<AVPixelFormat>(frame->format);
      const char* name = av_get_pix_fmt_name(format);
      out.pixel_format = name ? name : "";
      sws = sws_getCachedContext(sws, frame->width, frame->height, format, frame->width,
                                 frame->height, AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr,
                                 nullptr);
      AlphaFrame f;
      f.time = frame->best_effort_timestamp * av_q2d(st->time_base);
      f.bgr.create(frame->height, frame->width, CV_8UC3);
      std::uint8_t* dst[1] = {f.bgr.data};
      const int dst_stride[1] = {static_cast<int>(f.bgr.step)};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
      f.alpha = AlphaPlane(frame);
      out.frames.push_back(std::move(f));
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == vi) {
      avcodec_send_packet(dec, pkt);
      drain();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(dec, nullptr);
  drain();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  return out;
}

}  // namespace omokage::testing
