// VTK 9.1's unstructured-grid volume mappers as peers of our renderers (issue 14): the
// Bunyk ray caster (vtkUnstructuredGridVolumeRayCastMapper with
// vtkUnstructuredGridBunykRayCastFunction) and the ZSweep mapper, both with VTK's linear ray
// integrator, on our mesh, view and transfer function. They need an X display (xvfb-run).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "common/image.h"
#include "common/mesh.h"
#include "common/transfer_function.h"
#include "common/view.h"

namespace umvr {

enum class PeerKind { Bunyk, ZSweep };

// "vtk-bunyk" / "vtk-zsweep"; nullopt for anything else.
std::optional<PeerKind> parsePeer(std::string_view name);
const char* peerName(PeerKind kind);
const char* peerDisplayName(PeerKind kind);  // "VTK Bunyk"
const char* peerSummary(PeerKind kind);

// One VTK pipeline (grid, property, mapper, renderer, off-screen window) kept across frames,
// as a VTK application would keep it: the mappers build their face lists on the first frame.
class VtkPeer {
 public:
  // Throws InputError for a hexahedral mesh (both mappers take tetrahedra only).
  VtkPeer(PeerKind kind, const Mesh& mesh, const View& view, const TransferFunction& tf);
  ~VtkPeer();
  VtkPeer(const VtkPeer&) = delete;
  VtkPeer& operator=(const VtkPeer&) = delete;

  // Render one frame (vtkRenderWindow::Render: the mapper's traversal and its texture draw).
  void renderFrame();
  // The mapper's own seconds for the last frame (vtkVolumeMapper TimeToDraw).
  double mapperSeconds() const;
  // The last frame in our layout: float premultiplied RGBA, row 0 at the top. Bunyk's
  // mapper keeps only its 8-bit image; ZSweep's float compositing buffer is read.
  Image image() const;

 private:
  struct Pipeline;
  PeerKind kind_;
  std::unique_ptr<Pipeline> p_;
};

}  // namespace umvr
