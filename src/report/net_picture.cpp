#include "report/net_picture.h"

#include <QPainter>

#include "core/format.h"

#include <array>
#include <map>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "report/flattened_net.h"

namespace wm::ui {
namespace {

// A small depth-buffered rasterizer: flat-coloured triangles and lines into
// an RGB buffer at twice the picture's size (downsampled for antialiasing).
// Painter's order cannot draw a net lying on its guide: a large guide
// triangle's centroid is often nearer than the cell on it.
class Raster {
 public:
  Raster(int w, int h) : w_(w), h_(h), depth_(static_cast<size_t>(w) * h, std::numeric_limits<float>::infinity()),
                         rgb_(static_cast<size_t>(w) * h, qRgb(255, 255, 255)) {}

  // (x, y) in pixels, z the depth (smaller is nearer).
  void triangle(const Vec3& a, const Vec3& b, const Vec3& c, QRgb colour) {
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(area) < 1e-12) return;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(w_ - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(h_ - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double l0 = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / area;
        const double l1 = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / area;
        const double l2 = 1 - l0 - l1;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        plot(x, y, l0 * a.z() + l1 * b.z() + l2 * c.z(), colour);
      }
  }

  void line(const Vec3& a, const Vec3& b, QRgb colour) {
    const int steps = static_cast<int>(std::ceil(std::max(std::abs(b.x() - a.x()), std::abs(b.y() - a.y())))) + 1;
    for (int s = 0; s <= steps; ++s) {
      const Vec3 p = a + (b - a) * (static_cast<double>(s) / steps);
      plot(static_cast<int>(p.x()), static_cast<int>(p.y()), p.z(), colour);
    }
  }

  // A screen-space disk at one depth (a marker on the surface).
  void disk(const Vec3& c, double radius, QRgb colour) {
    const int r = static_cast<int>(std::ceil(radius));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= radius * radius) plot(static_cast<int>(c.x()) + dx, static_cast<int>(c.y()) + dy, c.z(), colour);
  }

  QImage image() const {
    QImage out(w_, h_, QImage::Format_RGB32);
    for (int y = 0; y < h_; ++y) std::copy_n(rgb_.begin() + static_cast<size_t>(y) * w_, w_, reinterpret_cast<QRgb*>(out.scanLine(y)));
    return out;
  }

 private:
  void plot(int x, int y, double z, QRgb colour) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    const size_t k = static_cast<size_t>(y) * w_ + x;
    if (z >= depth_[k]) return;
    depth_[k] = static_cast<float>(z);
    rgb_[k] = colour;
  }
  int w_, h_;
  std::vector<float> depth_;
  std::vector<QRgb> rgb_;
};

}  // namespace

QImage renderNetPicture(const GuideSurface* guide, const ChebyshevNet& net, double shearLimit, QSize size,
                        const std::vector<std::pair<Vec3, QColor>>& dots) {
  // The view: principal axes of the net (else the guide), so the picture
  // faces the design whatever its placement; an isometric direction in that
  // frame, framing the net with a quarter of its size around it.
  std::vector<Vec3> points;
  for (const NetCell& c : net.cells())
    if (c.live)
      for (int v : c.v) points.push_back(net.position(v));
  if (points.empty() && guide)
    for (int v = 0; v < guide->vertexCount(); ++v) points.push_back(guide->position(v));
  if (points.empty() || size.isEmpty()) {
    QImage blank(size.isEmpty() ? QSize(1, 1) : size, QImage::Format_RGB32);
    blank.fill(Qt::white);
    return blank;
  }
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Columns by increasing variance: the last is the design's longest axis.
  const Vec3 e0 = eig.eigenvectors().col(2), e1 = eig.eigenvectors().col(1), e2 = eig.eigenvectors().col(0);
  const Vec3 view = (-0.45 * e0 - 0.35 * e1 - 0.82 * e2).normalized();  // from the camera into the scene
  Vec3 up = e1 - e1.dot(view) * view;
  if (up.squaredNorm() < 1e-12) up = e0 - e0.dot(view) * view;
  up.normalize();
  // Principal axes have no sign: up points along its dominant world axis, so
  // a model made y-up or z-up is not drawn upside down.
  Eigen::Index axis = 0;
  up.cwiseAbs().maxCoeff(&axis);
  if (up[axis] < 0) up = -up;
  const Vec3 right = view.cross(up).normalized();
  const Vec3 light = (-view + 0.4 * up + 0.3 * right).normalized();

  double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
  for (const Vec3& p : points) {
    const double x = (p - mean).dot(right), y = (p - mean).dot(up);
    xMin = std::min(xMin, x), xMax = std::max(xMax, x), yMin = std::min(yMin, y), yMax = std::max(yMax, y);
  }
  constexpr int kSupersample = 2;
  const int W = size.width() * kSupersample, H = size.height() * kSupersample;
  const double extent = std::max({xMax - xMin, yMax - yMin, 1e-300});
  const double scale = std::min(W / (1.25 * std::max(xMax - xMin, 0.3 * extent)), H / (1.25 * std::max(yMax - yMin, 0.3 * extent)));
  const double cx = 0.5 * (xMin + xMax), cy = 0.5 * (yMin + yMax);
  auto project = [&](const Vec3& p) {
    const Vec3 d = p - mean;
    return Vec3(0.5 * W + (d.dot(right) - cx) * scale, 0.5 * H - (d.dot(up) - cy) * scale, d.dot(view));
  };
  auto shade = [&](const QColor& base, const Vec3& normal) {
    const double lambert = std::abs(normal.dot(light));  // two-sided: open guides show their back
    const double k = 0.35 + 0.65 * lambert;
    return qRgb(static_cast<int>(base.red() * k), static_cast<int>(base.green() * k), static_cast<int>(base.blue() * k));
  };
  Raster raster(W, H);
  if (guide) {
    const QColor grey(210, 210, 210);
    for (int f = 0; f < guide->faceCount(); ++f) {
      const auto t = guide->faceVertices(f);
      const Vec3 a = guide->position(t[0]), b = guide->position(t[1]), c = guide->position(t[2]);
      const Vec3 n = (b - a).cross(c - a);
      if (n.squaredNorm() == 0) continue;
      raster.triangle(project(a), project(b), project(c), shade(grey, n.normalized()));
    }
  }
  // The net lies on the guide (or within a fraction of ℓ of it): its depth is
  // biased by ℓ towards the camera so it wins there, far less than the
  // thickness of any part, so cells on the far side stay hidden.
  const Vec3 bias(0, 0, -net.edgeLength());
  const bool outline = net.edgeLength() * scale > 8 * kSupersample;  // wires while a cell is several pixels across
  const QRgb wire = qRgb(25, 40, 80);
  for (int k = 0; k < net.cellCount(); ++k) {
    const NetCell& c = net.cell(k);
    if (!c.live) continue;
    Vec3 p[4], q[4];
    for (int i = 0; i < 4; ++i) p[i] = net.position(c.v[i]), q[i] = project(p[i]) + bias;
    Vec3 n = (p[2] - p[0]).cross(p[3] - p[1]);
    if (n.squaredNorm() == 0) n = view;
    double shear = 0;
    for (double g : net.cornerShear(k)) shear += std::abs(g) / 4;
    const QRgb colour = shade(shearColour(shear, shearLimit), n.normalized());
    raster.triangle(q[0], q[1], q[2], colour);
    raster.triangle(q[0], q[2], q[3], colour);
    if (outline)
      for (int i = 0; i < 4; ++i) raster.line(q[i] + 0.5 * bias, q[(i + 1) % 4] + 0.5 * bias, wire);
  }
  // Markers on the surface: drawn where the surface in front does not hide
  // them (a depth bias of 2% of the picture's extent).
  const double radius = 0.012 * std::min(W, H);
  for (const auto& [p, colour] : dots) raster.disk(project(p) + Vec3(0, 0, -0.02 * extent), radius, colour.rgb());
  return raster.image().scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
}

QColor seedShareColour(double share) { return QColor::fromHsvF(0.66 - 0.5 * std::clamp(share, 0.0, 1.0), 0.9, 0.95); }

QImage renderSeedMap(const GuideSurface& guide, const std::vector<SweepSample>& samples, QSize size) {
  const auto perSeed = seedShares(samples);
  const int best = bestSample(samples);
  std::vector<std::pair<Vec3, QColor>> dots;
  for (const auto& [seed, share] : perSeed) dots.emplace_back(seed, seedShareColour(share));
  const int bar = std::max(40, size.height() / 10);
  const QImage picture = renderNetPicture(&guide, ChebyshevNet(1.0), kPi / 4, QSize(size.width(), size.height() - bar), dots);
  QImage out(size, QImage::Format_RGB32);
  out.fill(Qt::white);
  QPainter p(&out);
  p.drawImage(0, 0, picture);
  p.setRenderHint(QPainter::Antialiasing);
  const int x0 = size.width() / 20, w = size.width() / 3, y0 = size.height() - bar + bar / 6, h = bar / 4;
  for (int k = 0; k < w; ++k) {
    p.setPen(seedShareColour(static_cast<double>(k) / w));
    p.drawLine(x0 + k, y0, x0 + k, y0 + h);
  }
  QFont font("Sans");
  font.setPixelSize(std::max(8, bar / 4));
  p.setFont(font);
  p.setPen(Qt::black);
  p.drawText(QPointF(x0, y0 + h + font.pixelSize() * 1.1), "0%");
  p.drawText(QPointF(x0 + w - 4 * font.pixelSize(), y0 + h + font.pixelSize() * 1.1), QObject::tr("100% of the target"));
  if (best >= 0) {
    // The caption across the top, shrunk to fit the width.
    const SweepSample& b = samples[best];
    const QString caption = QObject::tr("%1 seeds; best: sample %2 at %3, angle %4°, %5% covered within γmax")
                                .arg(perSeed.size())
                                .arg(b.index)
                                .arg(QString::fromStdString(pointText(b.seed)))
                                .arg(b.angleDeg, 0, 'g', 4)
                                .arg(100 * b.targetFraction, 0, 'f', 1);
    const double fit = QFontMetricsF(font, &out).horizontalAdvance(caption);
    if (fit > 0.9 * size.width()) font.setPixelSize(std::max(6, static_cast<int>(font.pixelSize() * 0.9 * size.width() / fit)));
    p.setFont(font);
    p.drawText(QPointF(x0, font.pixelSize() * 1.4), caption);
  }
  return out;
}

}  // namespace wm::ui
