// Depth peeling with translucent geometry in the scene (ParaView's default):
//   - with UseDepthPeelingForVolumes on, VTK's dual depth peeling draws
//     volumes once per peel into its own targets through the GPU ray caster's
//     shader hooks. The mapper cannot take part: it must draw nothing, warn
//     once and leave no OpenGL error, so the frame is the translucent sphere
//     alone (before this check it drew block-shaped garbage);
//   - with UseDepthPeelingForVolumes off, the volume is drawn after the peeled
//     translucent geometry, without OpenGL errors.
#include "dovrTestScene.h"

#include "vtkActor.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"

int TestDODepthPeeling(int, char*[])
{
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  int failures = 0;
  dovrTest::Scene scene(head, 160, 160);
  dovrTest::ApplyCTSkin(scene.Property);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(40.0);
  sphere->SetCenter(head->GetCenter());
  vtkNew<vtkPolyDataMapper> polyMapper;
  polyMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(polyMapper);
  actor->GetProperty()->SetOpacity(0.4);
  scene.Renderer->AddActor(actor);
  scene.Renderer->SetUseDepthPeeling(1);
  scene.FrontView();

  // The sphere alone, peeled.
  scene.Volume->VisibilityOff();
  const std::vector<float> sphereOnly = scene.RenderRGB();
  scene.Volume->VisibilityOn();

  scene.Renderer->SetUseDepthPeelingForVolumes(true);
  dovrTest::CountGLErrors(scene.Window);
  int warnings = 0;
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  onWarning->SetClientData(&warnings);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, onWarning);
  const std::vector<float> peeled = scene.RenderRGB();
  scene.RenderRGB();
  int errors = dovrTest::CountGLErrors(scene.Window);
  double d = dovrTest::MaxDifference(peeled, sphereOnly);
  dovrTest::Check(failures, "volume peeling: nothing drawn, one warning, no OpenGL error",
    d < 1e-6 && warnings == 1 && errors == 0,
    "max difference to the sphere alone " + std::to_string(d) + ", " + std::to_string(warnings) +
      " warning(s), " + std::to_string(errors) + " OpenGL error(s)");

  scene.Renderer->SetUseDepthPeelingForVolumes(false);
  const std::vector<float> after = scene.RenderRGB();
  errors = dovrTest::CountGLErrors(scene.Window);
  d = dovrTest::MaxDifference(after, sphereOnly);
  dovrTest::Check(failures, "without volume peeling the volume is drawn",
    d > 0.1 && scene.Mapper->GetLastRenderStatistics().NumberOfSlices > 0 && errors == 0,
    "max difference to the sphere alone " + std::to_string(d) + ", " +
      std::to_string(scene.Mapper->GetLastRenderStatistics().NumberOfSlices) + " slices, " +
      std::to_string(errors) + " OpenGL error(s)");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
