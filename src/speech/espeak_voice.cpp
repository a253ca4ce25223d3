#include "speech/espeak_voice.h"

#include <espeak-ng/speak_lib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>

#include "util/error.h"
#include "util/printable.h"

namespace omokage {
namespace {

std::mutex& EspeakMutex() {
  static std::mutex mutex;
  return mutex;
}

// espeak-ng and mbrola tell of their troubles on stderr, several lines each, beside the
// error they return: while they run, stderr goes to a temporary file, and the first line
// is told in the program's own one-line error when the call fails. (Speech is made
// before any other thread writes to stderr.)
class CapturedStderr {
 public:
  CapturedStderr() {
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = file_ ? ::dup(STDERR_FILENO) : -1;
    if (saved_ >= 0) ::dup2(::fileno(file_), STDERR_FILENO);
  }
  ~CapturedStderr() {
    Restore();
    if (file_) std::fclose(file_);
  }
  CapturedStderr(const CapturedStderr&) = delete;
  CapturedStderr& operator=(const CapturedStderr&) = delete;

  /// The first line written, as " (espeak-ng: ...)", or "" when nothing was.
  std::string FirstLine() {
    Restore();
    if (!file_) return "";
    std::rewind(file_);
    char line[256] = {};
    while (std::fgets(line, sizeof line, file_)) {
      std::string text(line);
      while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        text.pop_back();
      if (!text.empty()) return " (espeak-ng: " + Printable(text) + ")";
    }
    return "";
  }

 private:
  void Restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

// What the synthesis callback fills; only touched with the mutex held.
EspeakUtterance* g_target = nullptr;
int g_sample_rate = 0;

int CollectSpeech(short* wave, int count, espeak_EVENT* events) {
  if (g_target == nullptr) return 0;
  for (int i = 0; wave != nullptr && i < count; ++i) {
    g_target->samples.push_back(static_cast<float>(wave[i]) / 32768.0f);
  }
  for (espeak_EVENT* e = events; e != nullptr && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    if (e->type != espeakEVENT_PHONEME) continue;
    // `sample` counts samples from the start of this espeak_Synth call: finer than the
    // millisecond audio_position.
    const std::string name(e->id.string, strnlen(e->id.string, sizeof(e->id.string)));
    g_target->phonemes.push_back({static_cast<double>(e->sample) / g_sample_rate, name});
  }
  return 0;  // continue synthesis
}

// Initializes espeak-ng once; the caller holds the mutex.
void EnsureInitialized() {
  if (g_sample_rate > 0) return;
  // NULL path: espeak-ng's own data location (Debian: /usr/lib/x86_64-linux-gnu/espeak-ng-data).
  CapturedStderr chatter;
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                     espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
  if (rate <= 0) {
    throw Failure("espeak-ng could not start" + chatter.FirstLine() +
                  ": its voice data is missing; install the espeak-ng-data package "
                  "(tools/install-deps.sh)");
  }
  g_sample_rate = rate;
  espeak_SetSynthCallback(CollectSpeech);
}

}  // namespace

int EspeakSampleRate() {
  std::lock_guard lock(EspeakMutex());
  EnsureInitialized();
  return g_sample_rate;
}

bool EspeakHasVoice(const std::string& voice) {
  if (voice.empty()) return false;
  std::lock_guard lock(EspeakMutex());
  EnsureInitialized();
  CapturedStderr chatter;
  return espeak_SetVoiceByName(voice.c_str()) == EE_OK;
}

std::vector<std::string> EspeakVoiceNames() {
  std::lock_guard lock(EspeakMutex());
  EnsureInitialized();
  std::vector<std::string> names;
  const espeak_VOICE** voices = espeak_ListVoices(nullptr);
  for (int i = 0; voices != nullptr && voices[i] != nullptr; ++i) {
    // `languages`: repeated (priority byte, zero-terminated name), ended by a zero byte.
    for (const char* p = voices[i]->languages; p != nullptr && *p != 0;) {
      const char* name = p + 1;
      if (*name != 0) names.emplace_back(name);
      p = name + std::strlen(name) + 1;
    }
  }
  return names;
}

// espeak-ng's wave generator keeps state from one line to the next (its pitch flutter's
// phase and its gain control are statics no call resets), so a line came out a few
// samples different after other lines. Each line is spoken by a child process forked
// for it, whose espeak-ng has spoken nothing yet: a line sounds the same in any run and
// after any other lines (a sweep's variations, rendered in any order or apart; see
// docs/sweeps.md). This process itself never speaks, so its children all start alike.
namespace {

bool WriteAll(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// The child: speaks, sends the status, the samples and the phonemes, and ends.
[[noreturn]] void SpeakInChild(int fd, const std::string& text, const std::string& voice,
                               std::optional<int> rate, std::optional<int> pitch) {
  for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) std::signal(signal, SIG_DFL);
  EspeakUtterance utterance;
  int status = espeak_SetVoiceByName(voice.c_str()) == EE_OK ? 0 : 1;
  if (status == 0) {
    // Set every time: a previous line's rate or pitch must not carry over.
    espeak_SetParameter(espeakRATE, rate.value_or(espeakRATE_NORMAL), 0);
    espeak_SetParameter(espeakPITCH, pitch.value_or(50), 0);
    g_target = &utterance;
    status = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8,
                          nullptr, nullptr) == EE_OK
                 ? 0
                 : 2;
    espeak_Synchronize();
    g_target = nullptr;
  }
  const uint64_t samples = utterance.samples.size(), phonemes = utterance.phonemes.size();
  bool ok = WriteAll(fd, &status, sizeof status) && WriteAll(fd, &samples, sizeof samples) &&
            WriteAll(fd, utterance.samples.data(), samples * sizeof(float)) &&
            WriteAll(fd, &phonemes, sizeof phonemes);
  for (const EspeakPhoneme& p : utterance.phonemes) {
    const uint64_t length = p.name.size();
    ok = ok && WriteAll(fd, &p.start, sizeof p.start) && WriteAll(fd, &length, sizeof length) &&
         WriteAll(fd, p.name.data(), length);
  }
  ::_exit(ok ? 0 : 3);
}

/// Reads what SpeakInChild sent; false when the child stopped short.
class ChildReader {
 public:
  explicit ChildReader(int fd) : fd_(fd) {}
  bool Read(void* data, size_t size) {
    char* p = static_cast<char*>(data);
    while (size > 0) {
      const ssize_t n = ::read(fd_, p, size);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n;
      size -= static_cast<size_t>(n);
    }
    return true;
  }

 private:
  int fd_;
};

// At most a day of samples and a phoneme per millisecond of it: a child's numbers are
// trusted only that far.
constexpr uint64_t kMaxSamples = uint64_t(86400) * 48000;

bool ReadUtterance(int fd, int& status, EspeakUtterance& utterance) {
  ChildReader in(fd);
  uint64_t samples = 0, phonemes = 0;
  if (!in.Read(&status, sizeof status) || !in.Read(&samples, sizeof samples) ||
      samples > kMaxSamples) {
    return false;
  }
  utterance.samples.resize(samples);
  if (!in.Read(utterance.samples.data(), samples * sizeof(float)) ||
      !in.Read(&phonemes, sizeof phonemes) || phonemes > samples + 1000) {
    return false;
  }
  for (uint64_t i = 0; i < phonemes; ++i) {
    EspeakPhoneme p;
    uint64_t length = 0;
    if (!in.Read(&p.start, sizeof p.start) || !in.Read(&length, sizeof length) || length > 64) {
      return false;
    }
    p.name.resize(length);
    if (!in.Read(p.name.data(), length)) return false;
    utterance.phonemes.push_back(std::move(p));
  }
  return true;
}

}  // namespace

EspeakUtterance EspeakSpeak(const std::string& text, const std::string& voice,
                            std::optional<int> rate, std::optional<int> pitch) {
  std::lock_guard lock(EspeakMutex());
  EnsureInitialized();
  CapturedStderr chatter;
  int fds[2];
  if (::pipe(fds) != 0) throw Failure("cannot start speaking: no pipe for espeak-ng");
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Failure("cannot start speaking: no process for espeak-ng");
  }
  if (child == 0) {
    ::close(fds[0]);
    SpeakInChild(fds[1], text, voice, rate, pitch);
  }
  ::close(fds[1]);
  EspeakUtterance utterance;
  int status = 0;
  const bool complete = ReadUtterance(fds[0], status, utterance);
  ::close(fds[0]);
  int wait_status = 0;
  while (::waitpid(child, &wait_status, 0) < 0 && errno == EINTR) {
  }
  if (!complete || !WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0) {
    throw Failure("espeak-ng stopped while speaking with the voice '" + voice + "'" +
                  chatter.FirstLine());
  }
  if (status == 1) {
    throw Failure("espeak-ng has no voice '" + voice + "'" + chatter.FirstLine());
  }
  if (status != 0) {
    throw Failure("espeak-ng could not speak with the voice '" + voice + "'" + chatter.FirstLine() +
                  "; try another voice");
  }
  return utterance;
}

}  // namespace omokage
