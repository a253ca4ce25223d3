#include "video/alpha_video_writer.h"

extern "C" {
#include <libavutil/opt.h>
}

#include "util/libav_handles.h"
#include "video/audio_stream.h"

namespace omokage {

struct AlphaVideoWriter::Impl {
  libav::Format format;
  libav::Codec codec;
  libav::Frame frame;
  libav::Packet packet;
  libav::Sws sws;
  AVStream* stream = nullptr;  // owned by format
  std::string path;
  std::unique_ptr<AudioStream> audio;  // null without an audio track
};

namespace {

struct Codec {
  const char* container;  // libavformat's muxer
  const char* encoder;
  AVPixelFormat with_alpha;
  AVPixelFormat colour_only;  // the same planes but the last: what swscale fills
  const char* what;           // for messages
};

Codec CodecOf(AlphaCodec codec) {
  if (codec == AlphaCodec::kProRes4444) {
    return {"mov", "prores_ks", AV_PIX_FMT_YUVA444P10LE, AV_PIX_FMT_YUV444P10LE, "ProRes 4444"};
  }
  return {"webm", "libvpx-vp9", AV_PIX_FMT_YUVA420P, AV_PIX_FMT_YUV420P, "VP9"};
}

void SetEncoderOptions(AlphaCodec codec, const VideoSettings& s, AVCodecContext* c) {
  using libav::Check;
  if (codec == AlphaCodec::kProRes4444) {
    Check(av_opt_set(c->priv_data, "profile", "4444", 0), "prores_ks profile 4444");
    // 16 bits per alpha sample: the 10-bit plane is kept exactly.
    Check(av_opt_set_int(c->priv_data, "alpha_bits", 16, 0), "prores_ks alpha_bits");
    return;
  }
  // Constant quality: crf alone, no bit rate.
  c->bit_rate = 0;
  Check(av_opt_set_int(c->priv_data, "crf", s.crf, 0), "libvpx-vp9 crf");
  Check(av_opt_set(c->priv_data, "deadline", "good", 0), "libvpx-vp9 deadline");
  Check(av_opt_set_int(c->priv_data, "cpu-used", 4, 0), "libvpx-vp9 cpu-used");
  Check(av_opt_set_int(c->priv_data, "row-mt", 1, 0), "libvpx-vp9 row-mt");
}

libav::Codec OpenEncoder(AlphaCodec kind, const VideoSettings& s, bool global_header) {
  const Codec codec = CodecOf(kind);
  const AVCodec* encoder = avcodec_find_encoder_by_name(codec.encoder);
  if (!encoder) {
    throw Failure(std::string("this FFmpeg has no ") + codec.encoder +
                  " encoder; install Debian's libavcodec59 (its FFmpeg has it)");
  }
  libav::Codec c(avcodec_alloc_context3(encoder));
  if (!c) throw Failure("out of memory allocating the video encoder");
  SetUpVideoEncoder(c.get(), s, codec.with_alpha, global_header);
  SetEncoderOptions(kind, s, c.get());
  const int opened = avcodec_open2(c.get(), encoder, nullptr);
  if (opened < 0) {
    throw Failure(std::string(codec.what) + " encoder refused " + std::to_string(s.width) + "x" +
                  std::to_string(s.height) + ": " + libav::ErrorText(opened));
  }
  return c;
}

}  // namespace

AlphaVideoWriter::AlphaVideoWriter(const std::string& path, AlphaCodec codec,
                                   const VideoSettings& settings, const Sound* audio)
    : codec_(codec), settings_(settings), impl_(std::make_unique<Impl>()) {
  using libav::Check;
  av_log_set_level(AV_LOG_ERROR);  // the encoders' own reports would drown the progress
  Impl& m = *impl_;
  m.path = path;
  const Codec kind = CodecOf(codec);
  AVFormatContext* format = nullptr;
  Check(avformat_alloc_output_context2(&format, nullptr, kind.container, path.c_str()),
        std::string("cannot set up a ") + kind.container + " file");
  m.format.reset(format);
  m.codec = OpenEncoder(codec, settings, m.format->oformat->flags & AVFMT_GLOBALHEADER);
  m.stream = avformat_new_stream(m.format.get(), nullptr);
  if (!m.stream) throw Failure("out of memory adding the video stream");
  m.stream->time_base = m.codec->time_base;
  m.stream->avg_frame_rate = m.codec->framerate;
  Check(avcodec_parameters_from_context(m.stream->codecpar, m.codec.get()),
        "cannot copy the encoder parameters to the stream");
  // WebM's AlphaMode: players then decode the BlockAdditional alpha stream.
  if (codec == AlphaCodec::kVp9) av_dict_set(&m.stream->metadata, "alpha_mode", "1", 0);
  if (audio) {
    m.audio = std::make_unique<AudioStream>(
        m.format.get(), *audio, codec == AlphaCodec::kVp9 ? AudioCodec::kOpus : AudioCodec::kAac);
  }
  Check(avio_open(&m.format->pb, path.c_str(), AVIO_FLAG_WRITE), "cannot write " + path);
  AVDictionary* options = nullptr;
  if (codec == AlphaCodec::kProRes4444) av_dict_set(&options, "movflags", "+faststart", 0);
  const int header = avformat_write_header(m.format.get(), &options);
  av_dict_free(&options);
  Check(header, "cannot write the header to " + path);
  if (m.audio) m.audio->Open();

  m.frame.reset(av_frame_alloc());
  m.packet.reset(av_packet_alloc());
  if (!m.frame || !m.packet) throw Failure("out of memory allocating a frame");
  m.frame->format = kind.with_alpha;
  m.frame->width = settings.width;
  m.frame->height = settings.height;
  Check(av_frame_get_buffer(m.frame.get(), 0), "cannot allocate a video frame");
  m.sws.reset(sws_getContext(settings.width, settings.height, AV_PIX_FMT_BGR24, settings.width,
                             settings.height, kind.colour_only, SWS_BICUBIC, nullptr, nullptr,
                             nullptr));
  if (!m.sws) throw Failure(std::string("cannot set up the BGR to ") + kind.what + " conversion");
}

AlphaVideoWriter::~AlphaVideoWriter() = default;

// The matte into the frame's alpha plane (the fourth): 8 bits as they are for VP9, and
// scaled to 10 bits for ProRes so that 255 is 1023 and decoding back rounds to the same.
void AlphaVideoWriter::FillAlpha(const std::uint8_t* alpha, int stride) {
  AVFrame* f = impl_->frame.get();
  for (int y = 0; y < settings_.height; ++y) {
    const std::uint8_t* in = alpha + static_cast<std::ptrdiff_t>(y) * stride;
    if (codec_ == AlphaCodec::kVp9) {
      std::copy(in, in + settings_.width,
                f->data[3] + static_cast<std::ptrdiff_t>(y) * f->linesize[3]);
      continue;
    }
    auto* out = reinterpret_cast<std::uint16_t*>(f->data[3] +
                                                 static_cast<std::ptrdiff_t>(y) * f->linesize[3]);
    for (int x = 0; x < settings_.width; ++x) {
      out[x] = static_cast<std::uint16_t>((in[x] * 1023 + 127) / 255);
    }
  }
}

void AlphaVideoWriter::Write(const std::uint8_t* bgr, int bgr_stride, const std::uint8_t* alpha,
                             int alpha_stride) {
  Impl& m = *impl_;
  libav::Check(av_frame_make_writable(m.frame.get()), "cannot reuse the video frame");
  const std::uint8_t* const src[1] = {bgr};
  const int src_stride[1] = {bgr_stride};
  sws_scale(m.sws.get(), src, src_stride, 0, settings_.height, m.frame->data, m.frame->linesize);
  FillAlpha(alpha, alpha_stride);
  m.frame->pts = next_pts_++;
  Encode(false);
  if (m.audio) m.audio->WriteUntil(next_pts_ / settings_.fps);
}

void AlphaVideoWriter::Encode(bool flush) {
  Impl& m = *impl_;
  libav::Check(avcodec_send_frame(m.codec.get(), flush ? nullptr : m.frame.get()),
               "the video encoder refused a frame");
  while (true) {
    const int got = avcodec_receive_packet(m.codec.get(), m.packet.get());
    if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
    libav::Check(got, "video encoding failed");
    av_packet_rescale_ts(m.packet.get(), m.codec->time_base, m.stream->time_base);
    m.packet->stream_index = m.stream->index;
    libav::Check(av_interleaved_write_frame(m.format.get(), m.packet.get()),
                 "cannot write to " + m.path + " (disk full?)");
  }
}

void AlphaVideoWriter::Finish() {
  Impl& m = *impl_;
  Encode(true);
  if (m.audio) m.audio->Finish(next_pts_ / settings_.fps);
  libav::Check(av_write_trailer(m.format.get()), "cannot finish " + m.path + " (disk full?)");
  libav::Check(avio_closep(&m.format->pb), "cannot close " + m.path);
}

}  // namespace omokage
