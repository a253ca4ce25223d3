#include "util/image_file.h"

#include <libexif/exif-data.h>
#include <png.h>
#include <setjmp.h>
#include <turbojpeg.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "util/error.h"
#include "util/file_name.h"
#include "util/input_file.h"
#include "util/output_guard.h"

namespace omokage {
namespace {

// Larger pictures are refused before their pixels are allocated (a damaged or hostile
// header can claim 65535 x 65535): 2^28 is 268 megapixels, beyond any camera's photo.
constexpr int64_t kMaxPixels = int64_t{1} << 28;

bool SizeAllowed(int64_t width, int64_t height) {
  return width > 0 && height > 0 && width * height <= kMaxPixels;
}

bool IsPng(const std::string& bytes) {
  return bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0;
}

bool IsJpeg(const std::string& bytes) {
  return bytes.size() >= 3 && std::memcmp(bytes.data(), "\xff\xd8\xff", 3) == 0;
}

// libpng's reader, reading from memory.
struct PngInput {
  const std::string& bytes;
  size_t at = 0;
};

void ReadPngBytes(png_structp png, png_bytep out, png_size_t count) {
  auto& in = *static_cast<PngInput*>(png_get_io_ptr(png));
  if (in.bytes.size() - in.at < count) png_error(png, "truncated file");
  std::memcpy(out, in.bytes.data() + in.at, count);
  in.at += count;
}

// A bad file is an empty result for the caller to report, not libpng's own message.
void QuietPngError(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void QuietPngWarning(png_structp, png_const_charp) {}

// Asks libpng for 8-bit BGR whatever the file holds: palettes and low bit depths are
// expanded, 16-bit samples scaled (not treated as linear light), alpha (or a tRNS
// transparency) dropped as stored.
void RequestBgr(png_structp png, png_infop info) {
  const int colour = png_get_color_type(png, info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  if (png_get_bit_depth(png, info) == 16) png_set_scale_16(png);
  // Expanding a palette with a tRNS chunk adds an alpha channel, dropped like any other.
  if ((colour & PNG_COLOR_MASK_ALPHA) || png_get_valid(png, info, PNG_INFO_tRNS)) {
    png_set_strip_alpha(png);
  }
  if (colour == PNG_COLOR_TYPE_GRAY || colour == PNG_COLOR_TYPE_GRAY_ALPHA)
    png_set_gray_to_rgb(png);
  png_set_bgr(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
}

// Decodes into `pixels` (allocated here); false on any libpng error. No C++ object with
// a destructor lives in this frame, because png_error leaves it by longjmp.
bool ReadPng(png_structp png, png_infop info, PngInput* input, cv::Mat* pixels,
             std::vector<png_bytep>* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, input, ReadPngBytes);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info),
                    height = png_get_image_height(png, info);
  if (!SizeAllowed(width, height)) return false;
  RequestBgr(png, info);
  if (png_get_channels(png, info) != 3 || png_get_bit_depth(png, info) != 8) return false;
  pixels->create(static_cast<int>(height), static_cast<int>(width), CV_8UC3);
  rows->resize(height);
  for (png_uint_32 y = 0; y < height; ++y) (*rows)[y] = pixels->ptr(static_cast<int>(y));
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  return true;
}

cv::Mat DecodePng(const std::string& bytes) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, QuietPngError, QuietPngWarning);
  if (!png) return {};
  png_infop info = png_create_info_struct(png);
  PngInput input{bytes};
  cv::Mat pixels;
  std::vector<png_bytep> rows;
  const bool read = info && ReadPng(png, info, &input, &pixels, &rows);
  png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  return read ? pixels : cv::Mat();
}

// EXIF's orientation tag (1..8: how the stored pixels must be turned to stand upright),
// 1 when there is none. Cameras store portraits sideways and set this tag.
int ExifOrientation(const std::string& jpeg) {
  const std::unique_ptr<ExifData, void (*)(ExifData*)> exif(
      exif_data_new_from_data(reinterpret_cast<const unsigned char*>(jpeg.data()),
                              static_cast<unsigned int>(jpeg.size())),
      exif_data_unref);
  if (!exif) return 1;
  const ExifEntry* entry = exif_data_get_entry(exif.get(), EXIF_TAG_ORIENTATION);
  if (!entry || entry->format != EXIF_FORMAT_SHORT || entry->components < 1) return 1;
  const int value = exif_get_short(entry->data, exif_data_get_byte_order(exif.get()));
  return value >= 1 && value <= 8 ? value : 1;
}

// Turns stored pixels upright; the cases are EXIF's (TIFF 6.0, tag 274).
cv::Mat Upright(const cv::Mat& stored, int orientation) {
  cv::Mat out;
  switch (orientation) {
    case 2:
      cv::flip(stored, out, 1);
      return out;  // mirrored left-right
    case 3:
      cv::flip(stored, out, -1);
      return out;  // upside down
    case 4:
      cv::flip(stored, out, 0);
      return out;  // mirrored top-bottom
    case 5:
      cv::transpose(stored, out);
      return out;
    case 6:
      cv::rotate(stored, out, cv::ROTATE_90_CLOCKWISE);
      return out;
    case 7:
      cv::transpose(stored, out);
      cv::flip(out, out, -1);
      return out;
    case 8:
      cv::rotate(stored, out, cv::ROTATE_90_COUNTERCLOCKWISE);
      return out;
    default:
      return stored;
  }
}

using TurboJpeg = std::unique_ptr<void, int (*)(tjhandle)>;

cv::Mat DecodeJpeg(const std::string& bytes) {
  const TurboJpeg jpeg(tjInitDecompress(), tjDestroy);
  if (!jpeg) return {};
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  int width = 0, height = 0, subsampling = 0, colourspace = 0;
  if (tjDecompressHeader3(jpeg.get(), data, bytes.size(), &width, &height, &subsampling,
                          &colourspace) != 0 ||
      !SizeAllowed(width, height)) {
    return {};
  }
  cv::Mat bgr(height, width, CV_8UC3);
  if (tjDecompress2(jpeg.get(), data, bytes.size(), bgr.data, width, static_cast<int>(bgr.step),
                    height, TJPF_BGR, TJFLAG_ACCURATEDCT) != 0) {
    return {};
  }
  return Upright(bgr, ExifOrientation(bytes));
}

std::string EncodePng(const cv::Mat& image) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.cols);
  png.height = static_cast<png_uint_32>(image.rows);
  png.format = image.channels() == 1   ? PNG_FORMAT_GRAY
               : image.channels() == 4 ? PNG_FORMAT_BGRA
                                       : PNG_FORMAT_BGR;
  const auto stride = static_cast<png_int_32>(image.step / image.elemSize1());
  // Room for the largest PNG these pixels can give: one compression pass, not two (one
  // to measure, one to write), which halves the time of a PNG sequence's frames.
  png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(png);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.data, stride, nullptr)) {
    throw Failure(std::string("cannot encode a PNG: ") + png.message);
  }
  bytes.resize(size);
  return bytes;
}

std::string EncodeJpeg(const cv::Mat& image) {
  const TurboJpeg jpeg(tjInitCompress(), tjDestroy);
  if (!jpeg) throw Failure("cannot start the JPEG encoder");
  const bool grey = image.channels() == 1;
  unsigned char* out = nullptr;
  unsigned long size = 0;
  if (tjCompress2(jpeg.get(), image.data, image.cols, static_cast<int>(image.step), image.rows,
                  grey ? TJPF_GRAY : TJPF_BGR, &out, &size, grey ? TJSAMP_GRAY : TJSAMP_444, 95,
                  TJFLAG_ACCURATEDCT) != 0) {
    tjFree(out);
    throw Failure(std::string("cannot encode a JPEG: ") + tjGetErrorStr2(jpeg.get()));
  }
  std::string bytes(reinterpret_cast<const char*>(out), size);
  tjFree(out);
  return bytes;
}

}  // namespace

cv::Mat DecodeImage(const std::string& bytes) {
  if (IsPng(bytes)) return DecodePng(bytes);
  if (IsJpeg(bytes)) return DecodeJpeg(bytes);
  return {};
}

cv::Mat ReadImageFile(const std::string& path) {
  NoteInputFile(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return {};
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size < 8) return {};
  if (size > kMaxImageFileBytes) {
    throw InputError(FileLoc{path}, "is larger than " + ByteCount(kMaxImageFileBytes) +
                                        ", the limit for a picture; give a smaller file");
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes(8, '\0');
  if (!in.read(bytes.data(), 8)) return {};
  if (!IsPng(bytes) && !IsJpeg(bytes)) return {};  // not worth reading a large file for
  // One read into a buffer of the file's size: photos are megabytes.
  bytes.resize(size);
  in.read(bytes.data() + 8, static_cast<std::streamsize>(size - 8));
  bytes.resize(8 + static_cast<size_t>(in.gcount()));
  return DecodeImage(bytes);
}

bool IsImageFileName(const std::string& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

std::string OutputImageFormat(const std::string& path) {
  if (IsImageFileName(path)) return LowerExtension(path);
  if (IsSpecialFile(path)) return ".png";
  const std::string target = RenameTarget(path);
  return IsImageFileName(target) ? LowerExtension(target) : "";
}

std::string EncodeImage(const cv::Mat& image, const std::string& path) {
  if (image.empty() || image.depth() != CV_8U || image.channels() == 2) {
    throw Failure("cannot encode " + path + ": only 8-bit colour or grey pictures are written");
  }
  const std::string ext = LowerExtension(path);
  if (ext == ".png") return EncodePng(image);
  if (image.channels() == 4) throw Failure("cannot write " + path + ": JPEG has no alpha");
  if (ext == ".jpg" || ext == ".jpeg") return EncodeJpeg(image);
  throw Failure("cannot write " + path + ": give a .png or .jpg name");
}

}  // namespace omokage
