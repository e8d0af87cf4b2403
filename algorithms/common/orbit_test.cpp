// orbit(): the camera turns as VTK's vtkCamera::Azimuth / Elevation turn it.
#include <gtest/gtest.h>

#include "error.h"
#include "orbit.h"

namespace umvr {
namespace {

void expectNear(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}

TEST(Orbit, AzimuthTurnsAboutUpAsVtkDoes) {
  // Camera at +z looking down -z; Azimuth(90) moves it to +x, looking down -x.
  Vec3 dir{0, 0, -1}, up{0, 1, 0};
  orbit(dir, up, 90, 0);
  expectNear(dir, {-1, 0, 0});
  expectNear(up, {0, 1, 0});
  dir = {0, 0, -1};
  orbit(dir, up, -30, 0);
  expectNear(dir, {0.5, 0, -std::sqrt(3.0) / 2});
}

TEST(Orbit, ElevationTurnsAboutRightAndTiltsUp) {
  // Elevation(90) moves the camera to +y, looking down; up then points away from where it was.
  Vec3 dir{0, 0, -1}, up{0, 1, 0};
  orbit(dir, up, 0, 90);
  expectNear(dir, {0, -1, 0});
  expectNear(up, {0, 0, -1});
  dir = {0, 0, -1};
  up = {0, 1, 0};
  orbit(dir, up, 0, 30);
  expectNear(dir, {0, -0.5, -std::sqrt(3.0) / 2});
  expectNear(up, {0, std::sqrt(3.0) / 2, -0.5});
}

TEST(Orbit, AzimuthThenElevationKeepsAFrame) {
  Vec3 dir{1, 2, -3}, up{0, 1, 0};
  const double dirLength = length(dir);
  orbit(dir, up, 40, -25);
  EXPECT_NEAR(length(dir), dirLength, 1e-12);
  EXPECT_NEAR(length(up), 1, 1e-12);
  EXPECT_NEAR(dot(dir, up), 0, 1e-12);
  // Azimuth alone keeps the angle to the up axis.
  Vec3 d2{1, 2, -3}, u2{0, 1, 0};
  orbit(d2, u2, 123, 0);
  EXPECT_NEAR(d2.y, 2, 1e-12);
}

TEST(Orbit, RefusesAViewAlongUp) {
  Vec3 dir{0, 1, 0}, up{0, 1, 0};
  EXPECT_THROW(orbit(dir, up, 10, 0), InputError);
  orbit(dir, up, 0, 0);  // no turn, nothing to check here (validateView says it)
}

}  // namespace
}  // namespace umvr
