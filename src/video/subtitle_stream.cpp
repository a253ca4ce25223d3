#include "video/subtitle_stream.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <cmath>
#include <cstring>
#include <vector>

#include "util/error.h"
#include "util/libav_handles.h"

namespace omokage {

using libav::Check;

namespace {

// The mov_text encoder reads its one style from an ASS header: white text, bottom centre.
constexpr const char kAssHeader[] =
    "[Script Info]\r\nScriptType: v4.00+\r\nPlayResX: 384\r\nPlayResY: 288\r\n\r\n"
    "[V4+ Styles]\r\nFormat: Name, Fontname, Fontsize, PrimaryColour, SecondaryColour, "
    "OutlineColour, BackColour, Bold, Italic, Underline, StrikeOut, ScaleX, ScaleY, "
    "Spacing, Angle, BorderStyle, Outline, Shadow, Alignment, MarginL, MarginR, MarginV, "
    "Encoding\r\nStyle: Default,Sans,16,&Hffffff,&Hffffff,&H0,&H0,0,0,0,0,100,100,0,0,1,1,0,"
    "2,10,10,10,0\r\n\r\n[Events]\r\nFormat: Layer, Start, End, Style, Name, MarginL, "
    "MarginR, MarginV, Effect, Text\r\n";

// Milliseconds: the encoder's time base.
constexpr AVRational kMilliseconds = {1, 1000};

// ASS reads braces as style overrides and a backslash as an escape: plain text keeps them
// out.
std::string AssText(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '{')
      out += '(';
    else if (c == '}')
      out += ')';
    else if (c == '\\')
      out += '/';
    else
      out += c;
  }
  return out;
}

}  // namespace

struct SubtitleStream::State {
  AVFormatContext* format = nullptr;
  libav::Codec codec;
  AVStream* stream = nullptr;
};

SubtitleStream::SubtitleStream(AVFormatContext* format) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.format = format;
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_MOV_TEXT);
  if (!codec) throw Failure("this FFmpeg has no mov_text encoder for subtitles in MP4");
  s.codec.reset(avcodec_alloc_context3(codec));
  if (!s.codec) throw Failure("out of memory allocating the subtitle encoder");
  s.codec->time_base = kMilliseconds;
  const size_t header = std::strlen(kAssHeader);
  s.codec->subtitle_header = static_cast<uint8_t*>(av_mallocz(header + 1));
  if (!s.codec->subtitle_header) throw Failure("out of memory for the subtitle style");
  std::memcpy(s.codec->subtitle_header, kAssHeader, header);
  s.codec->subtitle_header_size = static_cast<int>(header);
  if (format->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  Check(avcodec_open2(s.codec.get(), codec, nullptr), "cannot open the mov_text encoder");
  s.stream = avformat_new_stream(format, nullptr);
  if (!s.stream) throw Failure("out of memory adding the subtitle stream");
  s.stream->time_base = kMilliseconds;
  Check(avcodec_parameters_from_context(s.stream->codecpar, s.codec.get()),
        "cannot copy the subtitle encoder's parameters to the stream");
}

SubtitleStream::~SubtitleStream() = default;

void SubtitleStream::Write(const std::vector<SubtitleCue>& cues) {
  State& s = *state_;
  std::vector<uint8_t> buffer(1 << 16);
  libav::Packet packet(av_packet_alloc());
  if (!packet) throw Failure("out of memory allocating a subtitle packet");
  for (const SubtitleCue& cue : cues) {
    // ASS event fields: ReadOrder, Layer, Style, Name, MarginL, MarginR, MarginV, Effect, Text.
    std::string event = "0,0,Default,,0,0,0,," + AssText(cue.text);
    AVSubtitleRect rect{};
    rect.type = SUBTITLE_ASS;
    rect.ass = event.data();
    AVSubtitleRect* rects[1] = {&rect};
    AVSubtitle subtitle{};
    subtitle.num_rects = 1;
    subtitle.rects = rects;
    const int64_t start = std::llround(cue.start * 1000), end = std::llround(cue.end * 1000);
    subtitle.pts = av_rescale_q(start, kMilliseconds, AV_TIME_BASE_Q);
    subtitle.end_display_time = static_cast<uint32_t>(end - start);
    const int size = avcodec_encode_subtitle(s.codec.get(), buffer.data(),
                                             static_cast<int>(buffer.size()), &subtitle);
    Check(size, "cannot encode the subtitle \"" + cue.text + "\"");
    Check(av_new_packet(packet.get(), size), "out of memory for a subtitle packet");
    std::memcpy(packet->data, buffer.data(), static_cast<size_t>(size));
    packet->pts = packet->dts = start;
    packet->duration = end - start;
    packet->stream_index = s.stream->index;
    av_packet_rescale_ts(packet.get(), kMilliseconds, s.stream->time_base);
    Check(av_interleaved_write_frame(s.format, packet.get()),
          "cannot write a subtitle (disk full?)");
  }
}

}  // namespace omokage
