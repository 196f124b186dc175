// The mapper leaves OpenGL state as it found it. Drawn after the volume:
// an opaque 2D overlay square in the volume's own renderer (VTK draws overlays
// after volumes) and a second renderer with a translucent sphere in the right
// half of the window. Both must look the same, pixel for pixel, whether the
// volume was drawn or not; a leaked framebuffer binding or viewport would move
// or hide the square.
#include "dovrTestScene.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkCellArray.h"
#include "vtkCoordinate.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty.h"
#include "vtkProperty2D.h"
#include "vtkSphereSource.h"

int TestDOStateRestore(int, char*[])
{
  auto ball = dovrTest::MakeBall(32);
  dovrTest::Scene scene(ball, 160, 80);
  dovrTest::ApplyWhite(scene.Property, 1.0, 0.5);
  scene.Renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  scene.FrontView(1.0);

  vtkNew<vtkRenderer> right;
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  right->SetBackground(0.3, 0.2, 0.1);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(sphereMapper);
  actor->GetProperty()->SetColor(0.2, 0.8, 0.3);
  actor->GetProperty()->SetOpacity(0.6); // translucent: blending state matters
  right->AddActor(actor);
  right->ResetCamera();
  scene.Window->AddRenderer(right);

  // An opaque square over the middle of the volume, in normalised viewport units.
  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(0.4, 0.4, 0.0);
  corners->InsertNextPoint(0.6, 0.4, 0.0);
  corners->InsertNextPoint(0.6, 0.6, 0.0);
  corners->InsertNextPoint(0.4, 0.6, 0.0);
  vtkNew<vtkCellArray> quad;
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  quad->InsertNextCell(4, ids);
  vtkNew<vtkPolyData> square;
  square->SetPoints(corners);
  square->SetPolys(quad);
  vtkNew<vtkCoordinate> normalized;
  normalized->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> squareMapper;
  squareMapper->SetInputData(square);
  squareMapper->SetTransformCoordinate(normalized);
  vtkNew<vtkActor2D> overlay;
  overlay->SetMapper(squareMapper);
  overlay->GetProperty()->SetColor(1.0, 0.0, 1.0);
  scene.Renderer->AddActor2D(overlay);

  // The square (left half, pixels 34..45 of 80) and the whole right half.
  auto afterVolume = [&]()
  {
    const std::vector<float> rgb = scene.RenderRGB();
    std::vector<float> half;
    for (int y = 0; y < 80; ++y)
    {
      for (int x = 0; x < 160; ++x)
      {
        if (x < 80 && (x < 34 || x > 45 || y < 34 || y > 45))
        {
          continue;
        }
        for (int c = 0; c < 3; ++c)
        {
          half.push_back(rgb[3 * (y * 160 + x) + c]);
        }
      }
    }
    return half;
  };
  scene.Volume->VisibilityOff();
  const std::vector<float> alone = afterVolume();
  scene.Volume->VisibilityOn();
  const std::vector<float> after = afterVolume();
  const int slices = scene.Mapper->GetLastRenderStatistics().NumberOfSlices;
  // RenderToImage, with its read-backs, leaks nothing either.
  scene.Mapper->RenderToImageOn();
  scene.Mapper->ClampDepthToBackfaceOn();
  const std::vector<float> toImage = afterVolume();
  scene.Window->RemoveRenderer(right);
  if (slices == 0 || scene.Mapper->GetLastRenderStatistics().NumberOfSlices == 0)
  {
    return dovrTest::Fail("the volume was not drawn");
  }
  if (alone != after)
  {
    return dovrTest::Fail("what was drawn after the volume changed: GL state leaked");
  }
  if (alone != toImage)
  {
    return dovrTest::Fail("what was drawn after the volume changed with RenderToImage");
  }
  return EXIT_SUCCESS;
}
