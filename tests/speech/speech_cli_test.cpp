// The real omokage binary on timelines with speech: errors on the command line, and the
// MP4 a talking timeline renders (its streams read from the file's own boxes).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "speech/speech_track.h"
#include "speech_test_util.h"

namespace omokage {
namespace {

using SpeechCliTest = SpeechTest;

struct CommandResult {
  int status = -1;
  std::string err;
};

// Runs omokage with `args`, capturing stderr.
CommandResult Omokage(const std::string& args) {
  const std::string command = std::string(OMOKAGE_BINARY) + " " + args + " 2>&1 >/dev/null";
  CommandResult run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.err.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

constexpr char kHead[] =
    "format: omokage-timeline/1\n"
    "actor: builtin:synthetic\n"
    "video: {width: 96, height: 96, fps: 10, crf: 30, preset: ultrafast}\n"
    "keyframes:\n"
    "  - {time: 0, expression: {neutral: 1}}\n"
    "  - {time: 1.2, expression: {smiling: 1}}\n";

TEST_F(SpeechCliTest, BadSpeechLinesExitTwoWithOneLocatedLine) {
  const std::string path = Write("t.yaml", std::string(kHead) +
                                               "speech:\n"
                                               "  - time: 0.2\n"
                                               "    text: hello\n"
                                               "    voice: elvish\n");
  const CommandResult run = Omokage("check " + path);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_EQ(run.err.rfind("omokage: error: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(path + ":10:12: unknown voice 'elvish'"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;

  Write("t.yaml",
        std::string(kHead) + "speech:\n  - {time: 0.2, audio: gone.wav, timing: gone.txt}\n");
  const CommandResult missing = Omokage("check " + path);
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_NE(missing.err.find(path + ":8:24: the WAV file"), std::string::npos) << missing.err;
}

// MP4 boxes: size (32-bit, or 64-bit when 1), type, payload.
struct Box {
  std::string type;
  size_t begin;  // payload
  size_t end;
};

std::vector<Box> Children(const std::string& file, size_t begin, size_t end) {
  std::vector<Box> boxes;
  auto u32 = [&file](size_t at) {
    return uint32_t(uint8_t(file[at])) << 24 | uint32_t(uint8_t(file[at + 1])) << 16 |
           uint32_t(uint8_t(file[at + 2])) << 8 | uint32_t(uint8_t(file[at + 3]));
  };
  while (begin + 8 <= end) {
    uint64_t size = u32(begin);
    size_t header = 8;
    if (size == 1 && begin + 16 <= end) {
      size = uint64_t(u32(begin + 8)) << 32 | u32(begin + 12);
      header = 16;
    }
    if (size < header || begin + size > end) break;
    boxes.push_back({file.substr(begin + 4, 4), begin + header, size_t(begin + size)});
    begin += size;
  }
  return boxes;
}

const Box* Find(const std::vector<Box>& boxes, const std::string& type) {
  for (const auto& b : boxes) {
    if (b.type == type) return &b;
  }
  return nullptr;
}

// Each track's handler ("vide", "soun") and duration in seconds (from its mdhd).
std::vector<std::pair<std::string, double>> Tracks(const std::string& file) {
  std::vector<std::pair<std::string, double>> tracks;
  const auto top = Children(file, 0, file.size());
  const Box* moov = Find(top, "moov");
  if (moov == nullptr) return tracks;
  auto u32 = [&file](size_t at) {
    return uint32_t(uint8_t(file[at])) << 24 | uint32_t(uint8_t(file[at + 1])) << 16 |
           uint32_t(uint8_t(file[at + 2])) << 8 | uint32_t(uint8_t(file[at + 3]));
  };
  for (const auto& trak : Children(file, moov->begin, moov->end)) {
    if (trak.type != "trak") continue;
    const Box* mdia = Find(Children(file, trak.begin, trak.end), "mdia");
    if (mdia == nullptr) continue;
    const auto inside = Children(file, mdia->begin, mdia->end);
    const Box* hdlr = Find(inside, "hdlr");
    const Box* mdhd = Find(inside, "mdhd");
    if (hdlr == nullptr || mdhd == nullptr) continue;
    const bool v1 = file[mdhd->begin] == 1;
    const double timescale = u32(mdhd->begin + (v1 ? 20 : 12));
    const double duration =
        v1 ? double(uint64_t(u32(mdhd->begin + 24)) << 32 | u32(mdhd->begin + 28))
           : double(u32(mdhd->begin + 16));
    tracks.emplace_back(file.substr(hdlr->begin + 8, 4), duration / timescale);
  }
  return tracks;
}

TEST_F(SpeechCliTest, TalkingTimelineRendersVideoAndAudio) {
  const std::string speech = "speech:\n  - {time: 0.1, text: \"Hello.\"}\n";
  const std::string path = Write("talk.yaml", std::string(kHead) + speech);
  const std::string out = (dir_ / "talk.mp4").string();
  const CommandResult run = Omokage("render " + path + " -o " + out);
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(out, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto tracks = Tracks(file);
  ASSERT_EQ(tracks.size(), 2u);
  int video = 0, audio = 0;
  double audio_seconds = 0;
  for (const auto& [handler, seconds] : tracks) {
    video += handler == "vide";
    audio += handler == "soun";
    if (handler == "soun") audio_seconds = seconds;
  }
  EXPECT_EQ(video, 1);
  EXPECT_EQ(audio, 1);
  // The audio lasts as long as the speech (within one AAC frame at 22.05 kHz plus the
  // encoder's priming frame, which the MP4's edit list hides).
  SpeechLine line;
  line.time = 0.1;
  line.text = "Hello.";
  const double speech_end = SynthesizeSpeech({line}).end_time;
  EXPECT_NEAR(audio_seconds, speech_end, 2 * 1024.0 / 22050) << speech_end;
}

}  // namespace
}  // namespace omokage
