#include "synthetic/photo_cache.h"

#include <elf.h>
#include <link.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <system_error>
#include <vector>

#include "util/file_io.h"

namespace omokage::synthetic {
namespace {

namespace fs = std::filesystem;

// Folders of other builds unused this long are removed when a new one is made.
constexpr auto kUnusedLifetime = std::chrono::hours(24);

// Hex of the NT_GNU_BUILD_ID note of the program (the first loaded object); empty
// when the linker wrote none.
std::string ProgramBuildId() {
  std::string id;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        auto& hex = *static_cast<std::string*>(out);
        for (int h = 0; h < info->dlpi_phnum && hex.empty(); ++h) {
          const ElfW(Phdr)& ph = info->dlpi_phdr[h];
          if (ph.p_type != PT_NOTE) continue;
          const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
          const char* end = p + ph.p_memsz;
          while (p + sizeof(ElfW(Nhdr)) <= end) {
            ElfW(Nhdr) note;
            std::memcpy(&note, p, sizeof note);
            const char* name = p + sizeof note;
            const char* desc = name + ((note.n_namesz + 3) & ~3u);
            if (note.n_type == NT_GNU_BUILD_ID && note.n_namesz == 4 &&
                std::memcmp(name, "GNU", 4) == 0 && desc + note.n_descsz <= end) {
              static const char digits[] = "0123456789abcdef";
              for (unsigned k = 0; k < note.n_descsz; ++k) {
                const auto byte = static_cast<unsigned char>(desc[k]);
                hex += digits[byte >> 4];
                hex += digits[byte & 15];
              }
              break;
            }
            p = desc + ((note.n_descsz + 3) & ~3u);
          }
        }
        return 1;  // the program comes first; the shared libraries do not matter
      },
      &id);
  return id;
}

fs::path CacheRoot() {
  const char* own = std::getenv("OMOKAGE_CACHE_DIR");
  if (own && *own) return std::string(own) == "off" ? fs::path() : fs::path(own);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return fs::path(xdg) / "omokage";
  if (const char* home = std::getenv("HOME"); home && *home) {
    return fs::path(home) / ".cache" / "omokage";
  }
  return {};
}

void RemoveUnusedSiblings(const fs::path& folder) {
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  for (const fs::directory_entry& e : fs::directory_iterator(folder.parent_path(), ec)) {
    if (e.path() == folder || e.path().filename().string().rfind("synthetic-", 0) != 0) continue;
    const auto used = fs::last_write_time(e.path(), ec);
    if (!ec && now - used > kUnusedLifetime) fs::remove_all(e.path(), ec);
  }
}

// This build's folder (created, and marked as used), or empty when there is none. The
// environment is read on every call, so a caller may redirect the cache at any time.
fs::path CacheFolder() {
  static const std::string id = ProgramBuildId();
  const fs::path root = CacheRoot();
  if (root.empty() || id.empty()) return {};
  const fs::path dir = root / ("synthetic-" + id);
  std::error_code ec;
  const bool made = fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) return {};
  if (made) RemoveUnusedSiblings(dir);
  fs::last_write_time(dir, fs::file_time_type::clock::now(), ec);
  return dir;
}

// Files start with a tag naming their kind, then 32-bit sizes, then the data as it is in
// memory: reading one is a copy, not a decode (PNG decoding had cost 0.1 s per start).
constexpr char kImageTag[8] = {'o', 'm', 'k', 'i', 'm', 'g', '0', '1'};
constexpr char kMatricesTag[8] = {'o', 'm', 'k', 'm', 'a', 't', '0', '1'};

// Reads the cached file's bytes, or nothing (no cache, no file, unreadable).
std::optional<std::string> ReadCached(const fs::path& file) {
  std::error_code ec;
  if (file.empty() || !fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    return ReadWholeFile(file.string());
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void StoreCached(const fs::path& file, const std::string& bytes) {
  if (file.empty()) return;
  try {
    WriteFileAtomically(file.string(), bytes);
  } catch (...) {
    // A full or read-only disk only costs the next process a render.
  }
}

// Reads what Append wrote, advancing `at`; false when `bytes` is too short.
template <typename T>
bool Take(const std::string& bytes, size_t& at, T* out, size_t count = 1) {
  const size_t size = sizeof(T) * count;
  if (bytes.size() - at < size) return false;
  if (size > 0) std::memcpy(out, bytes.data() + at, size);  // an empty matrix has no data
  at += size;
  return true;
}

template <typename T>
void Append(std::string& bytes, const T* data, size_t count = 1) {
  if (count > 0) bytes.append(reinterpret_cast<const char*>(data), sizeof(T) * count);
}

std::string ImageBytes(const cv::Mat& image) {
  std::string bytes(kImageTag, sizeof kImageTag);
  const int32_t header[3] = {image.cols, image.rows, image.type()};
  Append(bytes, header, 3);
  for (int y = 0; y < image.rows; ++y)
    Append(bytes, image.ptr<char>(y), image.cols * image.elemSize());
  return bytes;
}

// The image in a cached file, read straight into its pixels (24 photos are 19 MB: a
// second copy showed in the start-up time); empty when the file is not one of ours.
cv::Mat ReadCachedImage(const fs::path& file) {
  if (file.empty()) return {};
  std::ifstream in(file, std::ios::binary);
  char tag[sizeof kImageTag];
  int32_t header[3];
  if (!in.read(tag, sizeof tag) || std::memcmp(tag, kImageTag, sizeof tag) != 0 ||
      !in.read(reinterpret_cast<char*>(header), sizeof header) || header[0] < 1 || header[1] < 1 ||
      header[0] > 65535 || header[1] > 65535 || header[2] != CV_8UC3) {
    return {};
  }
  cv::Mat image(header[1], header[0], header[2]);
  const auto size = static_cast<std::streamsize>(image.total() * image.elemSize());
  if (!in.read(reinterpret_cast<char*>(image.data), size) || in.peek() != EOF) return {};
  return image;
}

std::string MatricesBytes(const std::vector<Eigen::MatrixXd>& matrices) {
  std::string bytes(kMatricesTag, sizeof kMatricesTag);
  const auto count = static_cast<int32_t>(matrices.size());
  Append(bytes, &count);
  for (const Eigen::MatrixXd& m : matrices) {
    const int32_t shape[2] = {static_cast<int32_t>(m.rows()), static_cast<int32_t>(m.cols())};
    Append(bytes, shape, 2);
    Append(bytes, m.data(), static_cast<size_t>(m.size()));
  }
  return bytes;
}

std::optional<std::vector<Eigen::MatrixXd>> MatricesOf(const std::string& bytes) {
  size_t at = sizeof kMatricesTag;
  int32_t count = 0;
  if (bytes.compare(0, at, kMatricesTag, sizeof kMatricesTag) != 0 || !Take(bytes, at, &count) ||
      count < 0 || count > 1024) {
    return std::nullopt;
  }
  std::vector<Eigen::MatrixXd> matrices;
  for (int32_t k = 0; k < count; ++k) {
    int32_t shape[2];
    if (!Take(bytes, at, shape, 2) || shape[0] < 0 || shape[1] < 0 ||
        int64_t(shape[0]) * shape[1] > int64_t(bytes.size())) {
      return std::nullopt;
    }
    Eigen::MatrixXd m(shape[0], shape[1]);
    if (!Take(bytes, at, m.data(), static_cast<size_t>(m.size()))) return std::nullopt;
    matrices.push_back(std::move(m));
  }
  if (at != bytes.size()) return std::nullopt;
  return matrices;
}

fs::path CacheFile(const std::string& key, const char* extension) {
  const fs::path folder = CacheFolder();
  return folder.empty() ? fs::path() : folder / (key + extension);
}

}  // namespace

cv::Mat CachedPhoto(const std::string& key, const std::function<cv::Mat()>& render) {
  const fs::path file = CacheFile(key, ".image");
  if (cv::Mat image = ReadCachedImage(file); !image.empty()) return image;
  cv::Mat image = render();
  if (image.type() == CV_8UC3) StoreCached(file, ImageBytes(image));
  return image;
}

std::vector<Eigen::MatrixXd> CachedMatrices(
    const std::string& key, const std::function<std::vector<Eigen::MatrixXd>()>& compute) {
  const fs::path file = CacheFile(key, ".matrices");
  if (const auto bytes = ReadCached(file)) {
    if (auto matrices = MatricesOf(*bytes)) return *matrices;
  }
  std::vector<Eigen::MatrixXd> matrices = compute();
  StoreCached(file, MatricesBytes(matrices));
  return matrices;
}

}  // namespace omokage::synthetic
