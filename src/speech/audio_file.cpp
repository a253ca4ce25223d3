// Following doc/examples/demux_decode.c and resample_audio.c of FFmpeg: the file is
// opened by libavformat, its first audio stream decoded frame by frame by libavcodec, and
// (for ReadAudioMono) each frame averaged to mono and resampled by libswresample as it
// comes, so memory grows with the audio's length only, never with what a header claims.
#include "speech/audio_file.h"

extern "C" {
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
}

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <sstream>

#include "util/error.h"
#include "util/input_file.h"
#include "util/libav_handles.h"

namespace omokage {
namespace {

constexpr char kFormats[] = "WAV, FLAC, MP3, Ogg, Opus, M4A";
constexpr char kConvert[] = "convert it, e.g. ffmpeg -i IN -c:a flac OUT.flac";

// The demuxers a recording may come through: audio containers, and MP4 or Matroska for
// the sound of a video. Playlists (HLS, concat) are not among them: they would open other
// files or URLs than the one named.
constexpr char kDemuxers[] =
    "wav,w64,flac,mp3,ogg,mov,matroska,aac,aiff,caf,au,wv,ape,tta,asf,ac3,eac3,dts,amr,voc";

constexpr int kMinRate = 1000;
constexpr int kMaxRate = 384000;
constexpr int kMaxChannels = 64;  // libswresample's own limit

[[noreturn]] void Bad(const std::string& path, const std::string& what) {
  throw InputError("the recording " + path + ": " + what);
}

std::string Seconds(double s) {
  std::ostringstream os;
  os.precision(3);
  os << std::fixed << s;
  return os.str() + " s";
}

// libav reports damage on stderr as it meets it; here every problem becomes one InputError
// line instead.
void QuietLibav() {
  if (av_log_get_level() > AV_LOG_FATAL) av_log_set_level(AV_LOG_FATAL);
}

// The checks every input file gets (util/input_file.h), then a recording's own: a regular
// file (it is read twice, when checked and when rendered), not empty, not too large.
void CheckFile(const std::string& path) {
  try {
    CheckInputFile(path, "check the audio: path (relative to the timeline)");
  } catch (const InputError& e) {
    throw InputError(std::string("the recording ") + e.what());
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    Bad(path,
        "is a pipe, not a file; a recording is read twice (checked, then rendered), "
        "so give a file");
  }
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) Bad(path, "cannot be measured: " + ec.message() + "; check the file");
  if (bytes == 0) Bad(path, "is empty (0 bytes); give a recording with sound");
  if (bytes > kMaxSoundFileBytes) {
    Bad(path, "is larger than " + ByteCount(kMaxSoundFileBytes) +
                  ", the limit for a recording; cut it into several lines");
  }
}

[[noreturn]] void NotAudio(const std::string& path, int code) {
  std::string why;
  // Permission denied is worth saying; "invalid data" or "invalid argument" (a demuxer not
  // allowed) only repeat the message.
  if (code != AVERROR_INVALIDDATA && code != AVERROR(EINVAL))
    why = " (libav: " + libav::ErrorText(code) + ")";
  Bad(path,
      std::string("not an audio file libav can read (") + kFormats + ")" + why + "; " + kConvert);
}

// The first token of a demuxer's name: "mov" for "mov,mp4,m4a,3gp,3g2,mj2".
std::string FormatName(const AVInputFormat* format) {
  const std::string name = format->name;
  return name.substr(0, name.find(','));
}

// An opened file: its demuxer, the audio stream chosen and its decoder.
struct OpenedAudio {
  libav::InputFormat format;
  libav::Codec decoder;
  int stream = -1;
  AudioInfo info;  // format, codec, and the stream's parameters as the file states them
};

std::string StreamKinds(const AVFormatContext* format) {
  int video = 0, other = 0;
  for (unsigned i = 0; i < format->nb_streams; ++i) {
    ++(format->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO ? video : other);
  }
  if (video + other == 0) return "no streams at all";
  return std::to_string(video) + " video and " + std::to_string(other) + " other streams";
}

// The estimate of the stream's length the container gives, in frames (0 when none).
long long EstimatedFrames(const AVFormatContext* format, const AVStream* stream, int rate) {
  if (stream->duration > 0) return av_rescale_q(stream->duration, stream->time_base, {1, rate});
  if (format->duration > 0) return av_rescale(format->duration, rate, AV_TIME_BASE);
  return 0;
}

void OpenDecoder(const std::string& path, OpenedAudio& audio) {
  const AVStream* stream = audio.format->streams[audio.stream];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (codec == nullptr) {
    Bad(path,
        "holds " + audio.info.codec + " audio, which this libavcodec cannot decode; " + kConvert);
  }
  audio.decoder.reset(avcodec_alloc_context3(codec));
  if (!audio.decoder) throw Failure("out of memory opening an audio decoder");
  libav::Check(avcodec_parameters_to_context(audio.decoder.get(), stream->codecpar),
               "audio decoder parameters");
  const int opened = avcodec_open2(audio.decoder.get(), codec, nullptr);
  if (opened < 0) {
    Bad(path, "its " + audio.info.codec + " audio cannot be decoded (libav: " +
                  libav::ErrorText(opened) + "); " + kConvert);
  }
}

OpenedAudio Open(const std::string& path) {
  CheckFile(path);
  QuietLibav();
  AVDictionary* options = nullptr;
  av_dict_set(&options, "protocol_whitelist", "file", 0);
  av_dict_set(&options, "format_whitelist", kDemuxers, 0);
  AVFormatContext* raw = nullptr;
  // "file:" so that a name like "concat:a|b" or "http:x" is a file name, nothing else.
  const int opened = avformat_open_input(&raw, ("file:" + path).c_str(), nullptr, &options);
  av_dict_free(&options);
  if (opened < 0) NotAudio(path, opened);
  OpenedAudio audio;
  audio.format.reset(raw);
  const int found = avformat_find_stream_info(raw, nullptr);
  if (found < 0) NotAudio(path, found);
  audio.info.format = FormatName(raw->iformat);
  audio.stream = av_find_best_stream(raw, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (audio.stream < 0) {
    Bad(path, "has no audio stream (a " + audio.info.format + " file with " + StreamKinds(raw) +
                  "); give a file with sound");
  }
  for (unsigned i = 0; i < raw->nb_streams; ++i) {
    if (int(i) != audio.stream) raw->streams[i]->discard = AVDISCARD_ALL;
  }
  const AVStream* stream = raw->streams[audio.stream];
  const AVCodecParameters* par = stream->codecpar;
  audio.info.codec = avcodec_get_name(par->codec_id);
  audio.info.sample_rate = par->sample_rate;
  audio.info.channels = par->ch_layout.nb_channels;
  if (par->sample_rate > 0) audio.info.frames = EstimatedFrames(raw, stream, par->sample_rate);
  OpenDecoder(path, audio);
  return audio;
}

// What every frame of a stream must share: libswresample is set up for the first.
struct Shape {
  int rate = 0;
  int channels = 0;
  int format = -1;
};

Shape ShapeOf(const AVFrame* frame) {
  return {frame->sample_rate, frame->ch_layout.nb_channels, frame->format};
}

void CheckFirstShape(const std::string& path, const Shape& shape) {
  if (shape.rate < kMinRate || shape.rate > kMaxRate) {
    Bad(path, "is at " + std::to_string(shape.rate) + " Hz; give a recording at " +
                  std::to_string(kMinRate) + " to " + std::to_string(kMaxRate) + " Hz");
  }
  if (shape.channels < 1 || shape.channels > kMaxChannels) {
    Bad(path, "has " + std::to_string(shape.channels) + " channels; give a recording of 1 to " +
                  std::to_string(kMaxChannels));
  }
}

void CheckSameShape(const std::string& path, const Shape& first, const Shape& now,
                    long long frames) {
  if (now.rate == first.rate && now.channels == first.channels && now.format == first.format) {
    return;
  }
  Bad(path, "changes from " + std::to_string(first.rate) + " Hz, " +
                std::to_string(first.channels) + " channels to " + std::to_string(now.rate) +
                " Hz, " + std::to_string(now.channels) + " channels at " +
                Seconds(double(frames) / first.rate) +
                "; re-export it as one stream, e.g. ffmpeg -i IN -ar 48000 OUT.flac");
}

[[noreturn]] void Damaged(const std::string& path, long long frames, int rate, int code) {
  const double at = rate > 0 ? double(frames) / rate : 0;
  Bad(path, "is damaged at " + Seconds(at) + " (libav: " + libav::ErrorText(code) +
                "); re-export it or record it again");
}

// Decodes the whole stream, handing each frame to `take`; `info` gets the decoded rate,
// channels and frame count.
void Decode(const std::string& path, OpenedAudio& audio, AudioInfo& info,
            const std::function<void(const AVFrame*)>& take) {
  const libav::Packet packet(av_packet_alloc());
  const libav::Frame frame(av_frame_alloc());
  if (!packet || !frame) throw Failure("out of memory decoding audio");
  AVCodecContext* decoder = audio.decoder.get();
  std::optional<Shape> first;
  info.frames = 0;
  // Frames out of the decoder until it wants more (or is drained).
  const auto receive = [&] {
    while (true) {
      const int got = avcodec_receive_frame(decoder, frame.get());
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      if (got < 0) Damaged(path, info.frames, info.sample_rate, got);
      if (first) {
        CheckSameShape(path, *first, ShapeOf(frame.get()), info.frames);
      } else {
        first = ShapeOf(frame.get());
        CheckFirstShape(path, *first);
        info.sample_rate = first->rate;
        info.channels = first->channels;
      }
      info.frames += frame->nb_samples;
      if (double(info.frames) > kMaxRecordingSeconds * info.sample_rate) {
        Bad(path, "lasts more than " + std::to_string(int(kMaxRecordingSeconds)) +
                      " s, the limit for a recording; cut it into several lines");
      }
      take(frame.get());
      av_frame_unref(frame.get());
    }
  };
  while (true) {
    const int read = av_read_frame(audio.format.get(), packet.get());
    if (read == AVERROR_EOF) break;
    if (read < 0) Damaged(path, info.frames, info.sample_rate, read);
    if (packet->stream_index == audio.stream) {
      const int sent = avcodec_send_packet(decoder, packet.get());
      av_packet_unref(packet.get());
      if (sent < 0) Damaged(path, info.frames, info.sample_rate, sent);
      receive();
    } else {
      av_packet_unref(packet.get());
    }
  }
  libav::Check(avcodec_send_packet(decoder, nullptr), "audio decoder flush");
  receive();
}

// Averages the channels and resamples, frame by frame, into `out`.
class MonoResampler {
 public:
  MonoResampler(int rate, std::vector<float>& out) : rate_(rate), out_(out) {}

  void Take(const AVFrame* frame) {
    if (!swr_) Start(frame);
    Convert(const_cast<const uint8_t**>(frame->extended_data), frame->nb_samples);
  }

  /// The resampler's delayed samples, then the length cut or padded to `frames`' worth.
  void Finish(const AudioInfo& info) {
    if (swr_) Convert(nullptr, 0);
    const auto wanted = static_cast<size_t>(
        info.sample_rate > 0 ? av_rescale(info.frames, rate_, info.sample_rate) : 0);
    out_.resize(wanted, 0.0f);
    // Float recordings may hold NaN or values past full scale; the track holds [-1, 1].
    for (float& s : out_) s = std::isfinite(s) ? std::clamp(s, -1.0f, 1.0f) : 0.0f;
  }

 private:
  void Start(const AVFrame* frame) {
    const int channels = frame->ch_layout.nb_channels;
    AVChannelLayout in;
    AVChannelLayout mono;
    av_channel_layout_default(&in, channels);
    av_channel_layout_default(&mono, 1);
    SwrContext* swr = nullptr;
    libav::Check(swr_alloc_set_opts2(&swr, &mono, AV_SAMPLE_FMT_FLT, rate_, &in,
                                     static_cast<AVSampleFormat>(frame->format), frame->sample_rate,
                                     0, nullptr),
                 "audio resampler");
    swr_.reset(swr);
    // The plain mean of the channels: libswresample's own downmix weighs them by their
    // layout and may exceed full scale.
    const std::vector<double> mean(channels, 1.0 / channels);
    libav::Check(swr_set_matrix(swr, mean.data(), channels), "audio downmix");
    libav::Check(swr_init(swr), "audio resampler");
  }

  void Convert(const uint8_t** in, int count) {
    while (true) {
      const int capacity = swr_get_out_samples(swr_.get(), count);
      if (capacity <= 0) return;
      const size_t at = out_.size();
      out_.resize(at + capacity);
      auto* plane = reinterpret_cast<uint8_t*>(out_.data() + at);
      const int got = swr_convert(swr_.get(), &plane, capacity, in, count);
      libav::Check(got, "audio resampling");
      out_.resize(at + got);
      // Feeding samples converts them in one call; draining (no input) may take several.
      if (in != nullptr || got == 0) return;
    }
  }

  int rate_;
  std::vector<float>& out_;
  libav::Swr swr_;
};

}  // namespace

AudioInfo ReadAudioHeader(const std::string& path) { return Open(path).info; }

AudioInfo ReadAudioInfo(const std::string& path) {
  OpenedAudio audio = Open(path);
  AudioInfo info = audio.info;
  Decode(path, audio, info, [](const AVFrame*) {});
  return info;
}

std::vector<float> ReadAudioMono(const std::string& path, int sample_rate, AudioInfo* info) {
  if (sample_rate < kMinRate || sample_rate > kMaxRate) {
    throw Failure("ReadAudioMono: no resampling to " + std::to_string(sample_rate) + " Hz");
  }
  OpenedAudio audio = Open(path);
  AudioInfo read = audio.info;
  std::vector<float> samples;
  MonoResampler resampler(sample_rate, samples);
  Decode(path, audio, read, [&](const AVFrame* frame) { resampler.Take(frame); });
  resampler.Finish(read);
  if (info != nullptr) *info = read;
  return samples;
}

}  // namespace omokage
