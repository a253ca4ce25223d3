#include "video/join_videos.h"

#include <cstring>
#include <limits>
#include <memory>

#include "util/error.h"
#include "util/file_name.h"
#include "util/libav_handles.h"
#include "util/output_file.h"
#include "util/output_guard.h"

namespace omokage {
namespace {

struct InputDeleter {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
using Input = std::unique_ptr<AVFormatContext, InputDeleter>;

Input OpenPiece(const std::string& path) {
  NoteInputFile(path);
  AVFormatContext* raw = nullptr;
  if (avformat_open_input(&raw, path.c_str(), nullptr, nullptr) < 0) {
    throw InputError(FileLoc{path},
                     "cannot read this video; join takes the MP4 or MOV "
                     "pieces that render --frames A:B wrote");
  }
  Input input(raw);
  if (avformat_find_stream_info(raw, nullptr) < 0) {
    throw InputError(FileLoc{path}, "cannot read the streams of this video");
  }
  if (av_find_best_stream(raw, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0) < 0) {
    throw InputError(FileLoc{path}, "this file has no video stream; give the pieces of a video");
  }
  return input;
}

// The stream of each kind in a piece (render writes at most one of each), -1 for none.
struct Kinds {
  static constexpr AVMediaType kAll[] = {AVMEDIA_TYPE_VIDEO, AVMEDIA_TYPE_AUDIO,
                                         AVMEDIA_TYPE_SUBTITLE};
  int index[3] = {-1, -1, -1};
};

int KindSlot(AVMediaType type) {
  for (int k = 0; k < 3; ++k) {
    if (Kinds::kAll[k] == type) return k;
  }
  return -1;
}

Kinds KindsOf(const AVFormatContext* piece, const std::string& path) {
  Kinds kinds;
  for (unsigned i = 0; i < piece->nb_streams; ++i) {
    const int k = KindSlot(piece->streams[i]->codecpar->codec_type);
    if (k < 0 || kinds.index[k] >= 0) {
      throw InputError(FileLoc{path},
                       "this file has streams render does not write (a data "
                       "stream, or two of a kind); join takes render's pieces");
    }
    kinds.index[k] = static_cast<int>(i);
  }
  return kinds;
}

// Packets copied from one piece into another piece's file must mean the same: the same
// codecs, sizes, rates and encoder headers (an H.264 piece's avcC). A piece without
// speech has no subtitle track; that is all a piece may lack.
void CheckLike(const AVStream* a, const AVStream* b, const std::string& first_path,
               const std::string& path) {
  const auto differs = [&](const std::string& what) {
    throw InputError(FileLoc{path}, "this piece's " + what + " differs from " + first_path +
                                        "'s; join takes pieces of one render, made with the "
                                        "same timeline and options");
  };
  const AVCodecParameters* p = a->codecpar;
  const AVCodecParameters* q = b->codecpar;
  if (p->codec_id != q->codec_id) differs("codec");
  if (p->width != q->width || p->height != q->height) differs("frame size");
  if (p->sample_rate != q->sample_rate) differs("sample rate");
  if (av_cmp_q(a->time_base, b->time_base) != 0) differs("time base");
  // A subtitle track's header is its own (mov_text's style box); frames and voice need
  // the same codec headers.
  const bool coded = p->codec_type == AVMEDIA_TYPE_VIDEO || p->codec_type == AVMEDIA_TYPE_AUDIO;
  if (coded && (p->extradata_size != q->extradata_size ||
                (p->extradata_size > 0 &&
                 std::memcmp(p->extradata, q->extradata, p->extradata_size) != 0))) {
    differs("encoder settings (its codec headers)");
  }
}

// An output stream, a copy of `in`.
void AddStream(const AVStream* in, AVFormatContext* out) {
  AVStream* stream = avformat_new_stream(out, nullptr);
  if (!stream) throw Failure("out of memory adding a stream");
  libav::Check(avcodec_parameters_copy(stream->codecpar, in->codecpar), "cannot copy a stream");
  stream->codecpar->codec_tag = 0;  // the muxer picks its own tag for the codec
  stream->time_base = in->time_base;
  stream->avg_frame_rate = in->avg_frame_rate;
  stream->r_frame_rate = in->r_frame_rate;
  stream->disposition = in->disposition;
  av_dict_copy(&stream->metadata, in->metadata, 0);
}

/// Copies the packets of the pieces in order, each piece's timestamps moved on by the
/// length of the pieces before it (measured on its video, in the video's time base).
class PacketCopier {
 public:
  /// `outputs[k]`: the output stream of kind k (Kinds::kAll), -1 for none.
  PacketCopier(AVFormatContext* out, const int (&outputs)[3])
      : out_(out), last_dts_(out->nb_streams, std::numeric_limits<int64_t>::min()) {
    for (int k = 0; k < 3; ++k) outputs_[k] = outputs[k];
  }

  void Copy(AVFormatContext* piece, const Kinds& kinds, const std::string& path) {
    const AVRational video_tb = piece->streams[kinds.index[0]]->time_base;
    int64_t piece_end = 0;  // in video_tb, from the piece's start
    const libav::Packet packet(av_packet_alloc());
    if (!packet) throw Failure("out of memory allocating a packet");
    while (true) {
      const int read = av_read_frame(piece, packet.get());
      if (read == AVERROR_EOF) break;
      if (read < 0) {
        throw InputError(FileLoc{path}, "cannot read this piece: " + libav::ErrorText(read));
      }
      const AVStream* in = piece->streams[packet->stream_index];
      const int kind = KindSlot(in->codecpar->codec_type);
      if (kind < 0) {  // KindsOf refused such pieces
        av_packet_unref(packet.get());
        continue;
      }
      const int s = outputs_[kind];
      const AVRational tb = in->time_base;
      if (kind == 0 && packet->pts != AV_NOPTS_VALUE) {
        piece_end = std::max(piece_end, packet->pts + std::max<int64_t>(packet->duration, 0));
      }
      const int64_t offset = av_rescale_q(offset_, video_tb, tb);
      if (packet->pts != AV_NOPTS_VALUE) packet->pts += offset;
      if (packet->dts != AV_NOPTS_VALUE) packet->dts += offset;
      const int64_t dts = packet->dts != AV_NOPTS_VALUE ? packet->dts : packet->pts;
      if (dts != AV_NOPTS_VALUE && dts <= last_dts_[s]) {
        if (kind == 0) {
          throw InputError(FileLoc{path},
                           "this piece's frames start before the end of the "
                           "piece before it; give the pieces in order, each once");
        }
        // A voice's priming at a piece's start overlaps the end of the piece before.
        av_packet_unref(packet.get());
        continue;
      }
      if (dts != AV_NOPTS_VALUE) last_dts_[s] = dts;
      packet->stream_index = s;
      av_packet_rescale_ts(packet.get(), tb, out_->streams[s]->time_base);
      packet->pos = -1;
      libav::Check(av_interleaved_write_frame(out_, packet.get()), "cannot write the joined video");
    }
    offset_ += piece_end;
  }

 private:
  AVFormatContext* out_;
  int outputs_[3];
  int64_t offset_ = 0;  // the pieces so far, in the video's time base
  std::vector<int64_t> last_dts_;
};

}  // namespace

void JoinVideos(const std::vector<std::string>& pieces, const std::string& output) {
  av_log_set_level(AV_LOG_ERROR);  // the muxer's own reports are not for users
  if (pieces.empty()) throw InputError("join wants the pieces to join, in order");
  const std::string ext = LowerExtension(output);
  if (ext != ".mp4" && ext != ".mov") {
    throw InputError(FileLoc{output},
                     "join writes .mp4 or .mov (the pieces' kind); give such a "
                     "name");
  }
  std::vector<Input> inputs;
  std::vector<Kinds> kinds;
  for (const std::string& path : pieces) {
    inputs.push_back(OpenPiece(path));
    kinds.push_back(KindsOf(inputs.back().get(), path));
  }
  // Each kind of stream as the first piece that has it: the others must be like it.
  int reference[3] = {-1, -1, -1};
  for (size_t i = 0; i < inputs.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (kinds[i].index[k] < 0) continue;
      if (reference[k] < 0) reference[k] = static_cast<int>(i);
      const size_t r = static_cast<size_t>(reference[k]);
      CheckLike(inputs[r]->streams[kinds[r].index[k]], inputs[i]->streams[kinds[i].index[k]],
                pieces[r], pieces[i]);
    }
  }
  CheckNotAnInput(output);
  OutputFile file(output);
  AVFormatContext* raw = nullptr;
  libav::Check(avformat_alloc_output_context2(&raw, nullptr, nullptr, file.temp_path().c_str()),
               "cannot set up " + output);
  const libav::Format out(raw);
  int outputs[3] = {-1, -1, -1};
  for (int k = 0; k < 3; ++k) {
    if (reference[k] < 0) continue;
    const size_t r = static_cast<size_t>(reference[k]);
    outputs[k] = static_cast<int>(out->nb_streams);
    AddStream(inputs[r]->streams[kinds[r].index[k]], out.get());
  }
  libav::Check(avio_open(&out->pb, file.temp_path().c_str(), AVIO_FLAG_WRITE),
               "cannot write " + output);
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);  // as render writes it: moov first
  const int header = avformat_write_header(out.get(), &options);
  av_dict_free(&options);
  libav::Check(header, "cannot start " + output);
  PacketCopier copier(out.get(), outputs);
  for (size_t i = 0; i < inputs.size(); ++i) copier.Copy(inputs[i].get(), kinds[i], pieces[i]);
  libav::Check(av_write_trailer(out.get()), "cannot finish " + output + " (disk full?)");
  libav::Check(avio_closep(&out->pb), "cannot finish " + output + " (disk full?)");
  file.Commit();
}

}  // namespace omokage
