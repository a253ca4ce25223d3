#include "synthetic/photo_cache.h"

#include <elf.h>
#include <link.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <system_error>
#include <vector>

#include "actor/file_io.h"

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
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "omokage";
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

}  // namespace

cv::Mat CachedPhoto(const std::string& key, const std::function<cv::Mat()>& render) {
  const fs::path folder = CacheFolder();
  if (folder.empty()) return render();
  const fs::path file = folder / (key + ".png");
  std::error_code ec;
  if (fs::exists(file, ec)) {
    cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (!image.empty()) return image;
  }
  cv::Mat image = render();
  std::vector<unsigned char> png;
  if (cv::imencode(".png", image, png)) {
    try {
      WriteFileAtomically(file.string(), std::string(png.begin(), png.end()));
    } catch (...) {
      // A full or read-only disk only costs the next process a render.
    }
  }
  return image;
}

}  // namespace omokage::synthetic
