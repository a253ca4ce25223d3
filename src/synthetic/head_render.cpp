#include "synthetic/head_render.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "synthetic/head_model.h"
#include "synthetic/head_shape.h"
#include "synthetic/head_texture.h"

namespace omokage::synthetic {
namespace {

// Per-sample visibility: the nearest surface's part, triangle and barycentric weights.
struct SampleBuffer {
  int width = 0;
  std::vector<float> z;
  std::vector<float> hole_z;  // the nearest cut-away skin; inner parts show only behind it
  std::vector<int> triangle;
  std::vector<signed char> part;  // index into Head().parts, -1 = background
  std::vector<float> w1, w2;
};

struct ScreenVertex {
  float x, y, z;  // sample coordinates and depth (pixels, larger = farther)
};

// Scan-converts one part into the sample buffer. Skin samples inside the eye and mouth
// holes are skipped, so the eyeballs and the mouth behind them show through; those inner
// parts are drawn only behind a hole, so they can never poke through the skin. The skin
// must come first.
void RasterizePart(const MeshPart& part, int part_index, const std::vector<ScreenVertex>& v,
                   double lid_closure, SampleBuffer* buf) {
  const int n = buf->width;
  for (size_t t = 0; t < part.triangles.size(); ++t) {
    const std::array<int, 3>& tri = part.triangles[t];
    const ScreenVertex &a = v[tri[0]], &b = v[tri[1]], &c = v[tri[2]];
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-12f) continue;
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(n - 1, static_cast<int>(std::floor(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(n - 1, static_cast<int>(std::floor(std::max({a.y, b.y, c.y}))));
    const bool hole = !part.may_hole.empty() && part.may_hole[t];
    const bool inner = part.part == Part::kEyeball || part.part == Part::kSocket ||
                       part.part == Part::kMouth || part.part == Part::kUpperTeeth ||
                       part.part == Part::kLowerTeeth || part.part == Part::kTongue;
    const float inv = 1.0f / area;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const float px = static_cast<float>(x), py = static_cast<float>(y);
        const float w1 = ((px - a.x) * (c.y - a.y) - (py - a.y) * (c.x - a.x)) * inv;
        const float w2 = ((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x)) * inv;
        const float w0 = 1 - w1 - w2;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const float z = w0 * a.z + w1 * b.z + w2 * c.z;
        const size_t k = static_cast<size_t>(y) * n + x;
        if (z >= buf->z[k]) continue;
        if (inner && z <= buf->hole_z[k]) continue;  // inside the head, seen only through a hole
        if (hole) {
          const Eigen::Vector2f uv =
              w0 * part.uv[tri[0]] + w1 * part.uv[tri[1]] + w2 * part.uv[tri[2]];
          if (IsHole(DesignOf(ThetaOfS(uv.x()), PhiOfT(uv.y())), lid_closure)) {
            buf->hole_z[k] = std::min(buf->hole_z[k], z);
            continue;
          }
        }
        buf->z[k] = z;
        buf->triangle[k] = static_cast<int>(t);
        buf->part[k] = static_cast<signed char>(part_index);
        buf->w1[k] = w1;
        buf->w2[k] = w2;
      }
    }
  }
}

Eigen::Vector3f Bilinear(const cv::Mat& texture, float u, float v, bool wrap_u) {
  const int w = texture.cols, h = texture.rows;
  const float fx = u * w - 0.5f, fy = std::clamp(v * h - 0.5f, 0.0f, h - 1.0f);
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(fy);
  const float tx = fx - x0, ty = fy - y0;
  auto at = [&](int x, int y) -> Eigen::Vector3f {
    x = wrap_u ? (x % w + w) % w : std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    const cv::Vec3b& p = texture.at<cv::Vec3b>(y, x);
    return Eigen::Vector3f(p[0], p[1], p[2]) / 255.0f;
  };
  return (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) +
         ty * ((1 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
}

// The skin texture for a mix: expression textures weighted by the clamped weights.
cv::Mat MixedSkinTexture(const Eigen::VectorXd& weights) {
  Eigen::VectorXd w = weights.cwiseMax(0.0);
  if (w.sum() <= 0) w = Eigen::VectorXd::Unit(weights.size(), 0);
  w /= w.sum();
  std::vector<std::pair<const cv::Mat*, double>> parts;
  for (int e = 0; e < w.size(); ++e) {
    if (w[e] <= 0) continue;
    const cv::Mat* t = &SkinTexture(e);
    auto it = std::find_if(parts.begin(), parts.end(),
                           [&](const auto& p) { return p.first->data == t->data; });
    if (it == parts.end())
      parts.emplace_back(t, w[e]);
    else
      it->second += w[e];
  }
  if (parts.size() == 1) return *parts[0].first;
  cv::Mat sum(parts[0].first->size(), CV_32FC3, cv::Scalar::all(0));
  for (const auto& [texture, weight] : parts) {
    cv::Mat scaled;
    texture->convertTo(scaled, CV_32FC3, weight);
    sum += scaled;
  }
  cv::Mat out;
  sum.convertTo(out, CV_8UC3);
  return out;
}

Eigen::Vector3f Background(int x, int y, int size) {
  const float fy = static_cast<float>(y) / size, fx = static_cast<float>(x) / size;
  const float r2 = (fx - 0.5f) * (fx - 0.5f) + (fy - 0.42f) * (fy - 0.42f);
  const float f = 0.06f * std::exp(-r2 / 0.08f) - 0.1f * fy;
  return Eigen::Vector3f(0.68f, 0.66f, 0.64f) + Eigen::Vector3f::Constant(f);  // BGR
}

Eigen::Vector3f ShadeSample(const HeadModel& head, const SampleBuffer& buf, size_t k,
                            const cv::Mat& skin) {
  const MeshPart& part = head.parts[buf.part[k]];
  const std::array<int, 3>& tri = part.triangles[buf.triangle[k]];
  const float w1 = buf.w1[k], w2 = buf.w2[k], w0 = 1 - w1 - w2;
  if (part.texture >= 0) {
    const Eigen::Vector2f uv = w0 * part.uv[tri[0]] + w1 * part.uv[tri[1]] + w2 * part.uv[tri[2]];
    return part.texture == kSkinTexture ? Bilinear(skin, uv.x(), uv.y(), true)
                                        : Bilinear(EyeTexture(), uv.x(), uv.y(), false);
  }
  return w0 * part.colour[tri[0]] + w1 * part.colour[tri[1]] + w2 * part.colour[tri[2]];
}

// White where the pixel's centre sample shows the person.
cv::Mat PersonMatte(const SampleBuffer& buf, int size, int ss) {
  cv::Mat matte(size, size, CV_8U, cv::Scalar(0));
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const size_t k = static_cast<size_t>(y * ss + ss / 2) * buf.width + x * ss + ss / 2;
      if (buf.part[k] >= 0) matte.at<unsigned char>(y, x) = 255;
    }
  }
  return matte;
}

// White where the centre sample shows the head and lies in a front-facing triangle of
// `mesh`.
cv::Mat MeshMask(const TriangleMesh& mesh, const Eigen::MatrixX2d& points, const SampleBuffer& buf,
                 int size, int ss) {
  cv::Mat mask(size, size, CV_8U, cv::Scalar(0));
  for (const Triangle& t : mesh) {
    const Eigen::Vector2d a = points.row(t[0]), b = points.row(t[1]), c = points.row(t[2]);
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area <= 0) continue;  // back-facing in this view
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({a.x(), b.x(), c.x()}))));
    const int x1 =
        std::min(size - 1, static_cast<int>(std::floor(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({a.y(), b.y(), c.y()}))));
    const int y1 =
        std::min(size - 1, static_cast<int>(std::floor(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d p(x, y);
        const double e0 = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
        const double e1 = (c - b).x() * (p - b).y() - (c - b).y() * (p - b).x();
        const double e2 = (a - c).x() * (p - c).y() - (a - c).y() * (p - c).x();
        if (e0 < 0 || e1 < 0 || e2 < 0) continue;
        const size_t k = static_cast<size_t>(y * ss + ss / 2) * buf.width + x * ss + ss / 2;
        if (buf.part[k] >= 0) mask.at<unsigned char>(y, x) = 255;
      }
    }
  }
  return mask;
}

// Whether the z-buffer shows the point at view position `q` (pixels, z larger =
// farther): some sample within one pixel of it is background or no nearer than the
// point by more than a tolerance (2 pixels at 512: the surface's own slope across a
// sample at a grazing angle), so that only a nearer part of the head hides it.
bool PointShownBy(const SampleBuffer& buf, const Eigen::Vector3d& q, int size, int ss) {
  const double tolerance = size / 256.0;
  const double sx = (q.x() + 0.5) * ss - 0.5, sy = (q.y() + 0.5) * ss - 0.5;
  const int x0 = std::max(0, static_cast<int>(std::ceil(sx - ss)));
  const int x1 = std::min(buf.width - 1, static_cast<int>(std::floor(sx + ss)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(sy - ss)));
  const int y1 = std::min(buf.width - 1, static_cast<int>(std::floor(sy + ss)));
  if (x0 > x1 || y0 > y1) return false;  // outside the picture
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const size_t k = static_cast<size_t>(y) * buf.width + x;
      if (buf.part[k] < 0 || buf.z[k] >= q.z() - tolerance) return true;
    }
  }
  return false;
}

}  // namespace

double PixelsPerUnit(int size) { return 0.335 * size; }

cv::Mat BackgroundImage(int size) {
  cv::Mat out(size, size, CV_8UC3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const Eigen::Vector3f bg = Background(x, y, size) * 255.0f;
      out.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(bg.x()), cv::saturate_cast<uchar>(bg.y()),
                    cv::saturate_cast<uchar>(bg.z()));
    }
  }
  return out;
}

Eigen::Vector3d HeadFromModel(const Eigen::Vector3d& model, int size) {
  return PixelsPerUnit(size) * (model - Head().stable_centroid) +
         Eigen::Vector3d(size / 2.0, size / 2.0, 0);
}

Eigen::MatrixX3d HeadFeaturePoints(const Eigen::VectorXd& weights, int size) {
  const HeadModel& head = Head();
  Eigen::MatrixX3d points = FeaturePositions(head, DeformedVertices(head.parts[0], weights));
  const Eigen::Vector2d gaze = GazeDegrees(weights);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (head.features[static_cast<size_t>(i)].turns_with_gaze) {
      points.row(i) = TurnedWithGaze(points.row(i).transpose(), gaze).transpose();
    }
    points.row(i) = HeadFromModel(points.row(i).transpose(), size).transpose();
  }
  return points;
}

namespace {

// Head frame (pixels) → view at `pose`: rotation about the image centre.
struct ViewTransform {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d centre;
  ViewTransform(const Pose& pose, int size)
      : rotation(CameraFromHead(pose)), centre(size / 2.0, size / 2.0, 0) {}
  Eigen::Vector3d operator()(const Eigen::Vector3d& q) const {
    return rotation * (q - centre) + centre;
  }
};

Eigen::MatrixX2d ProjectPoints(const Eigen::MatrixX3d& points3d, const ViewTransform& view) {
  Eigen::MatrixX2d points(points3d.rows(), 2);
  for (Eigen::Index i = 0; i < points3d.rows(); ++i) {
    points.row(i) = view(points3d.row(i).transpose()).head<2>().transpose();
  }
  return points;
}

}  // namespace

Eigen::MatrixX2d HeadViewPoints(const Pose& pose, const Eigen::VectorXd& weights, int size) {
  return ProjectPoints(HeadFeaturePoints(weights, size), ViewTransform(pose, size));
}

HeadRender RenderHead(const Pose& pose, const Eigen::VectorXd& weights,
                      const RenderOptions& options) {
  const HeadModel& head = Head();
  const int size = options.size, ss = options.supersample;
  const ViewTransform view(pose, size);
  SampleBuffer buf;
  buf.width = size * ss;
  const size_t samples = static_cast<size_t>(buf.width) * buf.width;
  buf.z.assign(samples, std::numeric_limits<float>::infinity());
  buf.hole_z.assign(samples, std::numeric_limits<float>::infinity());
  buf.triangle.assign(samples, 0);
  buf.part.assign(samples, -1);
  buf.w1.assign(samples, 0);
  buf.w2.assign(samples, 0);
  const double lid_closure = LidClosure(weights);
  for (size_t p = 0; p < head.parts.size(); ++p) {
    const std::vector<Eigen::Vector3d> model = DeformedVertices(head.parts[p], weights);
    std::vector<ScreenVertex> screen(model.size());
    for (size_t i = 0; i < model.size(); ++i) {
      const Eigen::Vector3d q = view(HeadFromModel(model[i], size));
      screen[i] = {static_cast<float>((q.x() + 0.5) * ss - 0.5),
                   static_cast<float>((q.y() + 0.5) * ss - 0.5), static_cast<float>(q.z())};
    }
    RasterizePart(head.parts[p], static_cast<int>(p), screen, lid_closure, &buf);
  }
  HeadRender out;
  out.points3d = HeadFeaturePoints(weights, size);
  out.points = ProjectPoints(out.points3d, view);
  const cv::Mat skin = MixedSkinTexture(weights);
  out.image.create(size, size, CV_8UC3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      const Eigen::Vector3f bg = Background(x, y, size);
      for (int j = 0; j < ss; ++j) {
        for (int i = 0; i < ss; ++i) {
          const size_t k = static_cast<size_t>(y * ss + j) * buf.width + x * ss + i;
          sum += buf.part[k] < 0 ? bg : ShadeSample(head, buf, k, skin);
        }
      }
      sum *= 255.0f / (ss * ss);
      out.image.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(sum.x()), cv::saturate_cast<uchar>(sum.y()),
                    cv::saturate_cast<uchar>(sum.z()));
    }
  }
  out.mask = PersonMatte(buf, size, ss);
  out.face = MeshMask(head.face_mesh, out.points, buf, size, ss);
  if (options.keep_samples) {
    for (Eigen::Index i = 0; i < out.points3d.rows(); ++i) {
      out.visible.push_back(PointShownBy(buf, view(out.points3d.row(i).transpose()), size, ss));
    }
    out.part.create(buf.width, buf.width, CV_8U);
    out.param.create(buf.width, buf.width, CV_32FC2);
    for (int y = 0; y < buf.width; ++y) {
      for (int x = 0; x < buf.width; ++x) {
        const size_t k = static_cast<size_t>(y) * buf.width + x;
        const int p = buf.part[k];
        out.part.at<unsigned char>(y, x) =
            static_cast<unsigned char>(p < 0 ? Part::kBackground : head.parts[p].part);
        cv::Vec2f st(-1, -1);
        if (p == 0) {
          const std::array<int, 3>& tri = head.parts[0].triangles[buf.triangle[k]];
          const float w1 = buf.w1[k], w2 = buf.w2[k];
          const Eigen::Vector2f uv = (1 - w1 - w2) * head.parts[0].uv[tri[0]] +
                                     w1 * head.parts[0].uv[tri[1]] + w2 * head.parts[0].uv[tri[2]];
          st = cv::Vec2f(uv.x(), uv.y());
        }
        out.param.at<cv::Vec2f>(y, x) = st;
      }
    }
  }
  return out;
}

}  // namespace omokage::synthetic
