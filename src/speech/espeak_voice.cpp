#include "speech/espeak_voice.h"

#include <espeak-ng/speak_lib.h>

#include <cstring>
#include <mutex>

#include "util/error.h"

namespace omokage {
namespace {

std::mutex& EspeakMutex() {
  static std::mutex mutex;
  return mutex;
}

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
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                     espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
  if (rate <= 0) {
    throw Failure(
        "espeak-ng could not start: its voice data is missing; install the espeak-ng-data "
        "package (tools/install-deps.sh)");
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

EspeakUtterance EspeakSpeak(const std::string& text, const std::string& voice,
                            std::optional<int> rate, std::optional<int> pitch) {
  std::lock_guard lock(EspeakMutex());
  EnsureInitialized();
  if (espeak_SetVoiceByName(voice.c_str()) != EE_OK) {
    throw Failure("espeak-ng has no voice '" + voice + "'");
  }
  // Set every time: a previous line's rate or pitch must not carry over.
  espeak_SetParameter(espeakRATE, rate.value_or(espeakRATE_NORMAL), 0);
  espeak_SetParameter(espeakPITCH, pitch.value_or(50), 0);
  EspeakUtterance utterance;
  g_target = &utterance;
  const espeak_ERROR status = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                           espeakCHARS_UTF8, nullptr, nullptr);
  espeak_Synchronize();
  g_target = nullptr;
  if (status != EE_OK) throw Failure("espeak-ng could not speak \"" + text + "\"");
  return utterance;
}

}  // namespace omokage
