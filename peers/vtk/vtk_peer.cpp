#include "vtk_peer.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkDoubleArray.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridBunykRayCastFunction.h>
#include <vtkUnstructuredGridLinearRayIntegrator.h>
#include <vtkUnstructuredGridVolumeRayCastMapper.h>
#include <vtkUnstructuredGridVolumeZSweepMapper.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include "common/error.h"
#include "vtk_camera.h"

namespace umvr {
namespace {

template <class T>
using Ptr = vtkSmartPointer<T>;

// The mappers keep their last image in protected members; these subclasses only read them.
class BunykImageMapper : public vtkUnstructuredGridVolumeRayCastMapper {
 public:
  static BunykImageMapper* New();
  vtkTypeMacro(BunykImageMapper, vtkUnstructuredGridVolumeRayCastMapper);
  const unsigned char* bytes() const { return Image; }
  int rowStride() const { return ImageMemorySize[0]; }
};
vtkStandardNewMacro(BunykImageMapper);

class ZSweepImageMapper : public vtkUnstructuredGridVolumeZSweepMapper {
 public:
  static ZSweepImageMapper* New();
  vtkTypeMacro(ZSweepImageMapper, vtkUnstructuredGridVolumeZSweepMapper);
  const float* floats() const { return RealRGBAImage; }
  int rowStride() const { return ImageMemorySize[0]; }
};
vtkStandardNewMacro(ZSweepImageMapper);

Ptr<vtkUnstructuredGrid> toVtkGrid(const Mesh& mesh) {
  auto points = Ptr<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(mesh.points.size()));
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(vtkIdType(i), mesh.points[i].x, mesh.points[i].y, mesh.points[i].z);
  auto scalars = Ptr<vtkDoubleArray>::New();
  scalars->SetName("scalar");
  scalars->SetNumberOfValues(vtkIdType(mesh.scalars.size()));
  for (std::size_t i = 0; i < mesh.scalars.size(); ++i) scalars->SetValue(vtkIdType(i), mesh.scalars[i]);
  auto cells = Ptr<vtkCellArray>::New();
  cells->AllocateExact(vtkIdType(mesh.cellCount()), vtkIdType(mesh.cells.size()));
  for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
    const std::uint32_t* v = mesh.cell(c);
    const vtkIdType ids[4] = {v[0], v[1], v[2], v[3]};
    cells->InsertNextCell(4, ids);
  }
  auto grid = Ptr<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_TETRA, cells);
  grid->GetPointData()->SetScalars(scalars);
  return grid;
}

// Same control points: colour in RGB space, tau as VTK's attenuation per unit distance
// (the linear integrator divides the opacity function by the unit distance, here 1).
Ptr<vtkVolumeProperty> toVtkProperty(const TransferFunction& tf) {
  auto color = Ptr<vtkColorTransferFunction>::New();
  color->SetColorSpaceToRGB();
  auto tau = Ptr<vtkPiecewiseFunction>::New();
  for (const TfPoint& p : tf.points()) {
    color->AddRGBPoint(p.s, p.r, p.g, p.b);
    tau->AddPoint(p.s, p.tau);
  }
  auto property = Ptr<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(tau);
  property->SetScalarOpacityUnitDistance(1.0);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

}  // namespace

std::optional<PeerKind> parsePeer(std::string_view name) {
  if (name == "vtk-bunyk") return PeerKind::Bunyk;
  if (name == "vtk-zsweep") return PeerKind::ZSweep;
  return std::nullopt;
}

const char* peerName(PeerKind kind) { return kind == PeerKind::Bunyk ? "vtk-bunyk" : "vtk-zsweep"; }

const char* peerDisplayName(PeerKind kind) { return kind == PeerKind::Bunyk ? "VTK Bunyk" : "VTK ZSweep"; }

const char* peerSummary(PeerKind kind) {
  return kind == PeerKind::Bunyk
             ? "VTK 9.1 vtkUnstructuredGridVolumeRayCastMapper + vtkUnstructuredGridBunykRayCastFunction, linear integrator"
             : "VTK 9.1 vtkUnstructuredGridVolumeZSweepMapper, linear integrator";
}

struct VtkPeer::Pipeline {
  Ptr<vtkUnstructuredGrid> grid;
  Ptr<BunykImageMapper> bunyk;
  Ptr<ZSweepImageMapper> zsweep;
  Ptr<vtkVolume> volume;
  Ptr<vtkRenderer> renderer;
  Ptr<vtkRenderWindow> window;
  int width = 0, height = 0;
};

VtkPeer::VtkPeer(PeerKind kind, const Mesh& mesh, const View& view, const TransferFunction& tf)
    : kind_(kind), p_(std::make_unique<Pipeline>()) {
  if (mesh.cellType != CellType::Tet)
    throw InputError(std::string("--algorithm ") + peerName(kind) + ": VTK's mapper renders tetrahedral meshes only");
  p_->width = view.imageWidth;
  p_->height = view.imageHeight;
  p_->grid = toVtkGrid(mesh);
  auto integrator = Ptr<vtkUnstructuredGridLinearRayIntegrator>::New();
  vtkAbstractVolumeMapper* mapper = nullptr;
  if (kind == PeerKind::Bunyk) {
    p_->bunyk = Ptr<BunykImageMapper>::New();
    p_->bunyk->SetRayCastFunction(Ptr<vtkUnstructuredGridBunykRayCastFunction>::New());
    p_->bunyk->SetRayIntegrator(integrator);
    p_->bunyk->SetNumberOfThreads(1);
    p_->bunyk->AutoAdjustSampleDistancesOff();
    p_->bunyk->SetImageSampleDistance(1.0f);
    p_->bunyk->SetInputData(p_->grid);
    mapper = p_->bunyk;
  } else {
    p_->zsweep = Ptr<ZSweepImageMapper>::New();
    p_->zsweep->SetRayIntegrator(integrator);
    p_->zsweep->AutoAdjustSampleDistancesOff();
    p_->zsweep->SetImageSampleDistance(1.0f);
    p_->zsweep->SetInputData(p_->grid);
    mapper = p_->zsweep;
  }
  p_->volume = Ptr<vtkVolume>::New();
  p_->volume->SetMapper(mapper);
  p_->volume->SetProperty(toVtkProperty(tf));

  p_->renderer = Ptr<vtkRenderer>::New();
  p_->renderer->SetBackground(0, 0, 0);
  p_->renderer->AddVolume(p_->volume);
  const VtkCameraSetup s = vtkCameraFor(view, mesh.bounds());
  applyCamera(s, *p_->renderer->GetActiveCamera());
  p_->renderer->ResetCameraClippingRange();

  p_->window = Ptr<vtkRenderWindow>::New();
  p_->window->SetOffScreenRendering(1);
  p_->window->SetMultiSamples(0);
  p_->window->SetSize(view.imageWidth, view.imageHeight);
  p_->window->AddRenderer(p_->renderer);
}

VtkPeer::~VtkPeer() = default;

void VtkPeer::renderFrame() { p_->window->Render(); }

double VtkPeer::mapperSeconds() const {
  return kind_ == PeerKind::Bunyk ? p_->bunyk->GetTimeToDraw() : p_->zsweep->GetTimeToDraw();
}

Image VtkPeer::image() const {
  Image out(p_->width, p_->height);
  const int w = p_->width, h = p_->height;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* dst = out.pixel(x, h - 1 - y);
      if (kind_ == PeerKind::Bunyk) {
        const unsigned char* src = p_->bunyk->bytes() + 4 * (std::size_t(y) * std::size_t(p_->bunyk->rowStride()) + std::size_t(x));
        for (int k = 0; k < 4; ++k) dst[k] = float(src[k]) / 255.0f;
      } else {
        const float* src = p_->zsweep->floats() + 4 * (std::size_t(y) * std::size_t(p_->zsweep->rowStride()) + std::size_t(x));
        for (int k = 0; k < 4; ++k) dst[k] = src[k];
      }
    }
  }
  return out;
}

}  // namespace umvr
