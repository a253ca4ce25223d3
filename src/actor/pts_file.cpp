#include "actor/pts_file.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "util/error.h"
#include "util/file_io.h"

namespace omokage {
namespace {

// More points than any face annotation uses; beyond it the file is surely corrupt.
constexpr long kMaxPoints = 100000;

struct Token {
  std::string text;
  int column = 0;  // 1-based
};

struct Line {
  int number = 0;  // 1-based
  std::vector<Token> tokens;
};

std::vector<Line> SplitLines(const std::string& text) {
  std::vector<Line> lines;
  Line line{1, {}};
  int column = 1;
  std::optional<Token> token;
  auto end_token = [&] {
    if (token) line.tokens.push_back(*token);
    token.reset();
  };
  for (char c : text) {
    if (c == '\n') {
      end_token();
      lines.push_back(line);
      line = Line{line.number + 1, {}};
      column = 1;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      end_token();
    } else {
      if (!token) token = Token{"", column};
      token->text += c;
    }
    ++column;
  }
  end_token();
  lines.push_back(line);
  return lines;
}

class PtsParser {
 public:
  PtsParser(const std::string& text, const std::string& file, bool allow_nan)
      : lines_(SplitLines(text)), file_(file), allow_nan_(allow_nan) {}

  Eigen::MatrixX2d Parse() {
    ParseHeader();
    Eigen::MatrixX2d points(n_points_, 2);
    int count = 0;
    for (; next_ < lines_.size(); ++next_) {
      const Line& line = lines_[next_];
      if (line.tokens.empty()) continue;
      if (line.tokens[0].text == "}") {
        if (line.tokens.size() > 1) Fail(line, line.tokens[1], "unexpected text after '}'");
        if (count < n_points_) {
          Fail(line, line.tokens[0],
               "n_points says " + std::to_string(n_points_) + " but the file lists " +
                   std::to_string(count) + " points; fix n_points or add the missing points");
        }
        ++next_;
        ExpectOnlyBlankLines();
        return points;
      }
      if (count == n_points_) {
        Fail(line, line.tokens[0],
             "more points than n_points (" + std::to_string(n_points_) +
                 "); fix n_points or remove the extra lines, and end "
                 "the list with '}'");
      }
      points.row(count++) = ParsePoint(line);
    }
    const Line& last = lines_.back();
    throw InputError(FileLoc{file_, last.number, 1},
                     "missing '}' at the end of the point list; end it with a line '}'");
  }

 private:
  [[noreturn]] void Fail(const Line& line, const Token& token, const std::string& what) const {
    throw InputError(FileLoc{file_, line.number, token.column}, what);
  }

  // "version: 1" and "n_points: N" (either order), then "{".
  void ParseHeader() {
    bool have_version = false, have_count = false;
    for (; next_ < lines_.size(); ++next_) {
      const Line& line = lines_[next_];
      if (line.tokens.empty()) continue;
      const Token& key = line.tokens[0];
      if (key.text == "{") {
        if (line.tokens.size() > 1) Fail(line, line.tokens[1], "unexpected text after '{'");
        if (!have_version || !have_count) {
          Fail(line, key,
               std::string("missing '") + (have_version ? "n_points" : "version") +
                   ":' line before '{'; a .pts file starts with 'version: 1' and "
                   "'n_points: N'");
        }
        ++next_;
        return;
      }
      const bool is_version = key.text.rfind("version:", 0) == 0;
      const bool is_count = key.text.rfind("n_points:", 0) == 0;
      if (!is_version && !is_count) {
        Fail(line, key,
             "expected 'version: 1', 'n_points: N' or '{', got '" + key.text +
                 "'; is this an iBUG .pts file?");
      }
      const std::string value = HeaderValue(line);
      const Token& value_token = line.tokens.back();
      if (is_version) {
        if (value != "1" && value != "1.0") {
          Fail(line, value_token,
               "unknown .pts version '" + value + "'; only version 1 (iBUG 300-W) is read");
        }
        have_version = true;
      } else {
        n_points_ = ParseCount(line, value_token, value);
        have_count = true;
      }
    }
    throw InputError(FileLoc{file_, lines_.back().number, 1},
                     "missing '{' and the point list; a .pts file has 'version: 1', "
                     "'n_points: N', then '{', N lines 'x y', and '}'");
  }

  // The value of "key: value" or "key:value" (one or two tokens).
  std::string HeaderValue(const Line& line) const {
    const Token& key = line.tokens[0];
    const size_t colon = key.text.find(':');
    std::string value = colon == std::string::npos ? "" : key.text.substr(colon + 1);
    if (line.tokens.size() > 2 || (line.tokens.size() == 2 && !value.empty())) {
      Fail(line, line.tokens.back(), "unexpected text; write the header line as 'key: value'");
    }
    if (line.tokens.size() == 2) value = line.tokens[1].text;
    if (value.empty()) Fail(line, key, "missing value after '" + key.text + "'");
    return value;
  }

  int ParseCount(const Line& line, const Token& token, const std::string& value) const {
    long count = 0;
    const char* end = value.data() + value.size();
    auto [ptr, ec] = std::from_chars(value.data(), end, count);
    if (ec != std::errc() || ptr != end || count < 1 || count > kMaxPoints) {
      Fail(line, token,
           "n_points must be a whole number from 1 to " + std::to_string(kMaxPoints) + ", got '" +
               value + "'");
    }
    return static_cast<int>(count);
  }

  Eigen::RowVector2d ParsePoint(const Line& line) const {
    if (line.tokens.size() != 2) {
      Fail(line, line.tokens[std::min<size_t>(line.tokens.size() - 1, 2)],
           "a point line has exactly two numbers 'x y', got " + std::to_string(line.tokens.size()) +
               " fields");
    }
    Eigen::RowVector2d point;
    for (int i = 0; i < 2; ++i) point[i] = ParseCoordinate(line, line.tokens[i]);
    if (std::isnan(point[0]) != std::isnan(point[1])) {
      Fail(line, line.tokens[0], "a hidden point is 'nan nan'; both coordinates must be nan");
    }
    return point;
  }

  double ParseCoordinate(const Line& line, const Token& token) const {
    std::string text = token.text;
    if (!text.empty() && text[0] == '+') text.erase(0, 1);
    double value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end) {
      Fail(line, token,
           "'" + token.text +
               "' is not a number; write coordinates as decimals "
               "in pixels, e.g. '101.5 220.25'");
    }
    if (std::isnan(value)) {
      if (!allow_nan_) {
        Fail(line, token,
             "nan coordinate; every point of an actor's photo must be marked "
             "(nan marks hidden points only in --sample files)");
      }
      return std::numeric_limits<double>::quiet_NaN();
    }
    if (!std::isfinite(value)) Fail(line, token, "coordinate '" + token.text + "' is not finite");
    return value;
  }

  void ExpectOnlyBlankLines() const {
    for (size_t i = next_; i < lines_.size(); ++i) {
      if (!lines_[i].tokens.empty()) {
        Fail(lines_[i], lines_[i].tokens[0], "unexpected text after the closing '}'");
      }
    }
  }

  std::vector<Line> lines_;
  std::string file_;
  bool allow_nan_;
  size_t next_ = 0;
  int n_points_ = 0;
};

}  // namespace

Eigen::MatrixX2d ParsePts(const std::string& text, const std::string& file, bool allow_nan) {
  return PtsParser(text, file, allow_nan).Parse();
}

Eigen::MatrixX2d LoadPts(const std::string& path, bool allow_nan) {
  return ParsePts(ReadWholeFile(path), path, allow_nan);
}

std::string FormatPts(const Eigen::MatrixX2d& points) {
  std::string text = "version: 1\nn_points: " + std::to_string(points.rows()) + "\n{\n";
  char buffer[64];
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (std::isnan(points(i, 0)) || std::isnan(points(i, 1))) {
      text += "nan nan\n";
      continue;
    }
    std::snprintf(buffer, sizeof buffer, "%.17g %.17g\n", points(i, 0), points(i, 1));
    text += buffer;
  }
  return text + "}\n";
}

void SavePts(const std::string& path, const Eigen::MatrixX2d& points) {
  WriteFileAtomically(path, FormatPts(points));
}

}  // namespace omokage
