// Talking heads end to end: real espeak-ng speech, the real engine, real MP4s written by
// `omokage render` and decoded with libav.
//
// espeak-ng's timing is the same in every fresh process, but within one process it can
// shift by some tens of milliseconds from one synthesis to the next. So lengths are read
// from what the render itself wrote, and the mouth is measured on a renderer that plays
// exactly the synthesis whose phoneme times the test holds.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "../speech/lag_correlation.h"
#include "../video/mp4_probe.h"
#include "render/frame_renderer.h"
#include "render/render_video.h"
#include "render_cli.h"
#include "speech/speech_track.h"
#include "speech/visemes.h"
#include "speech/wav_file.h"
#include "synthetic/head_model.h"
#include "timeline/timeline.h"
#include "util/image_file.h"

namespace omokage {
namespace {

using testing::RunOmokage;
using TalkingCliTest = testing::RenderCliFixture;
using TalkingMouthTest = testing::RenderCliFixture;

// The keyframes end at 0.5 s; the line goes on well after.
const char kTalking[] = R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 96, height: 96, fps: 10, crf: 20, preset: ultrafast}
keyframes:
  - {time: 0, yaw: -10, expression: {neutral: 1}}
  - {time: 0.5, yaw: 10, expression: {smiling: 0.5, neutral: 0.5}}
speech:
  - {time: 0.3, text: "Hello there, how are you today?"}
)";
constexpr double kFps = 10;

// Roughly when the voice of the timeline at `path` ends (espeak-ng speaks it again here).
double SpeechEndHere(const std::string& path) {
  return SynthesizeSpeech(LoadTimeline(path).speech).end_time;
}

// One AAC frame: decoding may run this much past the stated end (the last frame's padding).
double AacFrameSeconds(const testing::ProbedAudio& audio) { return 1024.0 / audio.sample_rate; }

// The voice in `audio` lasts `seconds`: as the file states it (to a sample or two) and as
// decoded (within one AAC frame).
void ExpectVoiceLasts(const testing::ProbedAudio& audio, double seconds) {
  ASSERT_EQ(audio.streams.audio, 1);
  EXPECT_EQ(audio.codec, "aac");
  ASSERT_GT(audio.sample_rate, 0);
  EXPECT_NEAR(audio.stream_seconds, seconds, 2.0 / audio.sample_rate);
  EXPECT_NEAR(audio.DecodedSeconds(), seconds, AacFrameSeconds(audio));
}

// Seconds from the start to the last sample louder than `level`.
double LastSound(const testing::ProbedAudio& audio, float level) {
  for (size_t i = audio.samples.size(); i-- > 0;) {
    if (std::abs(audio.samples[i]) > level) return double(i) / audio.sample_rate;
  }
  return -1;
}

TEST_F(TalkingCliTest, SpeechPastTheLastKeyframeLengthensVideoAndVoice) {
  const std::string timeline = Write("talk.yaml", kTalking);
  const double speech_end = SpeechEndHere(timeline);
  ASSERT_GT(speech_end, 1.2);  // well past the last keyframe
  const std::string out = Path("talk.mp4");
  const testing::CommandResult r = RunOmokage("render " + timeline + " -o " + out + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;

  const testing::ProbedVideo video = testing::ProbeVideo(out);
  EXPECT_EQ(video.streams, testing::kVideoVoiceAndSubtitles);
  // The line is a subtitle cue (mov_text) from its start to its voice's end.
  std::string subtitle_codec;
  const auto cues = testing::ProbeSubtitles(out, &subtitle_codec);
  EXPECT_EQ(subtitle_codec, "mov_text");
  ASSERT_EQ(cues.size(), 1u);
  EXPECT_EQ(cues[0].text, "Hello there, how are you today?");
  EXPECT_NEAR(cues[0].start, 0.3, 0.002);
  EXPECT_NEAR(cues[0].end, speech_end, 0.002);
  const auto frames = static_cast<int>(video.frames.size());
  const testing::ProbedAudio audio = testing::ProbeAudio(out);
  ASSERT_GT(audio.sample_rate, 0);
  // The render's own voice ends at `voice_end` (cut at the last frame's end when that
  // comes first), and the video has the frames to show it: round(voice_end * fps).
  const double voice_end = audio.stream_seconds;
  EXPECT_EQ(frames, std::lround(voice_end * kFps));
  EXPECT_LE(voice_end, frames / kFps + 1e-6);
  ExpectVoiceLasts(audio, voice_end);
  // It is the speech: sound up to its end, which is about where espeak-ng ends it here.
  EXPECT_NEAR(LastSound(audio, 0.01f), voice_end, 0.1);
  EXPECT_NEAR(voice_end, speech_end, 0.1);
  std::printf(
      "speech ends at %.4f s here; render: %d frames (%.1f s), voice %.4f s stated, "
      "%.4f s decoded at %d Hz\n",
      speech_end, frames, frames / kFps, audio.stream_seconds, audio.DecodedSeconds(),
      audio.sample_rate);
}

TEST_F(TalkingCliTest, WrittenDurationCutsSpeechAndVoice) {
  std::string text = kTalking;
  text.insert(text.find("keyframes:"), "duration: 1.0\n");
  const std::string timeline = Write("cut.yaml", text);
  ASSERT_GT(SpeechEndHere(timeline), 1.5);  // the line would run on well past 1 s
  const std::string out = Path("cut.mp4");
  const testing::CommandResult r = RunOmokage("render " + timeline + " -o " + out + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(testing::ProbeVideo(out).frames.size(), 10u);
  const testing::ProbedAudio audio = testing::ProbeAudio(out);
  ExpectVoiceLasts(audio, 1.0);
  EXPECT_GT(LastSound(audio, 0.01f), 0.9);  // cut while speaking, not ended early
  std::printf("duration 1.0 s: voice %.4f s stated, %.4f s decoded\n", audio.stream_seconds,
              audio.DecodedSeconds());
}

TEST_F(TalkingCliTest, StillWorksInTheLengthenedPart) {
  const std::string timeline = Write("talk.yaml", kTalking);
  const std::string out = Path("talk.mp4");
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + out + " --quiet --crf 10").status, 0);
  const testing::ProbedVideo video = testing::ProbeVideo(out);
  const double voice_end = testing::ProbeAudio(out).stream_seconds;
  ASSERT_GT(voice_end, 1.2);
  const double time = 0.5 + 0.6 * (voice_end - 0.5);  // after the keyframes, while talking
  const auto frame = static_cast<size_t>(std::lround(time * kFps));
  ASSERT_LT(frame + 1, video.frames.size());
  const std::string png = Path("still.png");
  const testing::CommandResult r =
      RunOmokage("still " + timeline + " --time " + std::to_string(time) + " -o " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat still = ReadImageFile(png);
  ASSERT_EQ(still.cols, 96);
  ASSERT_TRUE(still.isContinuous());
  const size_t bytes = still.total() * 3;
  const double psnr = testing::Psnr(still.data, video.frames[frame].bgr.data(), bytes);
  EXPECT_GE(psnr, 35) << "still at " << time << " s vs frame " << frame;
  // That frame and not a neighbour: the mouth moves between them.
  for (size_t other : {frame - 1, frame + 1}) {
    EXPECT_LT(testing::Psnr(still.data, video.frames[other].bgr.data(), bytes), psnr) << other;
  }
  // The end of the speech is inside the video; a little after it is not.
  const std::string at_end = std::to_string(voice_end - 1e-3);
  EXPECT_EQ(RunOmokage("still " + timeline + " --time " + at_end + " -o " + png).status, 0);
  const std::string late = std::to_string(voice_end + 0.3);
  const testing::CommandResult after =
      RunOmokage("still " + timeline + " --time " + late + " -o " + png);
  EXPECT_EQ(after.status, 2) << after.err;
  EXPECT_NE(after.err.find("outside the video"), std::string::npos) << after.err;
}

// Loudness every 10 ms (RMS of each window), from `from` seconds on.
std::vector<double> Envelope(const testing::ProbedAudio& audio, double from) {
  const int window = audio.sample_rate / 100;
  const std::vector<float>& s = audio.samples;
  std::vector<double> out;
  for (auto at = static_cast<size_t>(std::lround(from * audio.sample_rate));
       at + window <= s.size(); at += window) {
    double sum = 0;
    for (int i = 0; i < window; ++i) sum += double(s[at + i]) * s[at + i];
    out.push_back(std::sqrt(sum / window));
  }
  return out;
}

TEST_F(TalkingCliTest, FrameRangesCutTheVoiceToMatch) {
  const std::string timeline = Write("talk.yaml", kTalking);
  const std::string whole = Path("whole.mp4");
  const std::string part = Path("part.mp4");
  ASSERT_EQ(RunOmokage("render " + timeline + " -o " + whole + " --quiet").status, 0);
  const testing::CommandResult r =
      RunOmokage("render " + timeline + " -o " + part + " --frames 4:13 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const testing::ProbedVideo video = testing::ProbeVideo(part);
  EXPECT_EQ(video.streams, testing::kVideoVoiceAndSubtitles);
  EXPECT_EQ(video.frames.size(), 9u);
  // The piece's cue starts with it (the line began before frame 4) and ends with it.
  std::string subtitle_codec;
  const auto cues = testing::ProbeSubtitles(part, &subtitle_codec);
  ASSERT_EQ(cues.size(), 1u);
  EXPECT_NEAR(cues[0].start, 0.0, 0.002);
  EXPECT_NEAR(cues[0].end, 0.9, 0.002);
  const testing::ProbedAudio audio = testing::ProbeAudio(part);
  ExpectVoiceLasts(audio, (13 - 4) / kFps);
  // The piece's voice is the whole's from frame 4 (0.4 s) on, in sync: their loudness
  // matches best with no shift.
  const testing::ProbedAudio full = testing::ProbeAudio(whole);
  ASSERT_EQ(full.sample_rate, audio.sample_rate);
  const std::vector<double> piece = Envelope(audio, 0);
  const std::vector<double> same_time = Envelope(full, 4 / kFps);
  int best_lag = 99;
  double best = -1;
  for (int lag = -5; lag <= 5; ++lag) {
    const double c = testing::LagCorrelation(piece, same_time, lag);
    if (c > best) best = c, best_lag = lag;
  }
  EXPECT_EQ(best_lag, 0) << "correlation " << best;
  EXPECT_GT(best, 0.9);
  std::printf(
      "--frames 4:13 (0.9 s): voice %.4f s stated, %.4f s decoded; loudness "
      "correlation with the whole %.3f at %d ms\n",
      audio.stream_seconds, audio.DecodedSeconds(), best, best_lag * 10);
}

// The feature points named `name` on the synthetic head, in point order.
std::vector<int> PointsNamed(const std::string& name) {
  std::vector<int> indices;
  const auto& features = synthetic::Head().features;
  for (size_t i = 0; i < features.size(); ++i) {
    if (features[i].name == name) indices.push_back(static_cast<int>(i));
  }
  return indices;
}

// Mean gap (pixels) between the inner lip points of synthesized points: upper and lower
// pair up, left to right.
double MouthOpening(const Eigen::MatrixX2d& points) {
  const std::vector<int> upper = PointsNamed("upper_lip_inner");
  const std::vector<int> lower = PointsNamed("lower_lip_inner");
  EXPECT_EQ(upper.size(), 3u);
  EXPECT_EQ(upper.size(), lower.size());
  double sum = 0;
  for (size_t k = 0; k < upper.size(); ++k) {
    sum += (points.row(lower[k]) - points.row(upper[k])).norm();
  }
  return sum / double(upper.size());
}

// The phonemes seen fully as `viseme`.
std::vector<PhonemeEvent> EventsSeenAs(const SpeechTrack& track, const std::string& viseme) {
  std::vector<PhonemeEvent> events;
  for (const PhonemeEvent& p : track.phonemes) {
    const VisemeTarget target = VisemeOf(p.phoneme);
    if (target.viseme == viseme && target.strength >= 1) events.push_back(p);
  }
  return events;
}

double Middle(const PhonemeEvent& p) { return 0.5 * (p.start + p.end); }

// Phonemes by espeak-ng's own timing; openings on the engine's synthesized points at the
// frame's pose and expression mix. The renderer plays this very synthesis (its voice and
// phoneme events, as a recording with a timing file), so the times are exact.
TEST_F(TalkingMouthTest, MouthIsWiderOpenAtOpenVowelsThanAtClosedConsonants) {
  SpeechLine line;
  line.text = "Mama, papa, Bob, hop";
  const SpeechTrack track = SynthesizeSpeech({line});
  WriteWavMono(Path("line.wav"), track.sound.Dense(), track.sound.sample_rate);
  std::ofstream timing(Path("line.txt"));
  for (const PhonemeEvent& p : track.phonemes) timing << p.start << " " << p.phoneme << "\n";
  timing.close();
  constexpr double kStart = 0.2;
  // 100 fps: a frame within 5 ms of every phoneme's middle.
  const std::string yaml = Write("mouth.yaml", R"(format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 512, height: 512, fps: 100}
keyframes:
  - {time: 0, yaw: -15, pitch: 5, expression: {neutral: 1}}
  - {time: 0.6, yaw: 15, pitch: -5, expression: {smiling: 0.5, neutral: 0.5}}
speech:
  - {time: 0.2, audio: line.wav, timing: line.txt}
)");
  const Timeline timeline = LoadTimeline(yaml);
  const FrameRenderer frames(timeline);
  const auto opening_at = [&](double time) {
    const int frame = static_cast<int>(std::lround((kStart + time) * timeline.video.fps));
    return MouthOpening(frames.engine().Points(frames.RequestAt(frame, 1)));
  };
  const std::vector<PhonemeEvent> vowels = EventsSeenAs(track, "mouth_a");
  const std::vector<PhonemeEvent> closed = EventsSeenAs(track, "mouth_m");
  ASSERT_GE(vowels.size(), 2u);
  ASSERT_GE(closed.size(), 5u);  // m m p p b b p
  double narrowest_vowel = 1e9;
  for (const PhonemeEvent& p : vowels) {
    const double opening = opening_at(Middle(p));
    std::printf("'%s' at %.3f s: %.2f px\n", p.phoneme.c_str(), Middle(p), opening);
    narrowest_vowel = std::min(narrowest_vowel, opening);
  }
  for (const PhonemeEvent& p : closed) {
    const double opening = opening_at(Middle(p));
    std::printf("'%s' at %.3f s (%.0f ms): %.2f px\n", p.phoneme.c_str(), Middle(p),
                1000 * (p.end - p.start), opening);
    EXPECT_LT(opening, narrowest_vowel) << p.phoneme << " at " << Middle(p);
    // Every closure, even a 30 ms burst, shuts the lips before its sound ends, for at
    // least 30 ms (about a frame at 30 fps): 3 frames here.
    int shut_frames = 0;
    double tightest = 1e9;
    for (double time = p.end - 0.1; time <= p.end + 1e-9; time += 0.01) {
      const double o = opening_at(time);
      tightest = std::min(tightest, o);
      shut_frames += o < 0.25 * narrowest_vowel;
    }
    std::printf("    shut for %d frames in the 100 ms before its end, tightest %.2f px\n",
                shut_frames, tightest);
    EXPECT_GE(shut_frames, 3) << p.phoneme << " at " << Middle(p);
  }
  std::printf("before speaking: %.2f px\n", opening_at(-0.1));
}

}  // namespace
}  // namespace omokage
