// Test helper: decodes an MP4 with libavformat/libavcodec (the real thing, no mocks)
// and lists its top-level boxes. Header-only, so other stages' tests can include it.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace omokage::testing {

struct DecodedFrame {
  double time = 0;              ///< seconds, from the frame's pts
  std::vector<std::uint8_t> bgr;  ///< height rows of width BGR pixels, packed
};

struct ProbedVideo {
  std::string codec;       ///< e.g. "h264"
  std::string pixel_format;  ///< e.g. "yuv420p"
  int width = 0, height = 0;
  double duration = 0;     ///< seconds (container)
  double frame_rate = 0;   ///< avg_frame_rate
  bool has_audio = false;
  std::string audio_codec;
  std::vector<DecodedFrame> frames;  ///< in presentation order
};

/// Decodes every video frame of `path` (converted to BGR). Throws std::runtime_error.
inline ProbedVideo ProbeVideo(const std::string& path) {
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) {
    throw std::runtime_error("cannot open " + path);
  }
  struct Closer {
    AVFormatContext*& f;
    ~Closer() { avformat_close_input(&f); }
  } closer{fmt};
  if (avformat_find_stream_info(fmt, nullptr) < 0) throw std::runtime_error("no stream info");
  const int vi = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (vi < 0) throw std::runtime_error("no video stream");
  ProbedVideo out;
  for (unsigned i = 0; i < fmt->nb_streams; ++i) {
    if (fmt->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_AUDIO) {
      out.has_audio = true;
      out.audio_codec = avcodec_get_name(fmt->streams[i]->codecpar->codec_id);
    }
  }
  AVStream* st = fmt->streams[vi];
  out.codec = avcodec_get_name(st->codecpar->codec_id);
  const char* pf = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
  out.pixel_format = pf ? pf : "";
  out.width = st->codecpar->width;
  out.height = st->codecpar->height;
  out.duration = fmt->duration > 0 ? fmt->duration / double(AV_TIME_BASE) : 0;
  out.frame_rate = av_q2d(st->avg_frame_rate);

  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, st->codecpar);
  if (avcodec_open2(dec, codec, nullptr) < 0) throw std::runtime_error("cannot open decoder");
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto drain = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      sws = sws_getCachedContext(sws, frame->width, frame->height,
                                 static_cast<AVPixelFormat>(frame->format), frame->width,
                                 frame->height, AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr,
                                 nullptr);
      DecodedFrame d;
      d.time = frame->best_effort_timestamp * av_q2d(st->time_base);
      d.bgr.resize(size_t(frame->width) * frame->height * 3);
      std::uint8_t* dst[1] = {d.bgr.data()};
      const int dst_stride[1] = {frame->width * 3};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
      out.frames.push_back(std::move(d));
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

/// The four-letter types of the file's top-level MP4 boxes, in file order.
inline std::vector<std::string> TopLevelBoxes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::uint64_t file_size = static_cast<std::uint64_t>(in.tellg());
  std::vector<std::string> boxes;
  std::uint64_t at = 0;
  while (at + 8 <= file_size) {
    in.seekg(static_cast<std::streamoff>(at));
    unsigned char head[16] = {};
    in.read(reinterpret_cast<char*>(head), 16);
    std::uint64_t size = (std::uint64_t(head[0]) << 24) | (head[1] << 16) | (head[2] << 8) | head[3];
    boxes.emplace_back(reinterpret_cast<char*>(head + 4), 4);
    if (size == 1) {  // 64-bit size follows the type
      size = 0;
      for (int i = 8; i < 16; ++i) size = (size << 8) | head[i];
    } else if (size == 0) {  // to the end of the file
      size = file_size - at;
    }
    if (size < 8) break;
    at += size;
  }
  return boxes;
}

/// Peak signal-to-noise ratio in dB between two same-sized 8-bit buffers (99 when equal).
inline double Psnr(const std::uint8_t* a, const std::uint8_t* b, size_t n) {
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    const double d = double(a[i]) - double(b[i]);
    sum += d * d;
  }
  if (sum == 0) return 99;
  const double mse = sum / double(n);
  return 10 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace omokage::testing
