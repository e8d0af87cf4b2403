#include "vtk_camera.h"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include "harness/scene.h"

namespace umvr {
namespace {

// VTK's own projection (the matrix both mappers use) puts its pixel X at our pixel centre
// i = X and its row Y (from the bottom) at our row H - 1 - Y, for an oblique, off-centre,
// non-square view.
TEST(VtkCamera, VtkSamplePointsAreOurPixelCentres) {
  const Mesh mesh = makeBuiltin("ushape-4-tet5");
  View view = fitView(mesh, normalize(Vec3{1, -2, -3}), Vec3{0.2, 1, 0}, 37, 23);
  view.center = view.center + Vec3{0.01, -0.02, 0.003};
  const VtkCameraSetup s = vtkCameraFor(view, mesh.bounds());
  vtkNew<vtkCamera> camera;
  applyCamera(s, *camera);
  const double aspect = double(view.imageWidth) / view.imageHeight;
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, 0, 1);
  const Camera ours(view);
  double worst = 0;
  for (int j = 0; j < view.imageHeight; j += 11) {
    for (int i = 0; i < view.imageWidth; i += 9) {
      const Vec3 p = ours.rayOrigin(i, j);
      double in[4] = {p.x, p.y, p.z, 1}, out[4];
      m->MultiplyPoint(in, out);
      const double x = (out[0] / out[3] + 1) / 2 * view.imageWidth;
      const double y = (out[1] / out[3] + 1) / 2 * view.imageHeight;
      worst = std::max({worst, std::abs(x - i), std::abs(y - (view.imageHeight - 1 - j))});
    }
  }
  EXPECT_LT(worst, 1e-9);
  // The camera is outside the mesh: every vertex lies in front of it.
  double dop[3];
  camera->GetDirectionOfProjection(dop);
  for (const Vec3& p : mesh.points) EXPECT_GT(dot(p - s.position, Vec3{dop[0], dop[1], dop[2]}), 0);
}

}  // namespace
}  // namespace umvr
