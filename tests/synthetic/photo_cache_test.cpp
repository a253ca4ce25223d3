// The synthetic actor's photo cache: a second process reads what the first rendered,
// identically, and every cache failure falls back to rendering.
#include "synthetic/photo_cache.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>

#include "synthetic/synthetic_actor.h"

namespace omokage::synthetic {
namespace {

namespace fs = std::filesystem;

class PhotoCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("omokage-cache-test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    setenv("OMOKAGE_CACHE_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    unsetenv("OMOKAGE_CACHE_DIR");
    fs::remove_all(dir_);
  }

  // A photo that counts how often it is rendered.
  cv::Mat Photo(const std::string& key) {
    return CachedPhoto(key, [&] {
      ++renders_;
      cv::Mat image(24, 32, CV_8UC3);
      cv::randu(image, 0, 256);
      return image;
    });
  }

  std::vector<fs::path> CachedFiles() const {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
    return files;
  }

  fs::path dir_;
  int renders_ = 0;
};

TEST_F(PhotoCacheTest, SecondRequestReadsTheIdenticalImage) {
  const cv::Mat first = Photo("a");
  const cv::Mat second = Photo("a");
  EXPECT_EQ(renders_, 1);
  EXPECT_EQ(cv::norm(first, second, cv::NORM_INF), 0);
  EXPECT_EQ(CachedFiles().size(), 1u);
  Photo("b");
  EXPECT_EQ(renders_, 2) << "another key is another photo";
}

TEST_F(PhotoCacheTest, DamagedFileIsRenderedAgain) {
  const cv::Mat first = Photo("a");
  ASSERT_EQ(CachedFiles().size(), 1u);
  std::ofstream(CachedFiles()[0], std::ios::trunc) << "not a png";
  const cv::Mat again = Photo("a");
  EXPECT_EQ(renders_, 2);
  EXPECT_EQ(again.size(), first.size());
  Photo("a");
  EXPECT_EQ(renders_, 2) << "the re-rendered photo replaced the damaged file";
}

TEST_F(PhotoCacheTest, OffRendersEveryTime) {
  setenv("OMOKAGE_CACHE_DIR", "off", 1);
  Photo("a");
  Photo("a");
  EXPECT_EQ(renders_, 2);
  EXPECT_FALSE(fs::exists(dir_));
}

TEST_F(PhotoCacheTest, UnusableFolderFallsBackToRendering) {
  std::ofstream(dir_.string()) << "a file where the cache folder should be";
  const cv::Mat image = Photo("a");
  EXPECT_EQ(image.size(), cv::Size(32, 24));
  Photo("a");
  EXPECT_EQ(renders_, 2);
  fs::remove(dir_);
}

TEST_F(PhotoCacheTest, CachedActorEqualsRenderedActor) {
  SyntheticActorOptions options;
  options.size = 96;
  options.views = ParseSyntheticViews("neutral:-30:5,neutral:30:-5,smiling:10:0");
  setenv("OMOKAGE_CACHE_DIR", "off", 1);
  const Actor rendered = MakeSyntheticActor(options);
  setenv("OMOKAGE_CACHE_DIR", dir_.c_str(), 1);
  const Actor stored = MakeSyntheticActor(options);  // renders and stores
  const Actor read = MakeSyntheticActor(options);    // reads
  int photos = 0;  // the skins were built in memory by the first actor, so are not stored
  for (const fs::path& f : CachedFiles()) photos += f.filename().string().rfind("96_", 0) == 0;
  EXPECT_EQ(photos, 3);
  ASSERT_EQ(read.views.size(), rendered.views.size());
  for (size_t i = 0; i < read.views.size(); ++i) {
    EXPECT_EQ(cv::norm(read.views[i].image, rendered.views[i].image, cv::NORM_INF), 0) << i;
    EXPECT_EQ(cv::norm(stored.views[i].image, rendered.views[i].image, cv::NORM_INF), 0) << i;
    EXPECT_EQ((read.views[i].points - rendered.views[i].points).cwiseAbs().maxCoeff(), 0) << i;
  }
}

}  // namespace
}  // namespace omokage::synthetic
