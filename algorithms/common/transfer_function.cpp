#include "transfer_function.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "diagnostics.h"
#include "error.h"

namespace umvr {

TransferFunction::TransferFunction(std::vector<TfPoint> points, const std::string& source)
    : points_(std::move(points)) {
  if (points_.empty()) throw inputError(source, 0, "transfer function has no control points");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const TfPoint& p = points_[i];
    for (double x : {p.s, p.r, p.g, p.b, p.tau})
      if (!std::isfinite(x)) throw inputError(source, 0, "control point " + std::to_string(i) + " is not finite");
    if (p.r < 0 || p.g < 0 || p.b < 0 || p.tau < 0)
      throw inputError(source, 0, "control point " + std::to_string(i) + " has a negative colour or tau");
    if (p.r > kMaxColour || p.g > kMaxColour || p.b > kMaxColour)
      throw inputError(source, 0, "control point " + std::to_string(i) + " has a colour above 1e30");
    if (i > 0 && p.s < points_[i - 1].s)
      throw inputError(source, 0, "control points are not sorted by scalar (point " + std::to_string(i) + ")");
  }
}

namespace {

// One number as the mesh loaders read it (text_reader.h): a value below the smallest double
// (1e-400) is read as strtod rounds it, 0 or a denormal; one too large for a double becomes
// infinite and is refused by the finiteness check below.
bool parseNumber(const std::string& token, double& value) {
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return !token.empty() && end == token.c_str() + token.size();
}

}  // namespace

TransferFunction TransferFunction::parse(const std::string& text, const std::string& source) {
  std::istringstream in{std::string(withoutByteOrderMark(text))};
  std::string line;
  std::vector<TfPoint> pts;
  std::size_t lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    TfPoint p;
    std::string first;
    if (!(ls >> first)) continue;  // blank or comment line
    if (!parseNumber(first, p.s)) throw inputError(source, lineNo, "expected 's r g b tau', got '" + first + "'");
    for (double* x : {&p.r, &p.g, &p.b, &p.tau}) {
      std::string t;
      if (!(ls >> t) || !parseNumber(t, *x)) throw inputError(source, lineNo, "expected 5 numbers 's r g b tau'");
    }
    std::string extra;
    if (ls >> extra) throw inputError(source, lineNo, "unexpected '" + extra + "' after 5 numbers");
    for (double x : {p.s, p.r, p.g, p.b, p.tau})
      if (!std::isfinite(x)) throw inputError(source, lineNo, "value is not finite");
    if (p.r < 0 || p.g < 0 || p.b < 0 || p.tau < 0) throw inputError(source, lineNo, "negative colour or tau");
    if (p.r > kMaxColour || p.g > kMaxColour || p.b > kMaxColour)
      throw inputError(source, lineNo, "colour above 1e30 (the image would overflow to NaN)");
    if (!pts.empty() && p.s < pts.back().s)
      throw inputError(source, lineNo, "scalar " + std::to_string(p.s) + " is smaller than the previous point's");
    pts.push_back(p);
  }
  return TransferFunction(std::move(pts), source);
}

TransferFunction TransferFunction::load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw inputError(path, 0, "cannot open transfer function file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse(ss.str(), path);
}

std::vector<std::string> TransferFunction::presetNames() { return {"default", "cool-warm", "gray", "spike"}; }

TransferFunction TransferFunction::preset(const std::string& name, double sLo, double sHi, double lengthScale) {
  if (!(sHi > sLo)) sHi = sLo + 1;
  const double tauMax = 4.0 / (lengthScale > 0 ? lengthScale : 1.0);  // optical depth ~4 across the scene
  auto at = [&](double t) { return sLo + t * (sHi - sLo); };
  std::vector<TfPoint> p;
  if (name == "default" || name == "cool-warm") {
    p = {{at(0.0), 0.23, 0.30, 0.75, 0.04 * tauMax}, {at(0.25), 0.55, 0.69, 0.99, 0.15 * tauMax},
         {at(0.5), 0.87, 0.87, 0.87, 0.35 * tauMax}, {at(0.75), 0.96, 0.60, 0.48, 0.6 * tauMax},
         {at(1.0), 0.71, 0.02, 0.15, tauMax}};
  } else if (name == "gray") {
    p = {{at(0.0), 0, 0, 0, 0}, {at(1.0), 1, 1, 1, tauMax}};
  } else if (name == "spike") {
    p = {{at(0.0), 0.1, 0.1, 0.8, 0.02 * tauMax}, {at(0.45), 0.1, 0.1, 0.8, 0.02 * tauMax},
         {at(0.5), 1.0, 0.9, 0.2, 3 * tauMax},    {at(0.55), 0.1, 0.1, 0.8, 0.02 * tauMax},
         {at(1.0), 0.8, 0.1, 0.1, 0.3 * tauMax}};
  } else {
    throw InputError("--tf: unknown preset '" + name + "' (default, cool-warm, gray, spike, or a file)");
  }
  return TransferFunction(std::move(p), "preset " + name);
}

TransferFunction TransferFunction::rescaled(double sLo, double sHi) const {
  const double a = points_.front().s, b = points_.back().s;
  std::vector<TfPoint> p = points_;
  for (auto& q : p) q.s = (b > a) ? sLo + (q.s - a) / (b - a) * (sHi - sLo) : sLo;
  return TransferFunction(std::move(p), "rescaled transfer function");
}

TfSample TransferFunction::operator()(double s) const {
  const auto& P = points_;
  if (s <= P.front().s) return {P.front().r, P.front().g, P.front().b, P.front().tau};
  if (s >= P.back().s) return {P.back().r, P.back().g, P.back().b, P.back().tau};
  const auto it = std::upper_bound(P.begin(), P.end(), s, [](double x, const TfPoint& q) { return x < q.s; });
  const TfPoint& hi = *it;
  const TfPoint& lo = *(it - 1);
  const double t = (hi.s > lo.s) ? (s - lo.s) / (hi.s - lo.s) : 1.0;
  return {lo.r + t * (hi.r - lo.r), lo.g + t * (hi.g - lo.g), lo.b + t * (hi.b - lo.b),
          lo.tau + t * (hi.tau - lo.tau)};
}

std::string TransferFunction::toText() const {
  std::ostringstream o;
  o.precision(17);
  o << "# s r g b tau\n";
  for (const auto& p : points_) o << p.s << ' ' << p.r << ' ' << p.g << ' ' << p.b << ' ' << p.tau << '\n';
  return o.str();
}

}  // namespace umvr
