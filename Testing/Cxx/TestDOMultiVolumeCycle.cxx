// A multi-volume whose members, components and transfer-function modes
// change from frame to frame must not leak OpenGL objects or raise OpenGL
// errors: one warm-up cycle through every configuration (1 to 4 members;
// 1, 2 dependent, 4 independent components; a 2D function; bricks on the
// first volume), then three more cycles. The live textures, framebuffers and
// buffers after the last cycle may not exceed those after the warm-up (Mesa
// never reuses names, so a leak shows as a growing count). Then a second
// mapper takes over for one cycle and is deleted while the window lives,
// with no ReleaseGraphicsResources first: its objects must all go.
#include "dovrTestScene.h"
#include "vtkDirectionalOcclusionMultiVolume.h"

#include "vtkTransform.h"

#include <sstream>

int TestDOMultiVolumeCycle(int, char*[])
{
  int failures = 0;
  auto ball = dovrTest::MakeBall(24);
  auto pair = dovrTest::Interleave({ ball, ball }, VTK_FLOAT);
  auto four = dovrTest::Interleave({ ball, ball, ball, ball }, VTK_FLOAT);
  vtkImageData* images[4] = { ball, pair, four, ball };
  auto big = dovrTest::MakeBall(72); // 1.4 MiB of floats: bricks at a 1 MiB limit

  vtkNew<vtkImageData> function2D;
  function2D->SetDimensions(8, 4, 1);
  function2D->AllocateScalars(VTK_FLOAT, 4);
  function2D->GetPointData()->GetScalars()->Fill(0.3);

  dovrTest::Scene scene(ball, 96, 96);
  dovrTest::ErrorCatcher catcher(scene.Mapper);
  scene.Renderer->RemoveVolume(scene.Volume);
  std::vector<vtkSmartPointer<vtkVolume>> members;
  std::vector<vtkSmartPointer<vtkVolumeProperty>> properties;
  for (int v = 0; v < 4; ++v)
  {
    auto property = vtkSmartPointer<vtkVolumeProperty>::New();
    dovrTest::ApplyWhite(property, 1.0, 0.3);
    properties.push_back(property);
    auto member = vtkSmartPointer<vtkVolume>::New();
    member->SetProperty(property);
    vtkNew<vtkTransform> place;
    place->Translate(0.2 * v, -0.1 * v, 0.05 * v);
    place->RotateY(20.0 * v);
    member->SetUserMatrix(place->GetMatrix());
    members.push_back(member);
  }
  vtkNew<vtkDirectionalOcclusionMultiVolume> multi;
  multi->SetMapper(scene.Mapper);
  scene.Renderer->AddVolume(multi);
  scene.Renderer->ResetCamera();

  // One configuration per step: how many members, what the first holds.
  vtkDirectionalOcclusionVolumeMapper* mapper = scene.Mapper;
  auto configure = [&](int step)
  {
    const int count = 1 + step % 4;
    for (int v = 0; v < 4; ++v)
    {
      multi->SetVolume(v < count ? members[v].Get() : nullptr, v);
      const bool bricked = v == 0 && step % 7 == 3;
      if (v < count)
      {
        mapper->SetInputDataObject(v, bricked ? big.Get() : images[(v + step) % 4]);
      }
      else
      {
        mapper->SetInputConnection(v, nullptr);
      }
      vtkVolumeProperty* p = properties[v];
      const bool twoD = !bricked && (step + v) % 5 == 0 && images[(v + step) % 4] == ball;
      p->SetTransferFunction2D(function2D);
      p->SetTransferFunctionMode(twoD ? vtkVolumeProperty::TF_2D : vtkVolumeProperty::TF_1D);
      p->SetIndependentComponents(images[(v + step) % 4] != pair);
      p->SetShade(step % 3 == 0);
    }
    // Bricks for the first volume now and then (the others stay whole).
    mapper->SetBrickMemoryLimit(step % 7 == 3 ? 1 : 512);

    mapper->SetOcclusionMode(step % 2);
    scene.Renderer->ResetCameraClippingRange();
  };

  const int steps = 20;
  int glErrors = 0;
  dovrTest::CountGLErrors(scene.Window);
  for (int step = 0; step < steps; ++step)
  {
    configure(step);
    scene.Window->Render();
    glErrors += dovrTest::CountGLErrors(scene.Window);
  }
  const dovrTest::LiveObjects warm = dovrTest::CountLiveObjects(scene.Window);
  int drawn = 0;
  int mostBricks = 0;
  for (int cycle = 0; cycle < 3; ++cycle)
  {
    for (int step = 0; step < steps; ++step)
    {
      configure(step);
      scene.Window->Render();
      glErrors += dovrTest::CountGLErrors(scene.Window);
      drawn += scene.Mapper->GetLastRenderStatistics().NumberOfSlices > 0 ? 1 : 0;
      mostBricks = std::max(mostBricks, scene.Mapper->GetLastRenderStatistics().Bricks);
    }
  }
  const dovrTest::LiveObjects end = dovrTest::CountLiveObjects(scene.Window);
  std::ostringstream detail;
  detail << "textures " << warm.Textures << " -> " << end.Textures << ", framebuffers "
         << warm.Framebuffers << " -> " << end.Framebuffers << ", buffers " << warm.Buffers
         << " -> " << end.Buffers << ", programs " << warm.Programs << " -> " << end.Programs;
  dovrTest::Check(failures, "no OpenGL objects leak over changing multi-volumes",
    end.Textures <= warm.Textures && end.Framebuffers <= warm.Framebuffers &&
      end.Buffers <= warm.Buffers && end.Programs <= warm.Programs,
    detail.str());

  // A second mapper for one cycle, then deleted with the window alive.
  int spareErrors = 0;
  {
    vtkNew<vtkDirectionalOcclusionVolumeMapper> spare;
    dovrTest::ErrorCatcher spareCatcher(spare);
    mapper = spare;
    multi->SetMapper(spare);
    for (int step = 0; step < steps; ++step)
    {
      configure(step);
      scene.Window->Render();
      glErrors += dovrTest::CountGLErrors(scene.Window);
      drawn += spare->GetLastRenderStatistics().NumberOfSlices > 0 ? 1 : 0;
    }
    spareErrors = spareCatcher.Count;
    mapper = scene.Mapper;
    multi->SetMapper(scene.Mapper);
  }
  const dovrTest::LiveObjects after = dovrTest::CountLiveObjects(scene.Window);
  std::ostringstream freed;
  freed << "textures " << end.Textures << " -> " << after.Textures << ", framebuffers "
        << end.Framebuffers << " -> " << after.Framebuffers << ", buffers " << end.Buffers << " -> "
        << after.Buffers << ", programs " << end.Programs << " -> " << after.Programs;
  dovrTest::Check(failures, "a deleted mapper leaves no OpenGL objects behind",
    after.Textures <= end.Textures && after.Framebuffers <= end.Framebuffers &&
      after.Buffers <= end.Buffers && after.Programs <= end.Programs,
    freed.str());
  dovrTest::Check(failures, "no OpenGL or VTK error",
    glErrors == 0 && catcher.Count == 0 && spareErrors == 0,
    std::to_string(glErrors) + " OpenGL error(s), " + std::to_string(catcher.Count) +
      " VTK error(s) " + catcher.Last);
  dovrTest::Check(failures, "every frame drew, the large first volume in bricks",
    drawn == 4 * steps && mostBricks > 1,
    std::to_string(drawn) + " of " + std::to_string(4 * steps) + ", most bricks " +
      std::to_string(mostBricks));
  scene.Renderer->RemoveVolume(multi);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
