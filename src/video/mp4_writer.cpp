#include "video/mp4_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <string>

#include "util/error.h"
#include "util/libav_handles.h"
#include "video/audio_stream.h"

namespace omokage {

using libav::Check;

struct Mp4Writer::Impl {
  libav::Format format;
  libav::Codec codec;
  libav::Frame frame;
  libav::Packet packet;
  libav::Sws sws;
  AVStream* stream = nullptr;  // owned by format
  std::string path;
  bool header_written = false;
  std::unique_ptr<AudioStream> audio;         // null without an audio track
  std::unique_ptr<SubtitleStream> subtitles;  // null without cues
};

void SetUpVideoEncoder(AVCodecContext* c, const VideoSettings& s, int pixel_format,
                       bool global_header) {
  const AVRational rate = av_d2q(s.fps, 1000000);
  c->width = s.width;
  c->height = s.height;
  c->pix_fmt = static_cast<AVPixelFormat>(pixel_format);
  c->time_base = av_inv_q(rate);
  c->framerate = rate;
  c->thread_count = s.threads;
  c->colorspace = AVCOL_SPC_SMPTE170M;
  c->color_range = AVCOL_RANGE_MPEG;
  c->color_primaries = AVCOL_PRI_BT709;
  c->color_trc = AVCOL_TRC_IEC61966_2_1;
  if (global_header) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
}

namespace {

libav::Codec OpenEncoder(const VideoSettings& s, bool global_header) {
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec) throw Failure("this FFmpeg has no libx264 encoder; install libavcodec with x264");
  libav::Codec c(avcodec_alloc_context3(codec));
  if (!c) throw Failure("out of memory allocating the H.264 encoder");
  SetUpVideoEncoder(c.get(), s, AV_PIX_FMT_YUV420P, global_header);
  Check(av_opt_set(c->priv_data, "preset", s.preset.c_str(), 0), "libx264 preset " + s.preset);
  Check(av_opt_set_double(c->priv_data, "crf", s.crf, 0), "libx264 crf");
  const int opened = avcodec_open2(c.get(), codec, nullptr);
  if (opened < 0) {
    throw InputError("libx264 cannot encode " + std::to_string(s.width) + "x" +
                     std::to_string(s.height) + " with preset " + s.preset + " (" +
                     libav::ErrorText(opened) + "); check the video settings");
  }
  return c;
}

}  // namespace

Mp4Writer::Mp4Writer(const std::string& path, const VideoSettings& settings, const Sound* audio,
                     const std::vector<SubtitleCue>& subtitles)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  // libx264 and the muxer report their settings and statistics at the default level;
  // the program's own progress is enough.
  av_log_set_level(AV_LOG_ERROR);
  Impl& m = *impl_;
  m.path = path;
  AVFormatContext* format = nullptr;
  // The format is named: the temporary file's name need not end in .mp4.
  Check(avformat_alloc_output_context2(&format, nullptr, "mp4", path.c_str()),
        "cannot set up an MP4 file");
  m.format.reset(format);
  m.codec = OpenEncoder(settings, m.format->oformat->flags & AVFMT_GLOBALHEADER);
  m.stream = avformat_new_stream(m.format.get(), nullptr);
  if (!m.stream) throw Failure("out of memory adding the video stream");
  m.stream->time_base = m.codec->time_base;
  m.stream->avg_frame_rate = m.codec->framerate;
  Check(avcodec_parameters_from_context(m.stream->codecpar, m.codec.get()),
        "cannot copy the encoder parameters to the stream");
  if (audio) m.audio = std::make_unique<AudioStream>(m.format.get(), *audio);
  if (!subtitles.empty()) m.subtitles = std::make_unique<SubtitleStream>(m.format.get());
  Check(avio_open(&m.format->pb, path.c_str(), AVIO_FLAG_WRITE), "cannot write " + path);
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);  // moov before mdat: plays while loading
  const int header = avformat_write_header(m.format.get(), &options);
  av_dict_free(&options);
  Check(header, "cannot write the MP4 header to " + path);
  m.header_written = true;
  if (m.audio) m.audio->Open();
  if (m.subtitles) m.subtitles->Write(subtitles);

  m.frame.reset(av_frame_alloc());
  m.packet.reset(av_packet_alloc());
  if (!m.frame || !m.packet) throw Failure("out of memory allocating a frame");
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = settings.width;
  m.frame->height = settings.height;
  Check(av_frame_get_buffer(m.frame.get(), 0), "cannot allocate a video frame");
  m.sws.reset(sws_getContext(settings.width, settings.height, AV_PIX_FMT_BGR24, settings.width,
                             settings.height, AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr,
                             nullptr));
  if (!m.sws) throw Failure("cannot set up the BGR to yuv420p conversion");
}

Mp4Writer::~Mp4Writer() = default;

void Mp4Writer::WriteBgr(const std::uint8_t* bgr, int stride) {
  Impl& m = *impl_;
  // The encoder may still hold references to the previous frame's buffers.
  Check(av_frame_make_writable(m.frame.get()), "cannot reuse the video frame");
  const std::uint8_t* const src[1] = {bgr};
  const int src_stride[1] = {stride};
  sws_scale(m.sws.get(), src, src_stride, 0, settings_.height, m.frame->data, m.frame->linesize);
  m.frame->pts = next_pts_++;
  Encode(false);
  if (m.audio) m.audio->WriteUntil(next_pts_ / settings_.fps);
}

void Mp4Writer::Encode(bool flush) {
  Impl& m = *impl_;
  Check(avcodec_send_frame(m.codec.get(), flush ? nullptr : m.frame.get()),
        "the H.264 encoder refused a frame");
  while (true) {
    const int got = avcodec_receive_packet(m.codec.get(), m.packet.get());
    if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;  // wants more input / done
    Check(got, "H.264 encoding failed");
    // Codec ticks (1/fps) to the muxer's stream time base.
    av_packet_rescale_ts(m.packet.get(), m.codec->time_base, m.stream->time_base);
    m.packet->stream_index = m.stream->index;
    // The muxer takes the packet's reference and leaves it blank for reuse.
    Check(av_interleaved_write_frame(m.format.get(), m.packet.get()),
          "cannot write to " + m.path + " (disk full?)");
  }
}

void Mp4Writer::Finish() {
  Impl& m = *impl_;
  Encode(true);
  if (m.audio) m.audio->Finish(next_pts_ / settings_.fps);
  Check(av_write_trailer(m.format.get()), "cannot finish " + m.path + " (disk full?)");
  Check(avio_closep(&m.format->pb), "cannot close " + m.path);
}

}  // namespace omokage
