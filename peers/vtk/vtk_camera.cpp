#include "vtk_camera.h"

#include <vtkCamera.h>

namespace umvr {

VtkCameraSetup vtkCameraFor(const View& view, const Bounds& bounds) {
  const Camera camera(view);
  const double pixelWorld = 1.0 / camera.pixelsPerUnit();
  VtkCameraSetup s;
  s.focalPoint = view.center + (camera.right() + camera.upPrime()) * (0.5 * pixelWorld);
  // Step back past the whole box so that no cell is behind the eye.
  const double back = bounds.diagonal() + length(bounds.center() - s.focalPoint) + 1.0;
  s.position = s.focalPoint - camera.dir() * back;
  s.viewUp = camera.upPrime();
  s.parallelScale = 0.5 * view.imageHeight * pixelWorld;
  return s;
}

void applyCamera(const VtkCameraSetup& s, vtkCamera& camera) {
  camera.ParallelProjectionOn();
  camera.SetFocalPoint(s.focalPoint.x, s.focalPoint.y, s.focalPoint.z);
  camera.SetPosition(s.position.x, s.position.y, s.position.z);
  camera.SetViewUp(s.viewUp.x, s.viewUp.y, s.viewUp.z);
  camera.SetParallelScale(s.parallelScale);
}

}  // namespace umvr
