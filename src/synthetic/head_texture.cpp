#include "synthetic/head_texture.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <thread>
#include <vector>

#include "synthetic/head_expressions.h"
#include "synthetic/head_shape.h"
#include "synthetic/photo_cache.h"

namespace omokage::synthetic {
namespace {

constexpr std::uint32_t kSeed = 0x6f6d6f6bu;  // every texture is a function of this seed

double SmoothStep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

double Hash(std::int64_t x, std::int64_t y, std::int64_t z, std::uint32_t seed) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^
                    static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull ^ seed;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  return static_cast<double>(h >> 11) / 9007199254740992.0;
}

// Trilinear value noise in [0, 1] with smooth interpolation.
double Noise(const Eigen::Vector3d& p, std::uint32_t seed) {
  const Eigen::Vector3d f = p.array().floor();
  const std::int64_t x = static_cast<std::int64_t>(f.x()), y = static_cast<std::int64_t>(f.y()),
                     z = static_cast<std::int64_t>(f.z());
  Eigen::Vector3d t = p - f;
  t = t.array() * t.array() * (3 - 2 * t.array());
  double c[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) c[i][j][k] = Hash(x + i, y + j, z + k, seed);
  double out = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        out += c[i][j][k] * (i ? t.x() : 1 - t.x()) * (j ? t.y() : 1 - t.y()) *
               (k ? t.z() : 1 - t.z());
      }
  return out;
}

double Gauss(double x, double y, double cx, double cy, double sx, double sy) {
  const double dx = (x - cx) / sx, dy = (y - cy) / sy;
  return std::exp(-(dx * dx + dy * dy));
}

Eigen::Vector3d Mix(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) {
  return a + (b - a) * std::clamp(t, 0.0, 1.0);
}

// Distance from p to segment ab.
double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

struct Texel {
  Eigen::Vector3d position;  // neutral, model units
  Eigen::Vector3d normal;
  Eigen::Vector2d design;
  double theta = 0, phi = 0, front = 0, occlusion = 1;
};

// Eyes, lids and brows on the skin (RGB albedo).
Eigen::Vector3d EyeRegion(const Texel& t, const cv::Mat& brows, int i, int j, Eigen::Vector3d c) {
  const double x = t.design.x(), y = t.design.y();
  const int side = x < 0 ? -1 : 1;
  const double u = (x - side * kEyeX) * side / kEyeHalfWidth;
  if (std::abs(u) < 1.25 && std::abs(y - kEyeY) < 0.12) {
    const double up = UpperLidY(x, side), lo = LowerLidY(x, side);
    const double along = std::max(0.0, 1 - 0.6 * u * u);
    const double lash = std::exp(-std::pow(std::max(0.0, up - y) / (0.004 + 0.003 * (u > 0)), 2));
    c *= 1 - 0.78 * lash * (y < up + 0.002) * along;
    c *= 1 - 0.3 * std::exp(-std::pow(std::max(0.0, y - lo) / 0.003, 2)) * (y > lo - 0.002) * along;
    c *= 1 - 0.16 * std::exp(-std::pow((up - 0.03 - y) / 0.006, 2)) * along;  // lid crease
    c = Mix(c, {0.8, 0.5, 0.5}, 0.5 * Gauss(u, y - kEyeY, -1.02, 0, 0.08, 0.012));
  }
  const double brow = brows.at<unsigned char>(j, i) / 255.0;
  return Mix(c, {0.2, 0.13, 0.09}, 0.9 * brow);
}

Eigen::Vector3d MouthAndNose(const Texel& t, Eigen::Vector3d c) {
  const double x = t.design.x(), y = t.design.y();
  if (std::abs(x) < kMouthHalfWidth + 0.03 && std::abs(y - kMouthY) < 0.1) {
    const double up = UpperLipBorderY(x), lo = LowerLipBorderY(x), line = MouthLineY(x);
    const double inside =
        SmoothStep(up - 0.003, up + 0.003, y) * (1 - SmoothStep(lo - 0.003, lo + 0.003, y)) *
        (1 - SmoothStep(kMouthHalfWidth - 0.01, kMouthHalfWidth + 0.005, std::abs(x)));
    const Eigen::Vector3d lip =
        y < line ? Eigen::Vector3d(0.68, 0.36, 0.36) : Eigen::Vector3d(0.74, 0.42, 0.41);
    const double creases = 0.06 * std::pow(std::abs(std::sin(x * 260)), 8);
    c = Mix(c, lip * (1 - creases), inside);
    const double line_dark =
        std::exp(-std::pow((y - line) / 0.004, 2)) *
        SmoothStep(kMouthHalfWidth + 0.02, kMouthHalfWidth - 0.02, std::abs(x));
    c *= 1 - 0.45 * line_dark;
    c *= 1 - 0.25 * Gauss(std::abs(x), y, kMouthHalfWidth + 0.004, line, 0.012, 0.01);
  }
  for (int side : {-1, 1}) {
    const double n = Gauss(x, y, side * 0.038, 0.263, 0.02, 0.0095);
    c = Mix(c, {0.25, 0.12, 0.1}, 1.2 * n);
  }
  return c;
}

Eigen::Vector3d HairColour(double s, double tt) {
  const double strands = Noise({s * 900, tt * 30, 0.5}, kSeed + 11);
  const double clumps = Noise({s * 90, tt * 6, 2.5}, kSeed + 12);
  const double v = 0.55 + 0.5 * strands * (0.6 + 0.4 * clumps);
  return Eigen::Vector3d(0.2, 0.125, 0.08) * v;
}

// Skin colour (RGB, lit) of one texel.
Eigen::Vector3d SkinColour(const Texel& t, const cv::Mat& brows, int i, int j, double s,
                           double tt) {
  const Eigen::Vector3d& p = t.position;
  const double x = t.design.x(), y = t.design.y();
  Eigen::Vector3d c(0.87, 0.67, 0.57);
  const double low = Noise(p * 5, kSeed + 1) - 0.5;
  const double mid = Noise(p * 45, kSeed + 2) - 0.5;
  const double pores = Noise(p * 190, kSeed + 3) - 0.5;
  const double freckles = std::max(0.0, Noise(p * 80, kSeed + 4) - 0.72);
  c *= 1 + 0.08 * low + 0.045 * mid + 0.07 * pores - 0.4 * freckles;
  if (t.front > 0) {
    const double cheek =
        Gauss(std::abs(x), y, 0.31, 0.24, 0.12, 0.1) + 0.6 * Gauss(x, y, 0, kNoseTipY, 0.05, 0.04);
    c = Mix(c, {0.9, 0.55, 0.5}, 0.35 * cheek * t.front);
    const double under_eye = Gauss(std::abs(x), y, kEyeX, kEyeY + 0.07, 0.09, 0.028);
    c = Mix(c, {0.62, 0.48, 0.46}, 0.3 * under_eye * t.front);
    c = EyeRegion(t, brows, i, j, c);
    c = MouthAndNose(t, c);
  }
  const double hair_edge = Noise({s * 400, tt * 60, 7.5}, kSeed + 13) - 0.5;
  const double hair = SmoothStep(0.35, 0.65, HairAmount(t.theta, t.phi) + 0.35 * hair_edge);
  c = Mix(c, HairColour(s, tt), hair);
  const Eigen::Vector3f lit = ShadeToBgr(t.normal, c.cast<float>());
  Eigen::Vector3d bgr = lit.cast<double>() * t.occlusion;
  if (hair > 0) {  // a soft sheen on the hair, view independent like the rest
    const Eigen::Vector3d light = Eigen::Vector3d(-0.3, -0.7, -0.65).normalized();
    bgr += Eigen::Vector3d::Constant(0.08 * hair * std::pow(std::max(0.0, t.normal.dot(light)), 6));
  }
  return bgr;
}

// Eyebrows as many short hair strokes, drawn into a texture-space mask.
cv::Mat BrowMask() {
  cv::Mat mask(kSkinTextureSize, kSkinTextureSize, CV_8U, cv::Scalar(0));
  auto texel = [](const Eigen::Vector2d& d) {
    const Eigen::Vector2d st = ParamsOfDesign(d);
    return cv::Point(static_cast<int>(std::lround(st.x() * kSkinTextureSize * 16)),
                     static_cast<int>(std::lround(st.y() * kSkinTextureSize * 16)));
  };
  for (int side : {-1, 1}) {
    for (int k = 0; k < 420; ++k) {
      const double a = Hash(k, side, 1, kSeed), b = Hash(k, side, 2, kSeed),
                   r = Hash(k, side, 3, kSeed);
      const double x = 0.1 + 0.36 * a;
      const double half = 0.016 * (1 - 0.55 * a);
      const double y = BrowY(x) + half * (2 * b - 1);
      const double angle = (-0.9 + 0.75 * a + 0.3 * (r - 0.5));
      const double len = 0.016 + 0.012 * r;
      const Eigen::Vector2d p0(side * x, y);
      const Eigen::Vector2d p1 =
          p0 + len * Eigen::Vector2d(side * std::cos(angle), std::sin(angle));
      cv::line(mask, texel(p0), texel(p1), cv::Scalar(150 + 100 * r), 1, cv::LINE_AA, 4);
    }
  }
  cv::GaussianBlur(mask, mask, cv::Size(3, 3), 0.6);
  return mask;
}

void ParallelRows(int rows, const std::function<void(int)>& row) {
  const int threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) {
    pool.emplace_back([&, k] {
      for (int j = k; j < rows; j += threads) row(j);
    });
  }
  for (std::thread& t : pool) t.join();
}

std::vector<Texel> SkinTexels() {
  const int n = kSkinTextureSize;
  std::vector<Texel> texels(static_cast<size_t>(n) * n);
  ParallelRows(n, [&](int j) {
    for (int i = 0; i < n; ++i) {
      Texel& t = texels[static_cast<size_t>(j) * n + i];
      const double s = (i + 0.5) / n, tt = (j + 0.5) / n;
      t.theta = ThetaOfS(s);
      t.phi = PhiOfT(tt);
      t.design = DesignOf(t.theta, t.phi);
      t.position = SkinPosition(s, tt);
      t.front = SmoothStep(0.25, 0.7, std::cos(t.theta) * std::cos(t.phi));
    }
  });
  cv::Mat z(n, n, CV_32F);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const auto at = [&](int ii, int jj) -> const Eigen::Vector3d& {
        return texels[static_cast<size_t>(std::clamp(jj, 0, n - 1)) * n + (ii + n) % n].position;
      };
      Texel& t = texels[static_cast<size_t>(j) * n + i];
      const Eigen::Vector3d ds = at(i + 1, j) - at(i - 1, j), dt = at(i, j + 1) - at(i, j - 1);
      Eigen::Vector3d normal = dt.cross(ds);
      if (normal.norm() < 1e-12) normal = t.position;
      t.normal = normal.normalized();
      z.at<float>(j, i) = static_cast<float>(t.position.z());
    }
  }
  // Ambient occlusion, roughly: skin deeper than its surroundings is darker.
  cv::Mat around;
  cv::blur(z, around, cv::Size(31, 31), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      Texel& t = texels[static_cast<size_t>(j) * n + i];
      const double depth = z.at<float>(j, i) - around.at<float>(j, i);
      t.occlusion = 1 - std::clamp(depth * 7.0, 0.0, 0.3) * t.front;
    }
  }
  return texels;
}

cv::Mat BaseSkin(const std::vector<Texel>& texels) {
  const int n = kSkinTextureSize;
  const cv::Mat brows = BrowMask();
  cv::Mat out(n, n, CV_8UC3);
  ParallelRows(n, [&](int j) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d c = SkinColour(texels[static_cast<size_t>(j) * n + i], brows, i, j,
                                           (i + 0.5) / n, (j + 0.5) / n);
      out.at<cv::Vec3b>(j, i) =
          cv::Vec3b(cv::saturate_cast<uchar>(c.x() * 255), cv::saturate_cast<uchar>(c.y() * 255),
                    cv::saturate_cast<uchar>(c.z() * 255));
    }
  });
  return out;
}

struct Crease {
  Eigen::Vector2d a, b;
  double width, strength;
};

constexpr double kCreaseReach = 6;  // a crease's reach, in widths

// An expression's own wrinkles, as short segments in design coordinates.
std::vector<Crease> Creases(int expression) {
  std::vector<Crease> out;
  auto curve = [&](Eigen::Vector2d p, double angle, double bend, double len, double width,
                   double strength, int steps) {
    for (int k = 0; k < steps; ++k) {
      const double fade = std::sin(kPi * (k + 0.5) / steps);
      const Eigen::Vector2d q = p + len / steps * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      out.push_back({p, q, width, strength * fade});
      p = q;
      angle += bend / steps;
    }
  };
  const std::string& name = ExpressionNames().at(expression);
  for (int side : {-1, 1}) {
    const Eigen::Vector2d corner(side * (kEyeX + kEyeHalfWidth + 0.02), kEyeY - 0.01);
    const double out_angle = side > 0 ? 0 : kPi;
    if (name == "smiling") {
      for (double a : {-0.6, -0.22, 0.15, 0.5}) {
        curve(corner + 0.01 * Eigen::Vector2d(side, a), out_angle + side * a, side * 0.25, 0.06,
              0.0022, 0.55, 6);
      }
      curve({side * 0.1, 0.27}, side > 0 ? 1.15 : kPi - 1.15, -side * 0.35, 0.24, 0.005, 0.5, 8);
      curve({side * (kEyeX - 0.09), kEyeY + 0.06}, out_angle + side * 0.15, -side * 0.3, 0.16,
            0.003, 0.3, 6);
    } else if (name == "angry") {
      curve({side * 0.028, -0.31}, kPi / 2 - side * 0.12, 0, 0.13, 0.0035, 0.6, 5);
      curve({side * 0.06, -0.29}, kPi / 2 - side * 0.25, 0, 0.08, 0.003, 0.35, 4);
    } else if (name == "disgusted") {
      curve({side * 0.1, 0.27}, side > 0 ? 1.15 : kPi - 1.15, -side * 0.35, 0.17, 0.005, 0.4, 6);
    }
  }
  if (name == "disgusted") {  // across the root of the nose
    for (double y : {-0.07, -0.035, 0.0}) curve({-0.055, y}, 0.1, -0.2, 0.11, 0.0025, 0.45, 5);
  }
  if (name == "sad") {  // the middle of the forehead, above the raised inner brows
    for (double y : {-0.37, -0.42}) curve({-0.13, y + 0.01}, -0.08, 0.16, 0.26, 0.003, 0.4, 8);
  }
  if (name == "afraid") {
    for (double y : {-0.4, -0.47, -0.54}) curve({-0.22, y + 0.02}, -0.1, 0.2, 0.44, 0.003, 0.4, 10);
  }
  if (name == "angry") curve({-0.045, -0.15}, 0, 0, 0.09, 0.003, 0.35, 4);
  if (name == "surprised") {
    for (double y : {-0.39, -0.46, -0.53, -0.6}) {
      curve({-0.32, y + 0.02}, -0.12, 0.24, 0.64, 0.003, 0.45, 14);
    }
  }
  return out;
}

cv::Mat AddCreases(const cv::Mat& base, const std::vector<Crease>& creases) {
  cv::Mat out = base.clone();
  if (creases.empty()) return out;
  const int n = kSkinTextureSize;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Crease& c : creases) {
    for (const Eigen::Vector2d& p : {c.a, c.b}) {
      const Eigen::Vector2d st = ParamsOfDesign(p) * n;
      lo = lo.cwiseMin(st);
      hi = hi.cwiseMax(st);
    }
  }
  const int i0 = std::max(0, static_cast<int>(lo.x()) - 12),
            i1 = std::min(n, static_cast<int>(hi.x()) + 12);
  const int j0 = std::max(0, static_cast<int>(lo.y()) - 12),
            j1 = std::min(n, static_cast<int>(hi.y()) + 12);
  ParallelRows(j1 - j0, [&](int r) {
    const int j = j0 + r;
    for (int i = i0; i < i1; ++i) {
      const Eigen::Vector2d d = DesignOf(ThetaOfS((i + 0.5) / n), PhiOfT((j + 0.5) / n));
      double dark = 0, light = 0;
      for (const Crease& c : creases) {
        const double dist = SegmentDistance(d, c.a, c.b);
        // Beyond this both terms are below 1e-6 and cannot change a texel.
        if (dist > kCreaseReach * c.width) continue;
        dark = std::max(dark, c.strength * std::exp(-std::pow(dist / c.width, 2)));
        light = std::max(light, 0.4 * c.strength * std::exp(-std::pow(dist / c.width - 2.2, 2)));
      }
      if (dark == 0 && light == 0) continue;
      cv::Vec3b& px = out.at<cv::Vec3b>(j, i);
      for (int k = 0; k < 3; ++k) {
        px[k] = cv::saturate_cast<uchar>(px[k] * (1 - 0.45 * dark + 0.12 * light));
      }
    }
  });
  return out;
}

const cv::Mat& NeutralSkin() {
  static const cv::Mat skin = BaseSkin(SkinTexels());
  return skin;
}

// Each expression's skin is built when first asked for: most renders need one or two.
struct LazySkin {
  std::once_flag once;
  cv::Mat texture;
};

}  // namespace

const cv::Mat& SkinTexture(int expression) {
  // Closed lids are the open face's skin drawn over the eyes: no creases of their own.
  // Nor have eyes turned: the skin is the open face's.
  const std::string& name = ExpressionNames().at(static_cast<size_t>(expression));
  if (name == "blink" || name.rfind("eyes_", 0) == 0) return SkinTexture(0);
  static std::vector<LazySkin> skins(ExpressionNames().size());
  LazySkin& skin = skins.at(static_cast<size_t>(expression));
  std::call_once(skin.once, [&] {
    skin.texture =
        CachedPhoto("skin-" + ExpressionNames().at(static_cast<size_t>(expression)), [&] {
          const std::vector<Crease> creases = Creases(expression);
          return creases.empty() ? NeutralSkin() : AddCreases(NeutralSkin(), creases);
        });
  });
  return skin.texture;
}

Eigen::Vector3f ShadeToBgr(const Eigen::Vector3d& normal, const Eigen::Vector3f& albedo_rgb) {
  static const Eigen::Vector3d key = Eigen::Vector3d(-0.35, -0.55, -0.76).normalized();
  static const Eigen::Vector3d fill = Eigen::Vector3d(0.75, -0.1, -0.65).normalized();
  static const Eigen::Vector3d half = (key + Eigen::Vector3d(0, 0, -1)).normalized();
  const double diffuse = std::max(0.0, (normal.dot(key) + 0.3) / 1.3);
  const double soft = std::max(0.0, normal.dot(fill));
  const double shade = 0.3 + 0.62 * diffuse + 0.16 * soft;
  const double spec = 0.05 * std::pow(std::max(0.0, normal.dot(half)), 20);
  // Light passing through skin warms the shadows a little.
  const Eigen::Vector3d warm(1.0, 0.97 - 0.05 * (1 - diffuse), 0.95 - 0.08 * (1 - diffuse));
  const Eigen::Vector3d rgb =
      albedo_rgb.cast<double>().cwiseProduct(warm) * shade + Eigen::Vector3d::Constant(spec);
  return Eigen::Vector3f(static_cast<float>(rgb.z()), static_cast<float>(rgb.y()),
                         static_cast<float>(rgb.x()));
}

const cv::Mat& EyeTexture() {
  static const cv::Mat texture = [] {
    const int n = kEyeTextureSize;
    cv::Mat out(n, n, CV_8UC3);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double dx = 2 * (i + 0.5) / n - 1, dy = 2 * (j + 0.5) / n - 1;
        const double r = std::min(1.0, std::hypot(dx, dy));
        const Eigen::Vector3d normal(dx, dy, -std::sqrt(std::max(0.0, 1 - r * r)));
        const double angle = std::atan2(dy, dx);
        Eigen::Vector3d c(0.93, 0.9, 0.88);
        c = Mix(c, {0.88, 0.66, 0.64}, SmoothStep(0.55, 0.95, std::abs(dx)) * 0.6);
        const double fibres =
            Noise({std::cos(angle) * 18, std::sin(angle) * 18, r * 6}, kSeed + 21);
        Eigen::Vector3d iris = Mix({0.42, 0.28, 0.15}, {0.2, 0.13, 0.07}, fibres);
        iris = Mix(iris, {0.52, 0.4, 0.22}, 0.5 * SmoothStep(0.23, 0.14, r));
        iris *= 1 - 0.55 * SmoothStep(0.29, 0.35, r);
        c = Mix(c, iris, SmoothStep(0.36, 0.345, r));
        c = Mix(c, {0.03, 0.03, 0.03}, SmoothStep(0.145, 0.13, r));
        c *= 0.5 + 0.5 * SmoothStep(-0.5, -0.05, dy);  // the upper lid's shadow
        Eigen::Vector3f bgr = ShadeToBgr(normal, c.cast<float>());
        const double glint = SmoothStep(0.06, 0.035, std::hypot(dx + 0.14, dy + 0.16));
        bgr += Eigen::Vector3f::Constant(static_cast<float>(0.85 * glint));
        out.at<cv::Vec3b>(j, i) = cv::Vec3b(cv::saturate_cast<uchar>(bgr.x() * 255),
                                            cv::saturate_cast<uchar>(bgr.y() * 255),
                                            cv::saturate_cast<uchar>(bgr.z() * 255));
      }
    }
    return out;
  }();
  return texture;
}

}  // namespace omokage::synthetic
