// Input VTK's GPU ray caster renders that the mapper once refused or drew
// wrongly, each compared with vtkOpenGLGPUVolumeRayCastMapper on the same
// scene (occlusion off, jittering off, the same sample distance):
// - cell scalars: drawn at the cells' centres; identical to the point image of
//   those centres, and close to VTK's (which also fills the half cell at each
//   face, the one difference);
// - ghost arrays (hidden cells and points, as VTK's own ghost-array test sets
//   them) and vtkUniformGrid::BlankCell: those voxels are not drawn, as in
//   VTK's picture, and a render without changes uploads nothing again;
// - a binary mask confines the volume as VTK's does; as a label map without
//   label functions it changes nothing;
// - IsRenderSupported says yes for the OpenGL window, and VTK's shadow knobs
//   are accepted and clamped.
#include "dovrTestScene.h"

#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkUniformGrid.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>

namespace
{
int failures = 0;

void Check(const char* what, bool ok, const std::string& detail)
{
  dovrTest::Check(failures, what, ok, detail);
}

using dovrTest::Number;
using dovrTest::RMSE;

// A smooth field at p in [-1, 1]^3.
double Field(double x, double y, double z)
{
  return 0.5 + 0.5 * std::sin(3.0 * x) * std::cos(2.0 * y) * std::cos(2.5 * z);
}

// n^3 points on [-1, 1]^3 (spacing h), their values from Field.
vtkSmartPointer<vtkImageData> PointImage(int n, double origin, double h)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetOrigin(origin, origin, origin);
  image->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> values;
  values->SetName("field");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        values->SetValue((static_cast<vtkIdType>(k) * n + j) * n + i,
          static_cast<float>(Field(origin + i * h, origin + j * h, origin + k * h)));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}
}

int TestDOCellAndGhostData(int, char*[])
{
  const int cells = 40;
  const double h = 2.0 / cells;
  // Cell scalars on a grid of cells + 1 points; the same values as point
  // scalars at the cells' centres.
  auto cellImage = vtkSmartPointer<vtkImageData>::New();
  cellImage->SetDimensions(cells + 1, cells + 1, cells + 1);
  cellImage->SetOrigin(-1.0, -1.0, -1.0);
  cellImage->SetSpacing(h, h, h);
  auto centres = PointImage(cells, -1.0 + 0.5 * h, h);
  vtkNew<vtkFloatArray> cellValues;
  cellValues->DeepCopy(centres->GetPointData()->GetScalars());
  cellImage->GetCellData()->SetScalars(cellValues);

  dovrTest::Scene scene(cellImage, 96, 96);
  vtkDirectionalOcclusionVolumeMapper* m = scene.Mapper;
  m->UseJitteringOff();
  m->DirectionalOcclusionOff();
  m->SetSampleDistance(h);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(1.0, 1.0, 0.8, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.4, 0.0);
  opacity->AddPoint(1.0, 0.6);
  scene.Property->SetColor(color);
  scene.Property->SetScalarOpacity(opacity);
  scene.Property->SetScalarOpacityUnitDistance(0.2);
  scene.Property->SetInterpolationTypeToLinear();
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.4, -1.0, 0.3);
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.Renderer->ResetCamera();

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> ray;
  ray->AutoAdjustSampleDistancesOff();
  ray->LockSampleDistanceToInputSpacingOff();
  ray->SetSampleDistance(static_cast<float>(h));
  ray->UseJitteringOff();
  auto renderRay = [&](vtkImageData* input)
  {
    ray->SetInputData(input);
    return scene.With(ray, [&] { return scene.RenderRGB(); });
  };

  {
    dovrTest::ErrorCatcher errors(m);
    const std::vector<float> fromCells = scene.RenderRGB();
    const int uploads = m->GetLastRenderStatistics().TotalVolumeUploads;
    scene.Window->Render();
    const int again = m->GetLastRenderStatistics().TotalVolumeUploads;
    m->SetInputData(centres);
    const std::vector<float> fromCentres = scene.RenderRGB();
    m->SetInputData(cellImage);
    const std::vector<float> vtk = renderRay(cellImage);
    Check("cell scalars", errors.Count == 0 && dovrTest::Mean(fromCells) > 0.05,
      std::to_string(errors.Count) + " errors, mean " + Number(dovrTest::Mean(fromCells)));
    Check("cell scalars at the cells' centres",
      dovrTest::MaxDifference(fromCells, fromCentres) < 1.0 / 255,
      "differ from the centres' point image by " +
        Number(dovrTest::MaxDifference(fromCells, fromCentres)));
    // Measured 0.0128 on llvmpipe.
    Check("cell scalars against VTK", RMSE(fromCells, vtk) < 0.02,
      "RMSE " + Number(RMSE(fromCells, vtk)) +
        " (bound 0.02: VTK also fills the half cell at "
        "each face)");
    Check("cell scalars uploaded once", again == uploads,
      std::to_string(uploads) + " uploads, then " + std::to_string(again));
  }

  // Ghost arrays: hidden cells through the whole depth in a middle band,
  // hidden points in a corner, as VTK's TestGPURayCastVolumeGhostArrays.
  {
    const int n = cells + 1;
    auto image = PointImage(n, -1.0, h);
    image->AllocatePointGhostArray();
    image->AllocateCellGhostArray();
    vtkUnsignedCharArray* pointGhosts = image->GetPointGhostArray();
    vtkUnsignedCharArray* cellGhosts = image->GetCellGhostArray();
    const int c = n - 1;
    for (int k = 0; k < c; ++k)
    {
      for (int j = c / 4; j < 3 * c / 4; ++j)
      {
        for (int i = c / 3; i < 2 * c / 3; ++i)
        {
          cellGhosts->SetValue(
            (static_cast<vtkIdType>(k) * c + j) * c + i, vtkDataSetAttributes::HIDDENCELL);
        }
        for (int i = 3 * n / 4; i < n && k < c / 2; ++i)
        {
          pointGhosts->SetValue(
            (static_cast<vtkIdType>(k) * n + j) * n + i, vtkDataSetAttributes::HIDDENPOINT);
        }
      }
    }
    dovrTest::ErrorCatcher errors(m);
    m->SetInputData(image);
    const std::vector<float> blanked = scene.RenderRGB();
    const int uploads = m->GetLastRenderStatistics().TotalVolumeUploads;
    scene.Window->Render();
    const int again = m->GetLastRenderStatistics().TotalVolumeUploads;
    const std::vector<float> vtk = renderRay(image);
    auto plain = PointImage(n, -1.0, h);
    m->SetInputData(plain);
    const std::vector<float> whole = scene.RenderRGB();
    Check("ghost arrays", errors.Count == 0 && RMSE(blanked, whole) > 0.02,
      std::to_string(errors.Count) + " errors; blanking changes the picture by RMSE " +
        Number(RMSE(blanked, whole)));
    // Measured 0.0064 (0.0516 without the blanking) on llvmpipe.
    Check("ghost arrays against VTK", RMSE(blanked, vtk) < 0.015,
      "RMSE " + Number(RMSE(blanked, vtk)) + " (without blanking it would be " +
        Number(RMSE(whole, vtk)) + ")");
    Check("ghost arrays uploaded once", again == uploads,
      std::to_string(uploads) + " uploads, then " + std::to_string(again));
  }

  // vtkUniformGrid blanking (its ghost arrays).
  {
    vtkNew<vtkUniformGrid> grid;
    grid->ShallowCopy(PointImage(cells + 1, -1.0, h));
    for (int k = 0; k < cells; ++k)
    {
      for (int j = 0; j < cells / 2; ++j)
      {
        for (int i = 0; i < cells; ++i)
        {
          grid->BlankCell((static_cast<vtkIdType>(k) * cells + j) * cells + i);
        }
      }
    }
    dovrTest::ErrorCatcher errors(m);
    m->SetInputData(grid);
    const std::vector<float> blanked = scene.RenderRGB();
    const std::vector<float> vtk = renderRay(grid);
    // Measured 0.0054 on llvmpipe.
    Check("vtkUniformGrid blanking against VTK", errors.Count == 0 && RMSE(blanked, vtk) < 0.015,
      std::to_string(errors.Count) + " errors, RMSE " + Number(RMSE(blanked, vtk)));
  }

  // A binary mask: a cylinder, as VTK's TestGPURayCastCompositeBinaryMask1.
  {
    const int n = cells + 1;
    auto image = PointImage(n, -1.0, h);
    vtkNew<vtkImageData> mask;
    mask->SetDimensions(n, n, n);
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* inside = static_cast<unsigned char*>(mask->GetScalarPointer());
    for (int k = 0; k < n; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const double x = i - 0.5 * (n - 1), y = j - 0.5 * (n - 1);
          inside[(static_cast<vtkIdType>(k) * n + j) * n + i] =
            std::sqrt(x * x + y * y) < 0.35 * n ? 255 : 0;
        }
      }
    }
    dovrTest::ErrorCatcher errors(m);
    m->SetInputData(image);
    const std::vector<float> whole = scene.RenderRGB();
    m->SetMaskInput(mask);
    m->SetMaskTypeToBinary();
    const std::vector<float> masked = scene.RenderRGB();
    ray->SetMaskInput(mask);
    ray->SetMaskTypeToBinary();
    const std::vector<float> vtk = renderRay(image);
    ray->SetMaskInput(nullptr);
    // Measured 0.0117 on llvmpipe (0.0946 without the mask).
    Check("binary mask against VTK",
      errors.Count == 0 && RMSE(masked, vtk) < 0.02 && RMSE(masked, whole) > 0.02,
      std::to_string(errors.Count) + " errors, RMSE " + Number(RMSE(masked, vtk)) +
        " (without the mask " + Number(RMSE(whole, vtk)) + ")");
    // As a label map the same mask names no label with a function: the main
    // functions everywhere (TestDOLabelMap tests labels).
    m->SetMaskTypeToLabelMap();
    const std::vector<float> labelled = scene.RenderRGB();
    Check("label map without label functions", errors.Count == 0 && RMSE(labelled, whole) < 1e-3,
      std::to_string(errors.Count) + " errors, RMSE " + Number(RMSE(labelled, whole)));
    m->SetMaskInput(nullptr);
  }

  Check("IsRenderSupported", m->IsRenderSupported(scene.Window, scene.Property) == 1,
    std::to_string(m->IsRenderSupported(scene.Window, scene.Property)));
  m->SetGlobalIlluminationReach(3.0f);
  m->SetVolumetricScatteringBlending(-1.0f);
  Check("shadow knobs clamped",
    m->GetGlobalIlluminationReach() == 1.0f && m->GetVolumetricScatteringBlending() == 0.0f,
    Number(m->GetGlobalIlluminationReach()) + ", " + Number(m->GetVolumetricScatteringBlending()));
  ray->ReleaseGraphicsResources(scene.Window);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
