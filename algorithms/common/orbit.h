// Turning the view the way ParaView/VTK users do (ARCHITECTURE.md §2): --azimuth/--elevation.
#pragma once
#include "vec.h"

namespace umvr {

// Turn a view direction and up vector as VTK's vtkCamera::Azimuth(azimuthDeg) and then
// Elevation(elevationDeg) turn the camera around its focal point: azimuth about `up` (the
// camera moves to its right for positive angles), elevation about the camera's right axis (it
// moves up); `up` becomes the rotated, orthogonalised up (as ParaView's Elevation followed by
// OrthogonalizeViewUp for |elevation| < 90°, and defined beyond). Throws InputError when a
// turn is asked for and dir is zero or parallel to up.
void orbit(Vec3& dir, Vec3& up, double azimuthDeg, double elevationDeg);

}  // namespace umvr
