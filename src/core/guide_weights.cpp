#include "core/guide_weights.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace wm {
namespace {

void check(const std::vector<double>& w) {
  for (double x : w)
    if (!std::isfinite(x) || x < 0) throw WireMeshError(ErrorKind::Usage, "weights: every weight must be finite and non-negative");
}

}  // namespace

GuideWeights::GuideWeights(std::vector<double> values, int vertexCount) {
  if (static_cast<int>(values.size()) != vertexCount)
    throw WireMeshError(ErrorKind::Usage, "weights: expected " + std::to_string(vertexCount) +
                                              " values (one per guide vertex), got " + std::to_string(values.size()));
  check(values);
  values_ = std::make_shared<const std::vector<double>>(std::move(values));
}

std::vector<double> GuideWeights::values(int vertexCount) const {
  if (!fits(vertexCount))
    throw WireMeshError(ErrorKind::Usage, "weights: painted for " + std::to_string(values_->size()) +
                                              " guide vertices, the guide has " + std::to_string(vertexCount));
  return values_ ? *values_ : std::vector<double>(std::max(vertexCount, 0), 1.0);
}

bool GuideWeights::isPainted() const {
  return values_ && std::any_of(values_->begin(), values_->end(), [](double x) { return x != 1.0; });
}

bool GuideWeights::operator==(const GuideWeights& o) const {
  if (!values_ || !o.values_) return !isPainted() && !o.isPainted();
  return *values_ == *o.values_;
}

GuideWeights GuideWeights::withValues(int vertexCount, const std::vector<int>& vertices,
                                      const std::vector<double>& values) const {
  if (vertices.size() != values.size())
    throw WireMeshError(ErrorKind::Usage, "weights: " + std::to_string(vertices.size()) + " vertices but " +
                                              std::to_string(values.size()) + " values");
  std::vector<double> w = this->values(vertexCount);
  for (size_t k = 0; k < vertices.size(); ++k) {
    if (vertices[k] < 0 || vertices[k] >= vertexCount)
      throw WireMeshError(ErrorKind::Usage, "weights: vertex " + std::to_string(vertices[k]) + " is not on the guide");
    w[vertices[k]] = values[k];
  }
  return GuideWeights(std::move(w), vertexCount);
}

}  // namespace wm
