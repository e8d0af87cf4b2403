// Piecewise-linear transfer function in data units (ARCHITECTURE.md §2): control points
// (s, r, g, b, tau) sorted by s, clamped outside their range. Colour is emitted, straight
// (not premultiplied); tau is extinction per world unit.
#pragma once
#include <string>
#include <vector>

namespace umvr {

struct TfPoint {
  double s, r, g, b, tau;
};

// The largest colour accepted: a composited channel never exceeds the largest colour, so
// this keeps every sum finite in double and in the float image (larger colours overflowed
// to infinity, and infinity times a transparency of 0 to NaN).
inline constexpr double kMaxColour = 1e30;

struct TfSample {
  double r, g, b, tau;
};

class TransferFunction {
 public:
  TransferFunction() = default;
  // Throws InputError (naming `source`) when empty, unsorted, negative or non-finite.
  TransferFunction(std::vector<TfPoint> points, const std::string& source = "transfer function");

  // Text file: one control point per line "s r g b tau", '#' starts a comment.
  static TransferFunction load(const std::string& path);
  static TransferFunction parse(const std::string& text, const std::string& source);
  // Built-in default over [sLo, sHi]: a cool-to-warm ramp whose extinction gives an optical
  // depth of about `opticalDepth` across a length `lengthScale` at the top of the range.
  static TransferFunction preset(const std::string& name, double sLo, double sHi, double lengthScale);
  static std::vector<std::string> presetNames();

  // Map the control points' scalar range linearly onto [sLo, sHi] (--tf-range).
  TransferFunction rescaled(double sLo, double sHi) const;

  TfSample operator()(double s) const;
  const std::vector<TfPoint>& points() const { return points_; }
  std::string toText() const;

 private:
  std::vector<TfPoint> points_;
};

}  // namespace umvr
