#include "speech/wav_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "util/error.h"

namespace omokage {
namespace {

constexpr uint16_t kFormatPcm = 1;

}  // namespace

void WriteWavMono(const std::string& path, const std::vector<float>& samples, int sample_rate) {
  const uint32_t data_size = static_cast<uint32_t>(samples.size() * 2);
  std::string header = "RIFF....WAVEfmt ";
  auto put32 = [&header](uint32_t v) {
    for (int i = 0; i < 4; ++i) header.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  };
  auto put16 = [&header](uint16_t v) {
    header.push_back(static_cast<char>(v & 0xFF));
    header.push_back(static_cast<char>(v >> 8));
  };
  put32(16);
  put16(kFormatPcm);
  put16(1);
  put32(static_cast<uint32_t>(sample_rate));
  put32(static_cast<uint32_t>(sample_rate * 2));
  put16(2);
  put16(16);
  header += "data";
  put32(data_size);
  const uint32_t riff_size = static_cast<uint32_t>(header.size() - 8 + data_size);
  for (int i = 0; i < 4; ++i) header[4 + i] = static_cast<char>((riff_size >> (8 * i)) & 0xFF);

  const std::string temp = path + ".part";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(header.data(), header.size());
    for (float s : samples) {
      const float c = std::isfinite(s) ? std::clamp(s, -1.0f, 1.0f) : 0.0f;
      const auto v = static_cast<int16_t>(std::lround(c * 32767.0f));
      const char le[2] = {static_cast<char>(v & 0xFF), static_cast<char>((v >> 8) & 0xFF)};
      out.write(le, 2);
    }
    if (!out.flush()) {
      std::filesystem::remove(temp);
      throw Failure("could not write " + path);
    }
  }
  std::filesystem::rename(temp, path);
}

}  // namespace omokage
