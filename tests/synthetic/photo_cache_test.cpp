// The synthetic actor's photo cache: a second process reads what the first rendered
// (photos and points), identically, and every cache failure falls back to rendering.
#include "synthetic/photo_cache.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstring>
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

TEST_F(PhotoCacheTest, MatricesComeBackBitIdentical) {
  int computed = 0;
  const auto compute = [&] {
    ++computed;
    Eigen::MatrixXd a = Eigen::MatrixXd::Random(5, 3), b(0, 2), c(1, 1);
    a(0, 0) = 1.0 / 3.0;  // not a short decimal
    c(0, 0) = -0.0;
    return std::vector<Eigen::MatrixXd>{a, b, c};
  };
  const std::vector<Eigen::MatrixXd> first = CachedMatrices("m", compute);
  const std::vector<Eigen::MatrixXd> second = CachedMatrices("m", compute);
  EXPECT_EQ(computed, 1);
  ASSERT_EQ(second.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    ASSERT_EQ(second[k].rows(), first[k].rows());
    ASSERT_EQ(second[k].cols(), first[k].cols());
    if (first[k].size() == 0) continue;  // an empty matrix has no data to compare
    EXPECT_EQ(std::memcmp(second[k].data(), first[k].data(), sizeof(double) * first[k].size()), 0);
  }
  // A file cut short is computed again and replaced.
  ASSERT_EQ(CachedFiles().size(), 1u);
  fs::resize_file(CachedFiles()[0], fs::file_size(CachedFiles()[0]) - 8);
  CachedMatrices("m", compute);
  EXPECT_EQ(computed, 2);
  CachedMatrices("m", compute);
  EXPECT_EQ(computed, 2);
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
  // The skins were built in memory by the first actor, so are not stored.
  int photos = 0, points = 0, frames = 0;
  for (const fs::path& f : CachedFiles()) {
    const std::string name = f.filename().string();
    photos += name.rfind("96_", 0) == 0 && f.extension() == ".image";
    points += name.rfind("96_", 0) == 0 && f.extension() == ".matrices";
    frames += name == "frame-96.matrices";
  }
  EXPECT_EQ(photos, 3);
  EXPECT_EQ(points, 3);
  EXPECT_EQ(frames, 1);
  EXPECT_EQ(read.point_count, rendered.point_count);
  EXPECT_EQ(read.triangles, rendered.triangles);
  EXPECT_EQ(read.stable, rendered.stable);
  ASSERT_TRUE(read.reference && rendered.reference);
  EXPECT_EQ((*read.reference - *rendered.reference).cwiseAbs().maxCoeff(), 0);
  ASSERT_EQ(read.views.size(), rendered.views.size());
  for (size_t i = 0; i < read.views.size(); ++i) {
    EXPECT_EQ(cv::norm(read.views[i].image, rendered.views[i].image, cv::NORM_INF), 0) << i;
    EXPECT_EQ(cv::norm(stored.views[i].image, rendered.views[i].image, cv::NORM_INF), 0) << i;
    EXPECT_EQ((read.views[i].points - rendered.views[i].points).cwiseAbs().maxCoeff(), 0) << i;
  }
}

}  // namespace
}  // namespace omokage::synthetic
