#include "render/subtitles.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "util/file_name.h"

namespace omokage {
namespace {

// A cue is one line on screen: breaks, tabs and runs of spaces become one space.
std::string OneLine(const std::string& text) {
  std::string line;
  for (char c : text) {
    const bool space = c == ' ' || c == '\n' || c == '\r' || c == '\t';
    if (space && (line.empty() || line.back() == ' ')) continue;
    line += space ? ' ' : c;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

// WebVTT reads &, < and the arrow "-->" as markup.
std::string VttText(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '&') {
      out += "&amp;";
    } else if (text[i] == '<') {
      out += "&lt;";
    } else if (text[i] == '>') {
      out += "&gt;";
    } else {
      out += text[i];
    }
  }
  return out;
}

// HH:MM:SS,mmm (SubRip) or HH:MM:SS.mmm (WebVTT).
std::string Clock(double seconds, char separator) {
  const long long ms = std::llround(std::max(0.0, seconds) * 1000);
  char text[40];
  std::snprintf(text, sizeof text, "%02lld:%02lld:%02lld%c%03lld", ms / 3600000, ms / 60000 % 60,
                ms / 1000 % 60, separator, ms % 1000);
  return text;
}

}  // namespace

std::vector<SubtitleCue> SpokenLines(const FrameRenderer& frames) {
  std::vector<SubtitleCue> spoken;
  const SpeechTrack* track = frames.speech();
  if (track == nullptr) return spoken;
  std::vector<const SpeechLine*> lines;
  for (const SpeechLine& line : frames.timeline().speech) lines.push_back(&line);
  std::stable_sort(lines.begin(), lines.end(),
                   [](const SpeechLine* a, const SpeechLine* b) { return a->time < b->time; });
  const Sound& sound = track->sound;
  if (lines.size() != sound.spans.size()) return spoken;  // a line with no voice at all
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string text = OneLine(lines[i]->text);
    const double start = double(sound.spans[i].first) / sound.sample_rate;
    const double stop = start + double(sound.spans[i].samples.size()) / sound.sample_rate;
    if (!text.empty() && stop > start) spoken.push_back({start, stop, text});
  }
  return spoken;
}

std::vector<SubtitleCue> SubtitleCues(const FrameRenderer& frames, int first, int end) {
  const double from = frames.timeline().FrameTime(first), to = frames.timeline().FrameTime(end);
  std::vector<SubtitleCue> cues;
  for (const SubtitleCue& line : SpokenLines(frames)) {
    if (line.end <= from || line.start >= to) continue;
    cues.push_back({std::max(line.start, from) - from, std::min(line.end, to) - from, line.text});
  }
  return cues;
}

bool IsSubtitleFileName(const std::string& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".srt" || ext == ".vtt";
}

std::string FormatSubtitles(const std::vector<SubtitleCue>& cues, const std::string& path) {
  const bool vtt = LowerExtension(path) == ".vtt";
  std::string out = vtt ? "WEBVTT\n\n" : "";
  for (size_t i = 0; i < cues.size(); ++i) {
    const char separator = vtt ? '.' : ',';
    if (!vtt) out += std::to_string(i + 1) + "\n";
    out += Clock(cues[i].start, separator) + " --> " + Clock(cues[i].end, separator) + "\n";
    out += (vtt ? VttText(cues[i].text) : cues[i].text) + "\n\n";
  }
  return out;
}

}  // namespace omokage
