// Test helper: real audio files written with libavformat/libavcodec's own encoders (FLAC,
// MP3, Ogg Vorbis, Ogg Opus, M4A AAC, WAV PCM), the container chosen by the file name.
// Header-only: the test build compiles *_test.cpp files only.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libswresample/swresample.h>
}

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "lag_correlation.h"
#include "util/libav_handles.h"

namespace omokage::testing {

/// Whether this libavcodec has the encoder `name` ("flac", "libmp3lame", "libvorbis",
/// "libopus", "aac", "pcm_s24le", ...).
inline bool HasEncoder(const std::string& name) {
  return avcodec_find_encoder_by_name(name.c_str()) != nullptr;
}

namespace detail {

inline void Must(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error("EncodeAudio: " + what + ": " + libav::ErrorText(code));
}

// Sends `frame` (null: flush) and writes every packet that comes out.
inline void Encode(AVFormatContext* format, AVCodecContext* codec, AVStream* stream,
                   const AVFrame* frame, AVPacket* packet) {
  Must(avcodec_send_frame(codec, frame), "encoding");
  while (true) {
    const int got = avcodec_receive_packet(codec, packet);
    if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
    Must(got, "encoding");
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    Must(av_interleaved_write_frame(format, packet), "writing");
  }
}

}  // namespace detail

/// Writes `channels` (each the same length, samples in [-1, 1]) at `rate` Hz to `path`
/// with the encoder `encoder`, in the container its name asks for (.flac, .mp3, .ogg,
/// .opus, .m4a, .wav, .mka), lossy ones at 4 bits per sample up to 128 kbit/s (what
/// libvorbis takes at 8 kHz too). Throws std::runtime_error when libav refuses.
inline void EncodeAudio(const std::string& path, const std::string& encoder,
                        const std::vector<std::vector<float>>& channels, int rate) {
  using detail::Must;
  const AVCodec* codec = avcodec_find_encoder_by_name(encoder.c_str());
  if (codec == nullptr) throw std::runtime_error("EncodeAudio: no encoder " + encoder);
  AVFormatContext* raw = nullptr;
  Must(avformat_alloc_output_context2(&raw, nullptr, nullptr, path.c_str()), "container");
  const libav::Format format(raw);
  const libav::Codec context(avcodec_alloc_context3(codec));
  AVCodecContext* c = context.get();
  c->sample_fmt = codec->sample_fmts ? codec->sample_fmts[0] : AV_SAMPLE_FMT_S16;
  c->sample_rate = rate;
  av_channel_layout_default(&c->ch_layout, static_cast<int>(channels.size()));
  c->bit_rate = std::min(128000, 4 * rate);
  c->time_base = AVRational{1, rate};
  if (raw->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  Must(avcodec_open2(c, codec, nullptr), "opening " + encoder);
  AVStream* stream = avformat_new_stream(raw, nullptr);
  stream->time_base = c->time_base;
  Must(avcodec_parameters_from_context(stream->codecpar, c), "stream parameters");
  Must(avio_open(&raw->pb, path.c_str(), AVIO_FLAG_WRITE), "opening " + path);
  Must(avformat_write_header(raw, nullptr), "header");

  // Planar float in, the encoder's format out, at the same rate (so nothing is delayed).
  SwrContext* swr_raw = nullptr;
  Must(swr_alloc_set_opts2(&swr_raw, &c->ch_layout, c->sample_fmt, rate, &c->ch_layout,
                           AV_SAMPLE_FMT_FLTP, rate, 0, nullptr),
       "converter");
  const libav::Swr swr(swr_raw);
  Must(swr_init(swr_raw), "converter");
  const int frame_size = c->frame_size > 0 ? c->frame_size : 1024;
  const libav::Frame frame(av_frame_alloc());
  const libav::Packet packet(av_packet_alloc());
  const size_t length = channels.empty() ? 0 : channels[0].size();
  int64_t pts = 0;
  for (size_t at = 0; at < length; at += frame_size) {
    const int n = static_cast<int>(std::min<size_t>(frame_size, length - at));
    av_frame_unref(frame.get());
    frame->nb_samples = n;
    frame->format = c->sample_fmt;
    frame->sample_rate = rate;
    Must(av_channel_layout_copy(&frame->ch_layout, &c->ch_layout), "layout");
    Must(av_frame_get_buffer(frame.get(), 0), "frame");
    std::vector<const uint8_t*> in;
    for (const auto& channel : channels) {
      in.push_back(reinterpret_cast<const uint8_t*>(channel.data() + at));
    }
    Must(swr_convert(swr_raw, frame->extended_data, n, in.data(), n), "converting");
    frame->pts = pts;
    pts += n;
    detail::Encode(raw, c, stream, frame.get(), packet.get());
  }
  detail::Encode(raw, c, stream, nullptr, packet.get());
  Must(av_write_trailer(raw), "trailer");
}

/// EncodeAudio of one channel.
inline void EncodeMono(const std::string& path, const std::string& encoder,
                       const std::vector<float>& samples, int rate) {
  EncodeAudio(path, encoder, {samples}, rate);
}

/// `in` at `from` Hz linearly interpolated to `to` Hz (for sources with little above
/// the lower rate's half).
inline std::vector<float> LinearResampled(const std::vector<float>& in, int from, int to) {
  const auto n = static_cast<size_t>(std::llround(double(in.size()) * to / from));
  std::vector<float> out(n);
  for (size_t i = 0; i < n && !in.empty(); ++i) {
    const double x = double(i) * from / to;
    const size_t j = std::min(static_cast<size_t>(x), in.size() - 1);
    const double f = x - double(j);
    const float next = j + 1 < in.size() ? in[j + 1] : in[j];
    out[i] = static_cast<float>(in[j] * (1 - f) + next * f);
  }
  return out;
}

/// The highest correlation of `a` against `b` shifted by -max_lag..max_lag samples, and
/// the lag that gives it (b[i + lag] matches a[i]).
struct BestLag {
  double correlation = -1;
  int lag = 0;
};
inline BestLag BestCorrelation(const std::vector<float>& a, const std::vector<float>& b,
                               int max_lag) {
  BestLag best;
  for (int lag = -max_lag; lag <= max_lag; ++lag) {
    const double r = LagCorrelation(a, b, lag);
    if (r > best.correlation) best = {r, lag};
  }
  return best;
}

}  // namespace omokage::testing
