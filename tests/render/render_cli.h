// Running the real omokage binary from the render tests: a fresh folder per test, files
// written into it, commands run with their exit status and stderr.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "../common/run_omokage.h"

namespace omokage::testing {

/// A file's bytes (empty when it cannot be read).
inline std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// A text file's lines, without their line ends.
inline std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The number after `"key": ` in a JSON line (a failure of the calling test, and 0,
/// when the key is missing).
inline double JsonNumberAt(const std::string& line, const std::string& key) {
  const size_t at = line.find("\"" + key + "\": ");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << line;
    return 0;
  }
  return std::stod(line.substr(at + key.size() + 4));
}

// The point list under `key` ("points", "true_points") of a JSON Lines row, as written.
inline Eigen::MatrixX2d JsonPoints(const std::string& line, const std::string& key = "points") {
  const size_t start = line.find("\"" + key + "\": [[");
  const size_t end = line.find("]]", start);
  if (start == std::string::npos || end == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << line.substr(0, 80);
    return {};
  }
  std::vector<double> numbers;
  const size_t first = start + key.size() + 5;
  const std::string list = line.substr(first, end - first);
  for (size_t i = 0; i < list.size();) {
    if (list[i] == '-' || std::isdigit(static_cast<unsigned char>(list[i]))) {
      size_t used = 0;
      numbers.push_back(std::stod(list.substr(i), &used));
      i += used;
    } else {
      ++i;
    }
  }
  Eigen::MatrixX2d points(static_cast<Eigen::Index>(numbers.size() / 2), 2);
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    points.row(i) << numbers[2 * i], numbers[2 * i + 1];
  return points;
}

class RenderCliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("omokage-render-" + std::to_string(::getpid()) + "-" + test->test_suite_name() + "-" +
            test->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  /// A path in the test folder.
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  /// Renders `timeline` whole and as the piece `--frames first:end`, each with a data
  /// file, and checks that the piece's rows are the whole's. The whole's lines (header
  /// first); empty, with the test failed, when either render fails.
  std::vector<std::string> DataOfWholeMatchingPiece(const std::string& timeline, int first,
                                                    int end) {
    const CommandResult whole_run = RunOmokage("render " + timeline + " -o " + Path("whole.mp4") +
                                               " --data " + Path("whole.jsonl") + " --quiet");
    const CommandResult piece_run = RunOmokage(
        "render " + timeline + " -o " + Path("piece.mp4") + " --frames " + std::to_string(first) +
        ":" + std::to_string(end) + " --data " + Path("piece.jsonl") + " --quiet");
    if (whole_run.status != 0 || piece_run.status != 0) {
      ADD_FAILURE() << whole_run.err << piece_run.err;
      return {};
    }
    const std::vector<std::string> whole = Lines(Path("whole.jsonl"));
    const std::vector<std::string> piece = Lines(Path("piece.jsonl"));
    EXPECT_EQ(piece.size(), size_t(1 + end - first));
    for (int k = 1; k < int(piece.size()) && first + k < int(whole.size()); ++k)
      EXPECT_EQ(piece[k], whole[first + k]) << "frame " << first + k - 1;
    return whole;
  }

  /// Files in the test folder other than the timelines (.yaml).
  std::vector<std::string> Files() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) {
      if (e.path().extension() != ".yaml") names.push_back(e.path().filename().string());
    }
    return names;
  }

  std::filesystem::path dir_;
};

}  // namespace omokage::testing
