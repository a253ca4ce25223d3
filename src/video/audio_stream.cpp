// Audio beside the video, following doc/examples/mux.c and transcode_aac.c: the track's
// mono float samples go through libswresample into the encoder's float format and rate,
// collect in a FIFO, and leave it one encoder frame (1024 samples for AAC, 960 for Opus)
// at a time.
#include "video/audio_stream.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/audio_fifo.h>
#include <libavutil/channel_layout.h>
#include <libswresample/swresample.h>
}

#include <algorithm>
#include <cmath>
#include <string>

#include "util/error.h"
#include "util/libav_handles.h"

namespace omokage {
namespace {

void Check(int code, const std::string& what) { libav::Check(code, "audio: " + what); }

// Input samples fed to the resampler per call: bounds the memory a WriteUntil needs.
constexpr int kChunk = 4096;
constexpr int64_t kBitRate = 96000;  // bits per second: clear speech in mono AAC-LC or Opus

// The track's own rate when the encoder takes it (no resampling), else 48 kHz.
int OutputRate(const AVCodec* codec, int track_rate) {
  const int* rates = codec->supported_samplerates;
  if (rates == nullptr) return track_rate;
  bool has_48k = false;
  for (; *rates != 0; ++rates) {
    if (*rates == track_rate) return track_rate;
    has_48k = has_48k || *rates == 48000;
  }
  return has_48k ? 48000 : 44100;
}

}  // namespace

struct AudioStream::State {
  AVFormatContext* format = nullptr;
  const Sound* track = nullptr;
  AVStream* stream = nullptr;  // owned by format
  libav::Codec codec;
  libav::Swr swr;
  libav::Fifo fifo;
  libav::Frame frame;
  libav::Packet packet;
  int64_t consumed = 0;  // track samples given to the resampler
  int64_t next_pts = 0;  // output samples given to the encoder (codec time base)
  bool finished = false;

  void Feed(int64_t end_sample);
  void EncodeFrames(bool all);
  void Send(const AVFrame* f);
};

AudioStream::AudioStream(AVFormatContext* format, const Sound& track, AudioCodec kind)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.format = format;
  s.track = &track;
  if (track.sample_rate <= 0) throw Failure("audio: the track has no sample rate");
  const bool aac = kind == AudioCodec::kAac;
  const AVCodec* codec = avcodec_find_encoder_by_name(aac ? "aac" : "libopus");
  if (codec == nullptr) {
    throw Failure(aac ? "audio: this FFmpeg has no native AAC encoder"
                      : "audio: this FFmpeg has no libopus encoder; install libavcodec with "
                        "libopus");
  }
  s.codec.reset(avcodec_alloc_context3(codec));
  if (!s.codec) throw Failure("audio: out of memory allocating the audio encoder");
  AVCodecContext* c = s.codec.get();
  // Planar and packed float are the same thing in mono: the native AAC encoder takes the
  // one, libopus the other.
  c->sample_fmt = aac ? AV_SAMPLE_FMT_FLTP : AV_SAMPLE_FMT_FLT;
  c->sample_rate = OutputRate(codec, track.sample_rate);
  av_channel_layout_default(&c->ch_layout, 1);
  c->bit_rate = kBitRate;
  c->time_base = AVRational{1, c->sample_rate};  // one tick per sample
  if (format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  Check(avcodec_open2(c, codec, nullptr), "cannot open the audio encoder");

  s.stream = avformat_new_stream(format, nullptr);
  if (s.stream == nullptr) throw Failure("audio: out of memory adding the audio stream");
  s.stream->time_base = c->time_base;
  Check(avcodec_parameters_from_context(s.stream->codecpar, c),
        "cannot copy the encoder parameters to the stream");

  AVChannelLayout mono;
  av_channel_layout_default(&mono, 1);
  SwrContext* swr = nullptr;
  Check(swr_alloc_set_opts2(&swr, &c->ch_layout, c->sample_fmt, c->sample_rate, &mono,
                            AV_SAMPLE_FMT_FLT, track.sample_rate, 0, nullptr),
        "cannot set up the resampler");
  s.swr.reset(swr);
  Check(swr_init(swr), "cannot start the resampler");
  s.fifo.reset(av_audio_fifo_alloc(c->sample_fmt, 1, c->frame_size));
  s.frame.reset(av_frame_alloc());
  s.packet.reset(av_packet_alloc());
  if (!s.fifo || !s.frame || !s.packet) throw Failure("audio: out of memory");
}

AudioStream::~AudioStream() = default;

void AudioStream::Open() {
  // Nothing to set up: packets are rescaled to the stream's time base as they are
  // written, whatever the muxer chose in avformat_write_header.
}

// Resamples track samples [consumed, end_sample) into the FIFO, kChunk at a time.
void AudioStream::State::Feed(int64_t end_sample) {
  while (consumed < end_sample) {
    const int n = static_cast<int>(std::min<int64_t>(kChunk, end_sample - consumed));
    float chunk[kChunk];
    track->Read(consumed, n, chunk);  // silence between spoken spans is read as zeros
    const auto* in = reinterpret_cast<const uint8_t*>(chunk);
    const int capacity = swr_get_out_samples(swr.get(), n);
    std::vector<float> out(std::max(capacity, 1));
    uint8_t* planes[1] = {reinterpret_cast<uint8_t*>(out.data())};
    const int got = swr_convert(swr.get(), planes, capacity, &in, n);
    Check(got, "resampling failed");
    // The track is in [-1, 1]; keep a bad sample from reaching the encoder as NaN.
    for (int i = 0; i < got; ++i) out[i] = std::isfinite(out[i]) ? out[i] : 0.0f;
    Check(av_audio_fifo_write(fifo.get(), reinterpret_cast<void**>(planes), got), "FIFO write");
    consumed += n;
    EncodeFrames(false);
  }
}

// Encodes whole frames from the FIFO; with `all`, the last partial frame too.
void AudioStream::State::EncodeFrames(bool all) {
  const int frame_size = codec->frame_size;
  while (av_audio_fifo_size(fifo.get()) >= frame_size ||
         (all && av_audio_fifo_size(fifo.get()) > 0)) {
    const int n = std::min(frame_size, av_audio_fifo_size(fifo.get()));
    AVFrame* f = frame.get();
    av_frame_unref(f);
    f->nb_samples = n;
    f->format = codec->sample_fmt;
    f->sample_rate = codec->sample_rate;
    Check(av_channel_layout_copy(&f->ch_layout, &codec->ch_layout), "channel layout");
    Check(av_frame_get_buffer(f, 0), "out of memory for an audio frame");
    Check(av_audio_fifo_read(fifo.get(), reinterpret_cast<void**>(f->data), n), "FIFO read");
    f->pts = next_pts;
    next_pts += n;
    Send(f);
  }
}

// Sends a frame (null: flush) and writes every packet the encoder returns.
void AudioStream::State::Send(const AVFrame* f) {
  Check(avcodec_send_frame(codec.get(), f), "encoding failed");
  while (true) {
    const int got = avcodec_receive_packet(codec.get(), packet.get());
    if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
    Check(got, "encoding failed");
    av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    // The muxer takes the packet's data and leaves `packet` blank for the next one.
    Check(av_interleaved_write_frame(format, packet.get()), "cannot write the audio (disk full?)");
  }
}

void AudioStream::WriteUntil(double seconds) {
  State& s = *state_;
  if (s.finished || !std::isfinite(seconds) || seconds <= 0) return;
  const int64_t total = s.track->length;
  const int64_t end = std::min<int64_t>(total, std::llround(seconds * s.track->sample_rate));
  s.Feed(end);
}

void AudioStream::Finish(double end_seconds) {
  State& s = *state_;
  if (s.finished) return;
  s.finished = true;
  const int64_t total = s.track->length;
  int64_t end = total;
  if (std::isfinite(end_seconds)) {
    end = std::clamp<int64_t>(std::llround(end_seconds * s.track->sample_rate), 0, total);
  }
  s.Feed(end);
  // Drain the resampler's delay, then cut the output at exactly `end` in output samples.
  const int64_t wanted = av_rescale(s.consumed, s.codec->sample_rate, s.track->sample_rate);
  const int delayed = swr_get_out_samples(s.swr.get(), 0);
  if (delayed > 0) {
    std::vector<float> out(delayed);
    uint8_t* planes[1] = {reinterpret_cast<uint8_t*>(out.data())};
    const int got = swr_convert(s.swr.get(), planes, delayed, nullptr, 0);
    Check(got, "resampling failed");
    Check(av_audio_fifo_write(s.fifo.get(), reinterpret_cast<void**>(planes), got), "FIFO write");
  }
  const int64_t have = s.next_pts + av_audio_fifo_size(s.fifo.get());
  if (have > wanted) {
    const int keep = static_cast<int>(std::max<int64_t>(0, wanted - s.next_pts));
    // av_audio_fifo has no "truncate": read what is kept, discard the rest.
    std::vector<float> kept(std::max(keep, 1));
    uint8_t* planes[1] = {reinterpret_cast<uint8_t*>(kept.data())};
    av_audio_fifo_read(s.fifo.get(), reinterpret_cast<void**>(planes), keep);
    av_audio_fifo_reset(s.fifo.get());
    Check(av_audio_fifo_write(s.fifo.get(), reinterpret_cast<void**>(planes), keep), "FIFO write");
  }
  s.EncodeFrames(true);
  s.Send(nullptr);
}

}  // namespace omokage
