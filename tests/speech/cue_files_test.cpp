// Animators' mouth-cue files as a recorded line's timing: Rhubarb Lip Sync's TSV and JSON,
// Moho switch files (docs/mouth-cues.md); and the same files as `omokage cues` writes them.
#include "speech/cue_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../common/located_error.h"
#include "speech/timing_file.h"
#include "speech/visemes.h"
#include "speech/wav_file.h"
#include "speech_test_util.h"

namespace omokage {
namespace {

using CueFilesTest = SpeechTest;
using testing::ExpectLocated;

// The InputError reading `path` gives (a test failure when it gives none).
InputError ReadError(const std::string& path, double wav_seconds, double fps = 24) {
  try {
    ReadTimingFile(path, wav_seconds, fps);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error reading " << path;
  return InputError("none");
}

VisemeTarget TargetOf(const PhonemeEvent& e) { return VisemeOf(e.phoneme); }

void ExpectEvent(const PhonemeEvent& e, double start, double end, const std::string& viseme,
                 double strength) {
  EXPECT_DOUBLE_EQ(e.start, start);
  EXPECT_DOUBLE_EQ(e.end, end);
  EXPECT_EQ(TargetOf(e).viseme, viseme) << e.phoneme;
  EXPECT_DOUBLE_EQ(TargetOf(e).strength, strength) << e.phoneme;
}

// --- the mapping table ---

TEST(CueShapeTable, EveryRhubarbShapeMapsToAVisemeAndBack) {
  for (const std::string& shape : CueShapeNames(CueShapes::kRhubarb)) {
    const auto target = CueShapeTarget(CueShapes::kRhubarb, shape);
    ASSERT_TRUE(target) << shape;
    EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, *target), shape);
  }
  EXPECT_EQ(CueShapeNames(CueShapes::kRhubarb).size(), 9u);
}

TEST(CueShapeTable, PrestonBlairNamesMapBackExceptWqWhichIsU) {
  for (const std::string& shape : CueShapeNames(CueShapes::kPrestonBlair)) {
    const auto target = CueShapeTarget(CueShapes::kPrestonBlair, shape);
    ASSERT_TRUE(target) << shape;
    EXPECT_EQ(CueShapeOf(CueShapes::kPrestonBlair, *target), shape == "WQ" ? "U" : shape);
  }
  EXPECT_EQ(CueShapeTarget(CueShapes::kPrestonBlair, "mbp")->viseme, "mouth_m");
  EXPECT_FALSE(CueShapeTarget(CueShapes::kRhubarb, "a"));  // Rhubarb's letters are capitals
}

TEST(CueShapeTable, EspeakPhonemesGetTheShapeOfTheirVisemeAndStrength) {
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("m")), "A");
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("s")), "B");  // teeth near, half
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("i:")), "C");
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("aI")), "D");
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("oU")), "E");
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("u:")), "F");
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("v")), "G");
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("l")), "H");
  EXPECT_EQ(CueShapeOf(CueShapes::kRhubarb, VisemeOf("_:")), "X");
  EXPECT_EQ(CueShapeOf(CueShapes::kPrestonBlair, VisemeOf("p")), "MBP");
  EXPECT_EQ(CueShapeOf(CueShapes::kPrestonBlair, VisemeOf("t")), "etc");
  EXPECT_EQ(CueShapeOf(CueShapes::kPrestonBlair, VisemeOf("_")), "rest");
}

TEST(CueShapeTable, ShapeSymbolsReadAsTheirVisemesInHandMadeFiles) {
  EXPECT_EQ(VisemeOf("rhubarb:B").viseme, "mouth_e");
  EXPECT_DOUBLE_EQ(VisemeOf("rhubarb:B").strength, 0.5);
  EXPECT_EQ(VisemeOf("blair:MBP").viseme, "mouth_m");
  EXPECT_EQ(VisemeOf("rhubarb:X").viseme, "rest");
}

// --- Rhubarb TSV ---

TEST_F(CueFilesTest, RhubarbTsvShapesHoldUntilTheNextAndTheClosingXIsDropped) {
  const std::string path = Write("take.tsv", "0.00\tX\n0.05\tB\n0.27\tD\n0.43\tA\n0.50\tX\n");
  const auto events = ReadTimingFile(path, 0.5);
  ASSERT_EQ(events.size(), 4u);
  ExpectEvent(events[0], 0.0, 0.05, "rest", 0);
  ExpectEvent(events[1], 0.05, 0.27, "mouth_e", 0.5);
  ExpectEvent(events[2], 0.27, 0.43, "mouth_a", 1);
  ExpectEvent(events[3], 0.43, 0.5, "mouth_m", 1);
}

TEST_F(CueFilesTest, RhubarbTsvIsFoundInATxtByItsLettersAndHandMadeFilesStayAsTheyWere) {
  const auto rhubarb = ReadTimingFile(Write("take.txt", "0.00\tX\n0.10\tE\n"), 1.0);
  ASSERT_EQ(rhubarb.size(), 2u);
  EXPECT_EQ(TargetOf(rhubarb[1]).viseme, "mouth_o");  // Rhubarb's E: slightly rounded
  const auto hand = ReadTimingFile(Write("hand.txt", "0 E\n0.10 mouth_a\n"), 1.0);
  ASSERT_EQ(hand.size(), 2u);
  EXPECT_EQ(TargetOf(hand[0]).viseme, "mouth_e");  // espeak-ng's E: not all are letters
  TimingFormat format{};
  ReadTimingFile(Write("more.txt", "0 X\n"), 1.0, 24, &format);
  EXPECT_EQ(format, TimingFormat::kRhubarbTsv);
}

TEST_F(CueFilesTest, RhubarbTsvBadEntriesAreLocatedAndSayTheFix) {
  const std::string unknown = Write("a.tsv", "0.00\tX\n0.10\tQ\n");
  ExpectLocated(ReadError(unknown, 1), unknown, 2, 6,
                "unknown mouth shape 'Q'; Rhubarb's TSV uses A, B");
  const std::string order = Write("b.tsv", "0.00\tX\n0.30\tA\n0.20\tB\n");
  ExpectLocated(ReadError(order, 1), order, 3, 1, "is not after the previous cue's");
  const std::string same = Write("c.tsv", "0.10\tA\n0.10\tB\n");
  ExpectLocated(ReadError(same, 1), same, 2, 1, "is not after the previous cue's");
  const std::string nan = Write("d.tsv", "0.00\tX\nnan\tA\n");
  ExpectLocated(ReadError(nan, 1), nan, 2, 1, "'nan' is not a time");
  const std::string negative = Write("e.tsv", "-0.5\tA\n");
  ExpectLocated(ReadError(negative, 1), negative, 1, 1, "negative time");
  const std::string late = Write("f.tsv", "0.00\tX\n2.00\tD\n");
  ExpectLocated(ReadError(late, 1), late, 2, 1, "at or after the end of the recording");
  const std::string alone = Write("g.tsv", "0.00\n");
  ExpectLocated(ReadError(alone, 1), alone, 1, 1, "a time without a mouth shape");
  const std::string extra = Write("h.tsv", "0.00\tX\tY\n");
  ExpectLocated(ReadError(extra, 1), extra, 1, 8, "unexpected 'Y'");
}

TEST_F(CueFilesTest, EmptyAndOnlyClosingCueFilesAreRefused) {
  for (const char* text : {"", "\n\n", "1.5\tX\n"}) {
    const std::string path = Write("empty.tsv", text);
    const InputError e = ReadError(path, 1);
    EXPECT_EQ(e.loc().file, path);
    EXPECT_NE(std::string(e.what()).find("no mouth cues"), std::string::npos) << e.what();
  }
}

TEST_F(CueFilesTest, AHugeCueFileIsRefusedBeforeItIsRead) {
  const std::string path = (dir_ / "huge.tsv").string();
  std::filesystem::resize_file(Write("huge.tsv", "0.00\tX\n"), (size_t{16} << 20) + 1);
  const InputError e = ReadError(path, 1);
  EXPECT_NE(std::string(e.what()).find("16 MiB"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("timing file"), std::string::npos) << e.what();
}

// --- Rhubarb JSON ---

constexpr const char kRhubarbJson[] = R"({
  "metadata": {
    "soundFile": "/home/me/take.wav",
    "duration": 0.62
  },
  "mouthCues": [
    { "start": 0.00, "end": 0.05, "value": "X" },
    { "start": 0.05, "end": 0.27, "value": "D" },
    { "start": 0.27, "end": 0.31, "value": "C" },
    { "start": 0.40, "end": 0.62, "value": "G" },
    { "start": 0.62, "end": 0.70, "value": "X" }
  ]
}
)";

TEST_F(CueFilesTest, RhubarbJsonCuesKeepTheirEndsAndGaps) {
  const auto events = ReadTimingFile(Write("take.json", kRhubarbJson), 0.6);
  ASSERT_EQ(events.size(), 4u);
  ExpectEvent(events[0], 0.0, 0.05, "rest", 0);
  ExpectEvent(events[1], 0.05, 0.27, "mouth_a", 1);
  ExpectEvent(events[2], 0.27, 0.31, "mouth_e", 1);
  ExpectEvent(events[3], 0.40, 0.6, "mouth_f", 1);  // cut at the end of the recording
}

TEST_F(CueFilesTest, RhubarbJsonBadCuesAreLocatedAndSayTheFix) {
  const std::string unknown =
      Write("a.json", "{\"mouthCues\": [\n  {\"start\": 0, \"end\": 1, \"value\": \"Z\"}]}\n");
  ExpectLocated(ReadError(unknown, 2), unknown, 2, 35, "unknown mouth shape 'Z'");
  const std::string nan =
      Write("b.json", "{\"mouthCues\": [\n  {\"start\": .nan, \"end\": 1, \"value\": \"A\"}]}\n");
  ExpectLocated(ReadError(nan, 2), nan, 2, 13, "NaN");
  const std::string overlap =
      Write("c.json",
            "{\"mouthCues\": [\n  {\"start\": 0, \"end\": 0.5, \"value\": \"A\"},\n"
            "  {\"start\": 0.25, \"end\": 1, \"value\": \"B\"}]}\n");
  ExpectLocated(ReadError(overlap, 2), overlap, 3, 3, "cues may not overlap");
  const std::string backwards =
      Write("d.json", "{\"mouthCues\": [\n  {\"start\": 0.5, \"end\": 0.2, \"value\": \"A\"}]}\n");
  ExpectLocated(ReadError(backwards, 2), backwards, 2, 3, "not after its start");
  const std::string header = Write("e.json", "{\"metadata\": {}, \"cues\": []}\n");
  ExpectLocated(ReadError(header, 2), header, 1, 18, "unknown key 'cues'");
  const std::string missing = Write("f.json", "{\"metadata\": {}}\n");
  ExpectLocated(ReadError(missing, 2), missing, 1, 1, "mouthCues");
  const std::string empty = Write("g.json", "{\"mouthCues\": []}\n");
  EXPECT_NE(std::string(ReadError(empty, 2).what()).find("no mouth cues"), std::string::npos);
  const std::string list = Write("h.json", "[1, 2]\n");
  ExpectLocated(ReadError(list, 2), list, 1, 1, "is an object");
  const std::string broken = Write("i.json", "{\"mouthCues\": [\n  {\"start\": 0,\n");
  ExpectLocated(ReadError(broken, 2), broken, 3, 1, "not valid JSON");
}

// --- Moho switch files ---

TEST_F(CueFilesTest, MohoFramesCountFromOneAtTheGivenRate) {
  const std::string path = Write("take.dat", "MohoSwitch1\n1 rest\n4 MBP\n7 AI\n10 etc\n13 rest\n");
  const auto events = ReadTimingFile(path, 0.5);
  ASSERT_EQ(events.size(), 4u);
  ExpectEvent(events[0], 0.0, 0.125, "rest", 0);
  ExpectEvent(events[1], 0.125, 0.25, "mouth_m", 1);
  ExpectEvent(events[2], 0.25, 0.375, "mouth_a", 1);
  ExpectEvent(events[3], 0.375, 0.5, "mouth_e", 0.5);  // frame 13 = 0.5 s closes the mouth
  const auto at30 = ReadTimingFile(path, 1.0, 30);
  ASSERT_EQ(at30.size(), 5u);
  EXPECT_DOUBLE_EQ(at30[1].start, 0.1);
}

TEST_F(CueFilesTest, MohoFilesOfRhubarbLettersReadAsRhubarbShapes) {
  const auto events = ReadTimingFile(Write("take.dat", "MohoSwitch1\n1 X\n3 E\n6 B\n"), 1.0);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(TargetOf(events[1]).viseme, "mouth_o");  // Rhubarb's E among Rhubarb letters
  const auto blair = ReadTimingFile(Write("blair.dat", "MohoSwitch1\n1 rest\n3 E\n"), 1.0);
  EXPECT_EQ(TargetOf(blair[1]).viseme, "mouth_e");  // Preston Blair's E
}

TEST_F(CueFilesTest, MohoBadLinesAreLocatedAndSayTheFix) {
  const std::string header = Write("a.dat", "1 rest\n5 AI\n");
  ExpectLocated(ReadError(header, 1), header, 1, 1, "starts with the line MohoSwitch1");
  const std::string unknown = Write("b.dat", "MohoSwitch1\n1 rest\n5 OO\n");
  ExpectLocated(ReadError(unknown, 1), unknown, 3, 3, "unknown mouth shape 'OO'");
  const std::string mixed = Write("c.dat", "MohoSwitch1\n1 MBP\n5 B\n");
  ExpectLocated(ReadError(mixed, 1), mixed, 2, 3, "a Moho file of Rhubarb letters uses A, B");
  const std::string typo = Write("i.dat", "MohoSwitch1\n1 rest\n5 MPB\n");
  ExpectLocated(ReadError(typo, 1), typo, 3, 3, "unknown mouth shape 'MPB'");
  EXPECT_NE(std::string(ReadError(typo, 1).what()).find("did you mean 'MBP'?"), std::string::npos)
      << ReadError(typo, 1).what();
  const std::string order = Write("d.dat", "MohoSwitch1\n5 rest\n5 AI\n");
  ExpectLocated(ReadError(order, 1), order, 3, 1, "not after the previous line's");
  const std::string zero = Write("e.dat", "MohoSwitch1\n0 rest\n");
  ExpectLocated(ReadError(zero, 1), zero, 2, 1, "counts frames from 1");
  const std::string word = Write("f.dat", "MohoSwitch1\nnan rest\n");
  ExpectLocated(ReadError(word, 1), word, 2, 1, "'nan' is not a frame number");
  const std::string late = Write("g.dat", "MohoSwitch1\n1 rest\n100 AI\n");
  ExpectLocated(ReadError(late, 1), late, 3, 1, "at or after the end of the recording");
  const std::string only = Write("h.dat", "MohoSwitch1\n");
  EXPECT_NE(std::string(ReadError(only, 1).what()).find("no mouth cues"), std::string::npos);
}

// --- writing ---

// Events of a recording whose every shape is one of the tables' (times on 1/8 s).
std::vector<PhonemeEvent> TableEvents() {
  const char* symbols[] = {"rest",    "mouth_a", "n",       "mouth_e", "mouth_o",
                           "mouth_m", "mouth_u", "mouth_f", "mouth_l"};
  std::vector<PhonemeEvent> events;
  for (int i = 0; i < 9; ++i) events.push_back({i * 0.125, (i + 1) * 0.125, symbols[i]});
  return events;
}

TEST(MouthCues, GapsBeforeAndBetweenEventsBecomeRestCues) {
  const std::vector<PhonemeEvent> events = {{0.5, 0.7, "a"}, {0.7, 0.8, "m"}, {1.2, 1.3, "u:"}};
  const auto cues = MouthCuesOf(events, 1.5);
  ASSERT_EQ(cues.size(), 6u);
  EXPECT_EQ(cues[0].target.viseme, "rest");
  EXPECT_DOUBLE_EQ(cues[0].end, 0.5);
  EXPECT_EQ(cues[3].target.viseme, "rest");
  EXPECT_DOUBLE_EQ(cues[3].start, 0.8);
  EXPECT_DOUBLE_EQ(cues[3].end, 1.2);
  EXPECT_EQ(cues[5].target.viseme, "rest");
  EXPECT_DOUBLE_EQ(cues[5].end, 1.5);
}

TEST(MouthCues, FilesAreWrittenAsTheToolsWriteThem) {
  const auto cues = MouthCuesOf(TableEvents(), 1.125);
  EXPECT_EQ(FormatMouthCues(cues, "c.tsv", 24),
            "0\tX\n0.125\tD\n0.25\tB\n0.375\tC\n0.5\tE\n0.625\tA\n0.75\tF\n0.875\tG\n1\tH\n"
            "1.125\tX\n");
  EXPECT_EQ(FormatMouthCues(cues, "c.dat", 24),
            "MohoSwitch1\n1 rest\n4 AI\n7 etc\n10 E\n13 O\n16 MBP\n19 U\n22 FV\n25 L\n28 rest\n");
  const std::string json = FormatMouthCues(cues, "c.json", 24);
  EXPECT_EQ(json.rfind("{\n  \"metadata\": {\n    \"duration\": 1.125\n  },\n  \"mouthCues\": [\n"
                       "    { \"start\": 0, \"end\": 0.125, \"value\": \"X\" },\n",
                       0),
            0u)
      << json;
}

TEST(MouthCues, DatFramesRoundToTheNearestAndTheLaterCueOnAFrameWins) {
  const std::vector<MouthCue> cues = {
      {0, 0.13, {"rest", 0}}, {0.13, 0.14, {"mouth_m", 1}}, {0.14, 0.3, {"mouth_a", 1}}};
  // 0.13 s and 0.14 s are both nearest frame 4 (0.125 s) at 24 fps; the end, 0.3 s, is
  // 7.2 frames after frame 1, closed at the frame after it.
  EXPECT_EQ(FormatMouthCues(cues, "c.dat", 24), "MohoSwitch1\n1 rest\n4 AI\n9 rest\n");
}

TEST_F(CueFilesTest, WrittenFilesReadBackAsTheSameEvents) {
  const std::vector<PhonemeEvent> events = TableEvents();
  const auto cues = MouthCuesOf(events, 1.125);
  for (const char* name : {"back.tsv", "back.json", "back.dat"}) {
    const std::string path = Write(name, FormatMouthCues(cues, name, 24));
    const auto read = ReadTimingFile(path, 1.125);
    ASSERT_EQ(read.size(), events.size()) << name;
    for (size_t i = 0; i < events.size(); ++i) {
      EXPECT_EQ(read[i].start, events[i].start) << name << " " << i;
      EXPECT_EQ(read[i].end, events[i].end) << name << " " << i;
      EXPECT_EQ(TargetOf(read[i]).viseme, TargetOf(events[i]).viseme) << name << " " << i;
      EXPECT_EQ(TargetOf(read[i]).strength, TargetOf(events[i]).strength) << name << " " << i;
    }
  }
}

TEST_F(CueFilesTest, TimingFpsIsForMohoFilesOnly) {
  WriteWavMono((dir_ / "a.wav").string(), std::vector<float>(8000, 0.1f), 16000);
  Write("a.dat", "MohoSwitch1\n1 rest\n4 AI\n");
  Write("a.tsv", "0\tX\n0.1\tD\n");
  const auto lines = Parse("speech:\n  - {time: 0, audio: a.wav, timing: a.dat, timing_fps: 30}\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_DOUBLE_EQ(lines[0].timing_fps, 30);
  ExpectLocated(ParseError("speech:\n  - {time: 0, audio: a.wav, timing: a.tsv, timing_fps: 30}\n"),
                (dir_ / "timeline.yaml").string(), 2, 56, "remove timing_fps");
  ExpectLocated(ParseError("speech:\n  - {time: 0, audio: a.wav, timing: a.dat, timing_fps: 0}\n"),
                (dir_ / "timeline.yaml").string(), 2, 56, "between 1 and 1000");
  ExpectLocated(ParseError("speech:\n  - {time: 0, text: hi, timing_fps: 24}\n"),
                (dir_ / "timeline.yaml").string(), 2, 37, "recorded (audio:) lines only");
}

}  // namespace
}  // namespace omokage

namespace omokage {
namespace {

// The fuzz harness's seeds (tests/fuzz/corpus/timing) are good files of each format, and
// their sizes choose their own extension in the harness (size % 4: .txt .tsv .json .dat).
TEST(TimingFuzzSeeds, EverySeedReadsAsItsFormat) {
  const std::filesystem::path folder =
      std::filesystem::path(OMOKAGE_SOURCE_DIR) / "tests/fuzz/corpus/timing";
  const std::vector<std::string> by_size = {".txt", ".tsv", ".json", ".dat"};
  int seeds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string path = entry.path().string();
    EXPECT_NO_THROW(ReadTimingFile(path, 30)) << path;
    EXPECT_EQ(by_size[std::filesystem::file_size(entry.path()) % 4], entry.path().extension())
        << path;
    ++seeds;
  }
  EXPECT_GE(seeds, 5);
}

}  // namespace
}  // namespace omokage
