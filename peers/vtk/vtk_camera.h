// Our orthographic View as a VTK parallel-projection camera. VTK's unstructured-grid mappers place pixel X of a
// W-pixel viewport at image coordinate X, where NDC -1..1 spans 0..W (Bunyk's
// TransformPoints, ZSweep's ProjectAndSortVertices); ours is at X + 0.5 with row 0 at the
// top. So the parallel scale is half our image height in world units and the focal point is
// our centre moved half a pixel right and up; VTK's row Y is our row H - 1 - Y.
#pragma once
#include "common/vec.h"
#include "common/view.h"

class vtkCamera;

namespace umvr {

struct VtkCameraSetup {
  Vec3 focalPoint, position, viewUp;
  double parallelScale = 1;  // half the viewport height in world units
};

// `bounds` only places the camera outside the mesh (the projection is orthographic).
VtkCameraSetup vtkCameraFor(const View& view, const Bounds& bounds);
void applyCamera(const VtkCameraSetup& setup, vtkCamera& camera);

}  // namespace umvr
