#include "speech/espeak_voice.h"

#include <espeak-ng/speak_lib.h>
#include <fcntl.h>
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

void StartSpeechServer();  // below, with EspeakSpeak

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
  StartSpeechServer();  // now, while this process is small (see EspeakSpeak)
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
// samples different after other lines. Each line is spoken by a process of its own
// whose espeak-ng has spoken nothing yet: a line sounds the same in any run and after
// any other lines (a sweep's variations, rendered in any order or apart; see
// docs/sweeps.md). Forking the program for every line would copy a large, busy
// process (an actor loaded, other videos encoding), so a small server is forked once,
// when espeak-ng starts (before anything else is loaded); it forks a child per line.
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

bool ReadAll(int fd, void* data, size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// Texts within the speech's limits (speech_line.h): a peer's lengths are trusted only so far.
constexpr uint64_t kMaxText = uint64_t(1) << 20;

bool WriteText(int fd, const std::string& text) {
  const uint64_t size = text.size();
  return WriteAll(fd, &size, sizeof size) && WriteAll(fd, text.data(), size);
}

bool ReadText(int fd, std::string& text) {
  uint64_t size = 0;
  if (!ReadAll(fd, &size, sizeof size) || size > kMaxText) return false;
  text.resize(size);
  return ReadAll(fd, text.data(), size);
}

struct SpeechRequest {
  std::string text, voice;
  int32_t rate = -1, pitch = -1;  // -1: espeak-ng's default
};

bool WriteRequest(int fd, const SpeechRequest& r) {
  return WriteText(fd, r.text) && WriteText(fd, r.voice) && WriteAll(fd, &r.rate, sizeof r.rate) &&
         WriteAll(fd, &r.pitch, sizeof r.pitch);
}

bool ReadRequest(int fd, SpeechRequest& r) {
  return ReadText(fd, r.text) && ReadText(fd, r.voice) && ReadAll(fd, &r.rate, sizeof r.rate) &&
         ReadAll(fd, &r.pitch, sizeof r.pitch);
}

// Status of a spoken line.
constexpr int32_t kSpoken = 0, kNoVoice = 1, kNotSpoken = 2;

// A child of the server: speaks one line and writes [status][espeak-ng's first line of
// complaint][samples][phonemes] to `fd`.
[[noreturn]] void SpeakLine(int fd, const SpeechRequest& r) {
  EspeakUtterance utterance;
  CapturedStderr chatter;
  int32_t status = espeak_SetVoiceByName(r.voice.c_str()) == EE_OK ? kSpoken : kNoVoice;
  if (status == kSpoken) {
    // Set every time: a previous line's rate or pitch must not carry over.
    espeak_SetParameter(espeakRATE, r.rate >= 0 ? r.rate : espeakRATE_NORMAL, 0);
    espeak_SetParameter(espeakPITCH, r.pitch >= 0 ? r.pitch : 50, 0);
    g_target = &utterance;
    if (espeak_Synth(r.text.c_str(), r.text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8,
                     nullptr, nullptr) != EE_OK) {
      status = kNotSpoken;
    }
    espeak_Synchronize();
    g_target = nullptr;
  }
  const uint64_t samples = utterance.samples.size(), phonemes = utterance.phonemes.size();
  bool ok = WriteAll(fd, &status, sizeof status) && WriteText(fd, chatter.FirstLine()) &&
            WriteAll(fd, &samples, sizeof samples) &&
            WriteAll(fd, utterance.samples.data(), samples * sizeof(float)) &&
            WriteAll(fd, &phonemes, sizeof phonemes);
  for (const EspeakPhoneme& p : utterance.phonemes) {
    ok = ok && WriteAll(fd, &p.start, sizeof p.start) && WriteText(fd, p.name);
  }
  ::_exit(ok ? 0 : 3);
}

// The server: a child per request, its answer passed on whole with a leading 1, or a
// lone 0 when the child did not finish it.
[[noreturn]] void ServeSpeech(int requests, int replies) {
  for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) std::signal(signal, SIG_DFL);
  SpeechRequest request;
  while (ReadRequest(requests, request)) {
    int fds[2];
    if (::pipe(fds) != 0) ::_exit(4);
    const pid_t child = ::fork();
    if (child == 0) {
      ::close(fds[0]);
      SpeakLine(fds[1], request);
    }
    ::close(fds[1]);
    std::string answer;
    char buffer[65536];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;
      answer.append(buffer, static_cast<size_t>(n));
    }
    ::close(fds[0]);
    int wait_status = 0;
    while (child > 0 && ::waitpid(child, &wait_status, 0) < 0 && errno == EINTR) {
    }
    const uint8_t complete =
        child > 0 && WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0 ? 1 : 0;
    const uint64_t size = complete ? answer.size() : 0;
    if (!WriteAll(replies, &complete, 1) || !WriteAll(replies, &size, sizeof size) ||
        !WriteAll(replies, answer.data(), size)) {
      ::_exit(0);
    }
  }
  ::_exit(0);  // the program closed its end: it has ended
}

// The program's ends of the server's pipes; -1 until started.
int g_requests = -1, g_replies = -1;

// Forks the server; the caller holds the mutex and has initialized espeak-ng.
void StartSpeechServer() {
  int to_server[2], from_server[2];
  if (::pipe(to_server) != 0) throw Failure("cannot start espeak-ng: no pipe");
  if (::pipe(from_server) != 0) {
    ::close(to_server[0]);
    ::close(to_server[1]);
    throw Failure("cannot start espeak-ng: no pipe");
  }
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t server = ::fork();
  if (server < 0) throw Failure("cannot start espeak-ng: no process for it");
  if (server == 0) {
    ::close(to_server[1]);
    ::close(from_server[0]);
    ServeSpeech(to_server[0], from_server[1]);
  }
  ::close(to_server[0]);
  ::close(from_server[1]);
  // Not inherited by programs this one starts, nor by later servers' children.
  ::fcntl(to_server[1], F_SETFD, FD_CLOEXEC);
  ::fcntl(from_server[0], F_SETFD, FD_CLOEXEC);
  g_requests = to_server[1];
  g_replies = from_server[0];
}

// At most a day of samples at 48 kHz, and fewer phonemes than samples.
constexpr uint64_t kMaxSamples = uint64_t(86400) * 48000;

// Reads a spoken line's answer: false when it is cut short or out of bounds.
bool ReadUtterance(int fd, int32_t& status, std::string& chatter, EspeakUtterance& utterance) {
  uint64_t samples = 0, phonemes = 0;
  if (!ReadAll(fd, &status, sizeof status) || !ReadText(fd, chatter) ||
      !ReadAll(fd, &samples, sizeof samples) || samples > kMaxSamples) {
    return false;
  }
  utterance.samples.resize(samples);
  if (!ReadAll(fd, utterance.samples.data(), samples * sizeof(float)) ||
      !ReadAll(fd, &phonemes, sizeof phonemes) || phonemes > samples + 1000) {
    return false;
  }
  for (uint64_t i = 0; i < phonemes; ++i) {
    EspeakPhoneme p;
    if (!ReadAll(fd, &p.start, sizeof p.start) || !ReadText(fd, p.name)) return false;
    utterance.phonemes.push_back(std::move(p));
  }
  return true;
}

}  // namespace

void EspeakAfterFork() {
  if (g_requests < 0) return;  // espeak-ng had not started: it starts here when needed
  ::close(g_requests);
  ::close(g_replies);
  g_requests = g_replies = -1;
  StartSpeechServer();
}

EspeakUtterance EspeakSpeak(const std::string& text, const std::string& voice,
                            std::optional<int> rate, std::optional<int> pitch) {
  std::lock_guard lock(EspeakMutex());
  EnsureInitialized();
  SpeechRequest request{text, voice, rate.value_or(-1), pitch.value_or(-1)};
  uint8_t complete = 0;
  uint64_t size = 0;
  if (!WriteRequest(g_requests, request) || !ReadAll(g_replies, &complete, 1) ||
      !ReadAll(g_replies, &size, sizeof size) || !complete) {
    throw Failure("espeak-ng stopped while speaking with the voice '" + voice + "'");
  }
  EspeakUtterance utterance;
  int32_t status = kNotSpoken;
  std::string chatter;
  if (!ReadUtterance(g_replies, status, chatter, utterance)) {
    throw Failure("espeak-ng's answer for the voice '" + voice + "' was cut short");
  }
  if (status == kNoVoice) throw Failure("espeak-ng has no voice '" + voice + "'" + chatter);
  if (status != kSpoken) {
    throw Failure("espeak-ng could not speak with the voice '" + voice + "'" + chatter +
                  "; try another voice");
  }
  return utterance;
}

}  // namespace omokage
