// The VTK contracts a pipeline relies on:
// - TimeToDraw holds the last render's seconds (vtkVolume adds it to its
//   EstimatedRenderTime, which VTK's and ParaView's level of detail read),
//   also after a render that draws nothing;
// - a mapper deleted while its window is alive frees every OpenGL object it
//   made, without anyone calling ReleaseGraphicsResources first;
// - the statistics count programs compiled per frame: none for a frame like
//   the previous one, and never more cached than the cache holds.
#include "dovrTestScene.h"

#include "vtkCamera.h"
#include "vtkPlane.h"

#include <memory>

namespace
{
// A volume with every kind of object: occlusion buffers, shading, a
// clipping plane, the open-ray query (groups of 16 slices), prefiltered
// extinction (coarse occlusion).
struct Prop
{
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkDirectionalOcclusionVolumeMapper> Mapper;
  vtkNew<vtkPlane> Plane;

  Prop(vtkImageData* image)
  {
    dovrTest::ApplyWhite(this->Property, 1.0, 0.9);
    this->Property->ShadeOn();
    this->Mapper->SetInputData(image);
    this->Mapper->SetSlicesPerPass(16);
    this->Plane->SetOrigin(0.0, 0.0, 0.0);
    this->Plane->SetNormal(0.3, 1.0, 0.0);
    this->Mapper->AddClippingPlane(this->Plane);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
  }
};
}

int TestDOContracts(int, char*[])
{
  int failures = 0;
  auto ball = dovrTest::MakeBall(48);
  vtkRenderWindow* window = dovrTest::SharedWindow();
  window->SetSize(160, 160);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  // The window's own objects (its quad buffer, VTK's programs) come first.
  {
    Prop warmUp(ball);
    renderer->AddVolume(warmUp.Volume);
    renderer->ResetCamera();
    window->Render();
    renderer->RemoveVolume(warmUp.Volume);
  }
  window->Render();
  const dovrTest::LiveObjects before = dovrTest::CountLiveObjects(window);

  auto prop = std::make_unique<Prop>(ball);
  auto catcher = std::make_unique<dovrTest::ErrorCatcher>(prop->Mapper);
  renderer->AddVolume(prop->Volume);
  renderer->ResetCamera();
  window->Render();
  vtkDirectionalOcclusionVolumeMapper* mapper = prop->Mapper;
  const vtkDORenderStatistics first = mapper->GetLastRenderStatistics();
  dovrTest::Check(failures, "the volume was drawn", first.NumberOfSlices > 16,
    std::to_string(first.NumberOfSlices) + " slices");

  // TimeToDraw.
  dovrTest::Check(failures, "TimeToDraw is the render's time",
    mapper->GetTimeToDraw() > 0.0 && mapper->GetTimeToDraw() == first.Seconds,
    std::to_string(mapper->GetTimeToDraw()) + " s, statistics " + std::to_string(first.Seconds));
  dovrTest::Check(failures, "the volume's estimated render time includes it",
    prop->Volume->GetEstimatedRenderTime() >= mapper->GetTimeToDraw(),
    std::to_string(prop->Volume->GetEstimatedRenderTime()) + " s");

  // Programs compiled per frame.
  dovrTest::Check(failures, "the first frame compiles its programs",
    first.ProgramsCompiled >= 2 && first.CachedPrograms >= 2,
    std::to_string(first.ProgramsCompiled) + " compiled, " + std::to_string(first.CachedPrograms) +
      " cached");
  window->Render();
  const vtkDORenderStatistics same = mapper->GetLastRenderStatistics();
  dovrTest::Check(failures, "the same frame again compiles nothing", same.ProgramsCompiled == 0,
    std::to_string(same.ProgramsCompiled) + " compiled");
  renderer->GetActiveCamera()->Azimuth(40.0);
  window->Render();
  dovrTest::Check(failures, "a new view compiles nothing",
    mapper->GetLastRenderStatistics().ProgramsCompiled == 0,
    std::to_string(mapper->GetLastRenderStatistics().ProgramsCompiled) + " compiled");
  prop->Property->ShadeOff();
  window->Render();
  dovrTest::Check(failures, "shading off compiles its variant",
    mapper->GetLastRenderStatistics().ProgramsCompiled >= 1,
    std::to_string(mapper->GetLastRenderStatistics().ProgramsCompiled) + " compiled");
  prop->Property->ShadeOn();
  window->Render();
  dovrTest::Check(failures, "shading on again is cached",
    mapper->GetLastRenderStatistics().ProgramsCompiled == 0,
    std::to_string(mapper->GetLastRenderStatistics().ProgramsCompiled) + " compiled");

  // A render that draws nothing (all transparent) still sets TimeToDraw.
  dovrTest::ApplyWhite(prop->Property, 1.0, 0.0);
  window->Render();
  dovrTest::Check(failures, "TimeToDraw after a render that draws nothing",
    mapper->GetTimeToDraw() > 0.0 &&
      mapper->GetTimeToDraw() == mapper->GetLastRenderStatistics().Seconds &&
      mapper->GetLastRenderStatistics().NumberOfSlices == 0,
    std::to_string(mapper->GetTimeToDraw()) + " s, " +
      std::to_string(mapper->GetLastRenderStatistics().NumberOfSlices) + " slices");
  dovrTest::ApplyWhite(prop->Property, 1.0, 0.9);
  window->Render();

  const dovrTest::LiveObjects during = dovrTest::CountLiveObjects(window);
  dovrTest::Check(failures, "the mapper holds OpenGL objects while alive",
    during.Textures > before.Textures && during.Framebuffers > before.Framebuffers &&
      during.Programs > before.Programs && during.Queries > before.Queries,
    during.Text());

  const int errors = catcher->Count;
  catcher.reset();

  // Deleted with its window alive, and nobody released it first (removing
  // the volume from the renderer would: the volume lets go of it instead).
  vtkSmartPointer<vtkVolume> volume = prop->Volume.GetPointer();
  volume->SetMapper(nullptr);
  prop.reset();
  const dovrTest::LiveObjects after = dovrTest::CountLiveObjects(window);
  renderer->RemoveVolume(volume);
  dovrTest::Check(failures, "deleting the mapper frees its OpenGL objects", after == before,
    "before " + before.Text() + "; after " + after.Text());

  dovrTest::Check(failures, "no other OpenGL or VTK error",
    dovrTest::CountGLErrors(window) == 0 && errors == 0,
    std::to_string(errors) + " other VTK error(s)");
  window->RemoveRenderer(renderer);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
