// Image files through libpng, TurboJPEG and libexif: what goes in comes out, in BGR,
// upright, and anything else is refused without a crash.
#include "util/image_file.h"

#include <gtest/gtest.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "util/error.h"

namespace omokage {
namespace {

// A picture whose every pixel differs, so that any turn or swap shows.
cv::Mat Gradient(int width, int height) {
  cv::Mat image(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uint8_t>(7 * x), static_cast<uint8_t>(5 * y),
                    static_cast<uint8_t>(100 + x + y));
    }
  }
  return image;
}

double Psnr(const cv::Mat& a, const cv::Mat& b) { return cv::PSNR(a, b); }

// A PNG written by libpng's simplified API in `format` from `pixels`.
std::string PngOf(const void* pixels, int width, int height, png_uint_32 format) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(width);
  png.height = static_cast<png_uint_32>(height);
  png.format = format;
  png_alloc_size_t size = 0;
  EXPECT_TRUE(png_image_write_to_memory(&png, nullptr, &size, 0, pixels, 0, nullptr));
  std::string bytes(size, '\0');
  EXPECT_TRUE(png_image_write_to_memory(&png, bytes.data(), &size, 0, pixels, 0, nullptr));
  bytes.resize(size);
  return bytes;
}

// `jpeg` with an EXIF block (APP1, big-endian TIFF) whose orientation tag is `value`.
std::string WithExifOrientation(const std::string& jpeg, int value) {
  const unsigned char tiff[] = {'M',  'M',
                                0,    42,
                                0,    0,
                                0,    8,  // header, first IFD at offset 8
                                0,    1,  // one entry
                                0x01, 0x12,
                                0,    3,
                                0,    0,
                                0,    1,  // tag 274 (orientation), SHORT, count 1
                                0,    static_cast<unsigned char>(value),
                                0,    0,
                                0,    0,
                                0,    0};  // no next IFD
  std::string app1 =
      std::string("Exif\0\0", 6) + std::string(reinterpret_cast<const char*>(tiff), sizeof tiff);
  const size_t length = app1.size() + 2;
  const std::string marker = {'\xff', '\xe1', static_cast<char>(length >> 8),
                              static_cast<char>(length & 255)};
  return jpeg.substr(0, 2) + marker + app1 + jpeg.substr(2);
}

TEST(ImageFile, PngRoundTripIsExact) {
  const cv::Mat image = Gradient(37, 21);
  const cv::Mat back = DecodeImage(EncodeImage(image, "a.png"));
  ASSERT_EQ(back.type(), CV_8UC3);
  ASSERT_EQ(back.size(), image.size());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0);
}

TEST(ImageFile, GreyPngIsSpreadOverThreeChannels) {
  cv::Mat grey(9, 11, CV_8UC1);
  cv::randu(grey, 0, 256);
  const cv::Mat back = DecodeImage(EncodeImage(grey, "g.PNG"));
  ASSERT_EQ(back.type(), CV_8UC3);
  cv::Mat channels[3];
  cv::split(back, channels);
  for (const cv::Mat& c : channels) EXPECT_EQ(cv::norm(c, grey, cv::NORM_INF), 0);
}

TEST(ImageFile, AlphaIsDroppedNotBlended) {
  cv::Mat bgra(6, 8, CV_8UC4);
  cv::randu(bgra, 0, 256);
  bgra.col(0).setTo(cv::Scalar(10, 20, 30, 0));  // fully transparent: colour kept anyway
  const cv::Mat back = DecodeImage(PngOf(bgra.data, bgra.cols, bgra.rows, PNG_FORMAT_BGRA));
  ASSERT_EQ(back.type(), CV_8UC3);
  cv::Mat bgr(bgra.size(), CV_8UC3);
  const int drop_alpha[] = {0, 0, 1, 1, 2, 2};
  cv::mixChannels(&bgra, 1, &bgr, 1, drop_alpha, 3);
  EXPECT_EQ(cv::norm(back, bgr, cv::NORM_INF), 0);
}

// An RGBA picture (straight alpha) is written as PNG with its alpha; JPEG has none.
TEST(ImageFile, BgraIsWrittenAsAnRgbaPngOnly) {
  cv::Mat bgra(7, 9, CV_8UC4);
  cv::randu(bgra, 0, 256);
  const std::string png = EncodeImage(bgra, "a.png");
  // The colour type in the IHDR chunk: 6 is RGB with alpha.
  ASSERT_GT(png.size(), 26u);
  EXPECT_EQ(png[25], 6);
  cv::Mat bgr(bgra.size(), CV_8UC3);
  const int drop_alpha[] = {0, 0, 1, 1, 2, 2};
  cv::mixChannels(&bgra, 1, &bgr, 1, drop_alpha, 3);
  EXPECT_EQ(cv::norm(DecodeImage(png), bgr, cv::NORM_INF), 0);
  EXPECT_THROW(EncodeImage(bgra, "a.jpg"), Failure);
}

TEST(ImageFile, PaletteWithTransparencyGivesThePaletteColours) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = 3;
  png.height = 2;
  png.format = PNG_FORMAT_RGBA_COLORMAP;  // written as PLTE with a tRNS chunk
  png.colormap_entries = 3;
  const uint8_t colormap[3 * 4] = {255, 0, 0, 255, 0, 255, 0, 0, 10, 20, 250, 128};
  const uint8_t indices[2 * 3] = {0, 1, 2, 2, 1, 0};
  png_alloc_size_t size = 0;
  ASSERT_TRUE(png_image_write_to_memory(&png, nullptr, &size, 0, indices, 0, colormap));
  std::string bytes(size, '\0');
  ASSERT_TRUE(png_image_write_to_memory(&png, bytes.data(), &size, 0, indices, 0, colormap));
  bytes.resize(size);
  ASSERT_NE(bytes.find("tRNS"), std::string::npos);
  const cv::Mat back = DecodeImage(bytes);
  ASSERT_EQ(back.size(), cv::Size(3, 2));
  for (int k = 0; k < 6; ++k) {
    const uint8_t* rgba = colormap + 4 * indices[k];
    EXPECT_EQ(back.at<cv::Vec3b>(k / 3, k % 3), cv::Vec3b(rgba[2], rgba[1], rgba[0])) << k;
  }
}

TEST(ImageFile, SixteenBitSamplesAreScaledNotGammaConverted) {
  // RGB, 16 bits per sample: 0, 1000, 30000, 65535 in turn.
  const uint16_t samples[4 * 3] = {0,     1000,  30000, 65535, 0,     1000,
                                   30000, 65535, 0,     1000,  30000, 65535};
  const cv::Mat back = DecodeImage(PngOf(samples, 4, 1, PNG_FORMAT_LINEAR_RGB));
  ASSERT_EQ(back.size(), cv::Size(4, 1));
  for (int k = 0; k < 12; ++k) {
    const int expected = static_cast<int>(std::lround(samples[k] * 255.0 / 65535.0));
    const int rgb = k % 3, x = k / 3;
    EXPECT_NEAR(back.at<cv::Vec3b>(0, x)[2 - rgb], expected, 1) << "sample " << k;
  }
}

TEST(ImageFile, JpegRoundTripIsClose) {
  const cv::Mat image = Gradient(64, 48);
  const std::string bytes = EncodeImage(image, "photo.JPEG");
  ASSERT_EQ(bytes.substr(0, 2), "\xff\xd8");
  const cv::Mat back = DecodeImage(bytes);
  ASSERT_EQ(back.size(), image.size());
  EXPECT_GT(Psnr(back, image), 38.0);
}

TEST(ImageFile, JpegIsTurnedUprightByItsExifOrientation) {
  // A 40x20 picture with a bright block in the stored top-left corner.
  cv::Mat stored(20, 40, CV_8UC3, cv::Scalar(30, 30, 30));
  stored(cv::Rect(0, 0, 8, 6)).setTo(cv::Scalar(250, 250, 250));
  const std::string jpeg = EncodeImage(stored, "s.jpg");
  struct Case {
    int orientation;
    cv::Size size;
    cv::Point corner;  // where the stored top-left corner lands
  };
  const Case cases[] = {{1, {40, 20}, {0, 0}},   {2, {40, 20}, {39, 0}}, {3, {40, 20}, {39, 19}},
                        {4, {40, 20}, {0, 19}},  {5, {20, 40}, {0, 0}},  {6, {20, 40}, {19, 0}},
                        {7, {20, 40}, {19, 39}}, {8, {20, 40}, {0, 39}}};
  for (const Case& c : cases) {
    const cv::Mat upright = DecodeImage(WithExifOrientation(jpeg, c.orientation));
    ASSERT_EQ(upright.size(), c.size) << "orientation " << c.orientation;
    EXPECT_GT(upright.at<cv::Vec3b>(c.corner)[0], 200) << "orientation " << c.orientation;
    const cv::Point opposite(c.size.width - 1 - c.corner.x, c.size.height - 1 - c.corner.y);
    EXPECT_LT(upright.at<cv::Vec3b>(opposite)[0], 60) << "orientation " << c.orientation;
  }
}

TEST(ImageFile, NotAnImageGivesAnEmptyPicture) {
  EXPECT_TRUE(DecodeImage("").empty());
  EXPECT_TRUE(DecodeImage("plain text, not a picture").empty());
  const std::string png = EncodeImage(Gradient(30, 30), "a.png");
  EXPECT_TRUE(DecodeImage(png.substr(0, png.size() / 2)).empty()) << "a truncated PNG";
  std::string corrupt = png;
  for (size_t k = 40; k < corrupt.size(); k += 7) corrupt[k] = static_cast<char>(~corrupt[k]);
  EXPECT_TRUE(DecodeImage(corrupt).empty()) << "a PNG with damaged data";
  const std::string jpeg = EncodeImage(Gradient(30, 30), "a.jpg");
  EXPECT_TRUE(DecodeImage(jpeg.substr(0, 20)).empty()) << "a truncated JPEG header";
}

TEST(ImageFile, AbsurdSizeInAHeaderIsRefusedBeforeAllocating) {
  std::string jpeg = EncodeImage(Gradient(16, 16), "a.jpg");
  const size_t sof = jpeg.find("\xff\xc0");  // baseline frame header: length, precision, h, w
  ASSERT_NE(sof, std::string::npos);
  for (size_t k : {sof + 5, sof + 7}) jpeg[k] = '\xea', jpeg[k + 1] = '\x60';  // 60000
  EXPECT_TRUE(DecodeImage(jpeg).empty()) << "60000 x 60000 would take 10.8 GB";
}

TEST(ImageFile, ReadsFilesAndRefusesMissingOnes) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("omokage-image-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const cv::Mat image = Gradient(12, 10);
  std::ofstream(dir / "a.png", std::ios::binary) << EncodeImage(image, "a.png");
  EXPECT_EQ(cv::norm(ReadImageFile((dir / "a.png").string()), image, cv::NORM_INF), 0);
  EXPECT_TRUE(ReadImageFile((dir / "missing.png").string()).empty());
  EXPECT_TRUE(ReadImageFile(dir.string()).empty()) << "a folder";
  std::filesystem::remove_all(dir);
}

TEST(ImageFile, AnOutputsFormatComesFromItsNameOrWhatItIs) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("omokage_format_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_EQ(OutputImageFormat("out.PNG"), ".png");
  EXPECT_EQ(OutputImageFormat("x/out.jpeg"), ".jpeg");
  EXPECT_EQ(OutputImageFormat((dir / "untyped").string()), "");
  EXPECT_EQ(OutputImageFormat((dir / "out.tif").string()), "");
  EXPECT_EQ(OutputImageFormat("/dev/null"), ".png") << "a device";
  const std::string fifo = (dir / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_EQ(OutputImageFormat(fifo), ".png");
  std::filesystem::create_symlink("target.jpg", dir / "link");  // dangling until written
  EXPECT_EQ(OutputImageFormat((dir / "link").string()), ".jpg");
  std::filesystem::create_symlink("target", dir / "untyped-link");
  EXPECT_EQ(OutputImageFormat((dir / "untyped-link").string()), "");
  std::filesystem::remove_all(dir);
}

TEST(ImageFile, WritesOnlyKnownFormatsAndPictures) {
  EXPECT_TRUE(IsImageFileName("out.png"));
  EXPECT_TRUE(IsImageFileName("OUT.JPG"));
  EXPECT_TRUE(IsImageFileName("x/out.jpeg"));
  EXPECT_FALSE(IsImageFileName("out.tif"));
  EXPECT_FALSE(IsImageFileName("png"));
  EXPECT_THROW(EncodeImage(Gradient(4, 4), "out.gif"), Failure);
  EXPECT_THROW(EncodeImage(cv::Mat(), "out.png"), Failure);
  EXPECT_THROW(EncodeImage(cv::Mat(4, 4, CV_32FC3), "out.png"), Failure);
}

}  // namespace
}  // namespace omokage
