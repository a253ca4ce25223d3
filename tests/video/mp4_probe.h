// Test helper: decodes an MP4's video or audio with libavformat/libavcodec (the real
// thing, no mocks) and lists its top-level boxes. Header-only, so other stages' tests
// can include it.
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
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace omokage::testing {

struct DecodedFrame {
  double time = 0;                ///< seconds, from the frame's pts
  std::vector<std::uint8_t> bgr;  ///< height rows of width BGR pixels, packed
};

/// How many streams of each kind a file has.
struct StreamCounts {
  int video = 0;
  int audio = 0;
  int other = 0;
  int subtitle = 0;
  bool operator==(const StreamCounts&) const = default;
};

/// A video's streams with a voice: one video, one voice, nothing else.
constexpr StreamCounts kVideoAndVoice{1, 1, 0};
/// A talking MP4's: also the spoken lines as a subtitle track.
constexpr StreamCounts kVideoVoiceAndSubtitles{1, 1, 0, 1};

inline std::ostream& operator<<(std::ostream& out, const StreamCounts& s) {
  return out << s.video << " video, " << s.audio << " audio, " << s.subtitle << " subtitle, "
             << s.other << " other";
}

struct ProbedVideo {
  StreamCounts streams;
  std::string codec;         ///< e.g. "h264"
  std::string pixel_format;  ///< e.g. "yuv420p"
  int width = 0, height = 0;
  double duration = 0;               ///< seconds (container)
  double frame_rate = 0;             ///< avg_frame_rate
  std::vector<DecodedFrame> frames;  ///< in presentation order
};

struct ProbedAudio {
  StreamCounts streams;
  std::string codec;             ///< of the first audio stream, e.g. "aac"
  int sample_rate = 0;           ///< Hz
  double container_seconds = 0;  ///< the whole file's duration
  double stream_seconds = 0;     ///< the audio stream's duration as the file states it (its
                                 ///< edit list hides the encoder's priming and padding)
  std::vector<float> samples;    ///< the first audio stream decoded (first channel); libav
                                 ///< drops the encoder's priming but keeps the last frame's
                                 ///< padding, so this may run up to 1024 samples long

  double DecodedSeconds() const {
    return sample_rate > 0 ? double(samples.size()) / sample_rate : 0;
  }
};

/// An open input file, closed on destruction. Throws std::runtime_error.
class OpenedMp4 {
 public:
  explicit OpenedMp4(const std::string& path) {
    if (avformat_open_input(&format_, path.c_str(), nullptr, nullptr) < 0) {
      throw std::runtime_error("cannot open " + path);
    }
    if (avformat_find_stream_info(format_, nullptr) < 0) {
      avformat_close_input(&format_);
      throw std::runtime_error("no stream info in " + path);
    }
  }
  ~OpenedMp4() { avformat_close_input(&format_); }
  OpenedMp4(const OpenedMp4&) = delete;
  OpenedMp4& operator=(const OpenedMp4&) = delete;

  AVFormatContext* get() const { return format_; }

  StreamCounts Counts() const {
    StreamCounts counts;
    for (unsigned i = 0; i < format_->nb_streams; ++i) {
      const AVMediaType type = format_->streams[i]->codecpar->codec_type;
      if (type == AVMEDIA_TYPE_VIDEO) {
        ++counts.video;
      } else if (type == AVMEDIA_TYPE_AUDIO) {
        ++counts.audio;
      } else if (type == AVMEDIA_TYPE_SUBTITLE) {
        ++counts.subtitle;
      } else {
        ++counts.other;
      }
    }
    return counts;
  }

 private:
  AVFormatContext* format_ = nullptr;
};

/// Decodes the first audio stream of `path` (the file may have no video). Throws
/// std::runtime_error when the file cannot be read; no audio stream gives no samples.
inline ProbedAudio ProbeAudio(const std::string& path) {
  const OpenedMp4 file(path);
  AVFormatContext* fmt = file.get();
  ProbedAudio out;
  out.streams = file.Counts();
  out.container_seconds = fmt->duration > 0 ? fmt->duration / double(AV_TIME_BASE) : 0;
  const int ai = av_find_best_stream(fmt, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (ai < 0) return out;
  const AVStream* stream = fmt->streams[ai];
  if (stream->duration > 0) out.stream_seconds = stream->duration * av_q2d(stream->time_base);
  const AVCodecParameters* par = stream->codecpar;
  const AVCodec* codec = avcodec_find_decoder(par->codec_id);
  if (codec == nullptr) throw std::runtime_error("no decoder for the audio of " + path);
  out.codec = codec->name;
  out.sample_rate = par->sample_rate;
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, par);
  if (avcodec_open2(dec, codec, nullptr) < 0) {
    avcodec_free_context(&dec);
    throw std::runtime_error("cannot open the audio decoder");
  }
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(dec, frame) >= 0) {
      const auto* plane = reinterpret_cast<const float*>(frame->extended_data[0]);
      out.samples.insert(out.samples.end(), plane, plane + frame->nb_samples);
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == ai && avcodec_send_packet(dec, pkt) >= 0) drain();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(dec, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  return out;
}

/// One cue of a subtitle track: its time (seconds) and its text.
struct ProbedCue {
  double start = 0, end = 0;
  std::string text;
};

/// Decodes the first subtitle stream of `path`: its codec's name and cues (none without
/// one). Throws std::runtime_error when the file cannot be read.
inline std::vector<ProbedCue> ProbeSubtitles(const std::string& path, std::string* codec_name) {
  const OpenedMp4 file(path);
  AVFormatContext* fmt = file.get();
  std::vector<ProbedCue> cues;
  const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_SUBTITLE, -1, -1, nullptr, 0);
  if (si < 0) return cues;
  const AVStream* stream = fmt->streams[si];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (codec == nullptr) throw std::runtime_error("no decoder for the subtitles of " + path);
  *codec_name = codec->name;
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, stream->codecpar);
  dec->pkt_timebase = stream->time_base;
  if (avcodec_open2(dec, codec, nullptr) < 0) {
    avcodec_free_context(&dec);
    throw std::runtime_error("cannot open the subtitle decoder");
  }
  AVPacket* pkt = av_packet_alloc();
  while (av_read_frame(fmt, pkt) >= 0) {
    AVSubtitle sub{};
    int got = 0;
    if (pkt->stream_index == si && avcodec_decode_subtitle2(dec, &sub, &got, pkt) >= 0 && got) {
      ProbedCue cue;
      cue.start = pkt->pts * av_q2d(stream->time_base);
      cue.end = cue.start + pkt->duration * av_q2d(stream->time_base);
      // ASS events: the text follows the eighth comma.
      const std::string ass = sub.num_rects > 0 && sub.rects[0]->ass ? sub.rects[0]->ass : "";
      size_t at = 0;
      for (int commas = 0; commas < 8 && at != std::string::npos; ++commas) {
        at = ass.find(',', at);
        if (at != std::string::npos) ++at;
      }
      cue.text = at == std::string::npos ? ass : ass.substr(at);
      cues.push_back(cue);
      avsubtitle_free(&sub);
    }
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  return cues;
}

/// Decodes every video frame of `path` (converted to BGR). Throws std::runtime_error.
inline ProbedVideo ProbeVideo(const std::string& path) {
  const OpenedMp4 file(path);
  AVFormatContext* fmt = file.get();
  const int vi = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (vi < 0) throw std::runtime_error("no video stream");
  ProbedVideo out;
  out.streams = file.Counts();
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
      sws = sws_getCachedContext(
          sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
          frame->height, AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr, nullptr);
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
    std::uint64_t size =
        (std::uint64_t(head[0]) << 24) | (head[1] << 16) | (head[2] << 8) | head[3];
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
