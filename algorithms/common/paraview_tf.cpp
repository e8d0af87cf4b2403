#include "paraview_tf.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "error.h"

namespace umvr {
namespace {

using nlohmann::json;

// A flat array of `stride`-tuples with finite numbers and non-decreasing x.
std::vector<double> tuples(const json& preset, const char* key, std::size_t stride, const std::string& source) {
  if (!preset.contains(key))
    throw InputError(source + ": no \"" + key + "\" (" +
                     (std::string(key) == "Points" ? "the scalar opacity; save the preset with opacities"
                                                   : "the colour map") +
                     ")");
  const json& a = preset[key];
  if (!a.is_array() || a.empty() || a.size() % stride)
    throw InputError(source + ": \"" + key + "\" must be a flat array of " + std::to_string(stride) +
                     "-tuples of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number() || !std::isfinite(a[i].get<double>()))
      throw InputError(source + ": \"" + key + "\"[" + std::to_string(i) + "] is not a finite number");
    v.push_back(a[i].get<double>());
    if (i % stride == 0 && i >= stride && v[i] < v[i - stride])
      throw InputError(source + ": \"" + key + "\"[" + std::to_string(i) + "]: x values must not decrease");
  }
  return v;
}

// Piecewise-linear interpolation of component `c` of the tuples at x (clamped outside), in
// the first piece whose end is at or after x. Found by binary search: a scan per point made
// loading a preset quadratic in its points (39 s for 200,001).
double interpolate(const std::vector<double>& t, std::size_t stride, std::size_t c, double x) {
  const std::size_t n = t.size() / stride;
  if (x <= t[0]) return t[c];
  std::size_t k = 1;
  for (std::size_t len = n - 1; len > 0;) {
    const std::size_t half = len / 2;
    if (t[(k + half) * stride] < x) {
      k += half + 1;
      len -= half + 1;
    } else {
      len = half;
    }
  }
  if (k == n) return t[(n - 1) * stride + c];
  const double x0 = t[(k - 1) * stride], x1 = t[k * stride];
  const double w = x1 > x0 ? (x - x0) / (x1 - x0) : 1;
  return t[(k - 1) * stride + c] * (1 - w) + t[k * stride + c] * w;
}

}  // namespace

TransferFunction parseParaViewPreset(const std::string& text, const std::string& source, double unitDistance) {
  if (!(unitDistance > 0) || !std::isfinite(unitDistance))
    throw InputError("--tf-unit-distance: must be a positive number, got " + std::to_string(unitDistance));
  const json root = json::parse(text, nullptr, false);
  if (root.is_discarded()) throw inputError(source, 0, "not valid JSON");
  const json* preset = &root;
  if (root.is_array()) {
    if (root.empty()) throw InputError(source + ": an empty array of presets");
    preset = &root[0];
  }
  if (!preset->is_object()) throw InputError(source + ": expected a ParaView preset object (or an array of them)");
  const std::vector<double> rgb = tuples(*preset, "RGBPoints", 4, source);
  const std::vector<double> opacity = tuples(*preset, "Points", 4, source);
  for (std::size_t i = 0; i < opacity.size(); i += 4) {
    if (opacity[i + 1] < 0 || opacity[i + 1] > 1)
      throw InputError(source + ": \"Points\"[" + std::to_string(i + 1) + "]: opacity must be in [0, 1]");
    if (opacity[i + 2] != 0.5 || opacity[i + 3] != 0)
      throw InputError(source + ": \"Points\"[" + std::to_string(i + 2) +
                       "]: only linear opacity pieces (midpoint 0.5, sharpness 0) are supported");
  }
  for (std::size_t i = 0; i < rgb.size(); i += 4)
    for (int c = 1; c <= 3; ++c)
      if (rgb[i + c] < 0 || rgb[i + c] > 1)
        throw InputError(source + ": \"RGBPoints\"[" + std::to_string(i + c) + "]: colour must be in [0, 1]");

  std::vector<double> xs;
  for (std::size_t i = 0; i < rgb.size(); i += 4) xs.push_back(rgb[i]);
  for (std::size_t i = 0; i < opacity.size(); i += 4) xs.push_back(opacity[i]);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<TfPoint> points;
  for (double x : xs) {
    const double a = std::min(interpolate(opacity, 4, 1, x), 1 - 1e-6);
    points.push_back({x, interpolate(rgb, 4, 1, x), interpolate(rgb, 4, 2, x), interpolate(rgb, 4, 3, x),
                      -std::log1p(-a) / unitDistance});
  }
  return TransferFunction(std::move(points), source);
}

TransferFunction loadParaViewPreset(const std::string& path, double unitDistance) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw inputError(path, 0, "cannot open transfer function file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parseParaViewPreset(ss.str(), path, unitDistance);
}

}  // namespace umvr
