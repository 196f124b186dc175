// The interactive viewer of dovr-render --interactive (Examples/dovrViewer.h),
// driven by replayed events instead of a person: key presses through
// vtkInteractorEventRecorder and Viewer::HandleKey, a clipping-plane widget
// dragged with the middle mouse button. After each step the window is
// rendered and read back: a step that should change the picture must change
// it by a clear margin, one that should not (the help key, a widget added and
// removed again) must leave it identical, and the mapper's state must follow
// (cone angle, clipping planes, preset, sample distance, update rates).
#include "dovrTestScene.h"

#include "dovrPresets.h"
#include "dovrViewer.h"

#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyle.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderWindowInteractor.h"

#include <chrono>
#include <sstream>

namespace
{
double MeanDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  if (a.size() != b.size() || a.empty())
  {
    return 1e9;
  }
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += std::abs(a[i] - b[i]);
  }
  return sum / a.size();
}

std::string Describe(const std::vector<float>& before, const std::vector<float>& after)
{
  std::ostringstream s;
  s << "mean |difference| " << MeanDifference(before, after) << ", max "
    << dovrTest::MaxDifference(before, after);
  return s.str();
}

// A clear change: the mean over all pixels and channels, and the largest one.
bool Changed(const std::vector<float>& before, const std::vector<float>& after)
{
  return MeanDifference(before, after) > 0.002 && dovrTest::MaxDifference(before, after) > 0.05;
}

int NumberOfClippingPlanes(vtkVolumeMapper* mapper)
{
  vtkPlaneCollection* planes = mapper->GetClippingPlanes();
  return planes ? planes->GetNumberOfItems() : 0;
}

// Plays `events` ("# StreamVersion 1" lines) into the interactor.
void Replay(vtkRenderWindowInteractor* interactor, const std::string& events)
{
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(interactor);
  recorder->ReadFromInputStringOn();
  recorder->SetInputString(("# StreamVersion 1\n" + events).c_str());
  recorder->Play();
  recorder->Off();
}

// Window's DesiredUpdateRate seen while the widget moves.
struct RateWatcher
{
  vtkRenderWindow* Window = nullptr;
  vtkDirectionalOcclusionVolumeMapper* Mapper = nullptr;
  double Rate = -1.0;
  double LOD = 0.0; // largest level-of-detail factor of a frame during the drag
  static void OnInteraction(vtkObject*, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<RateWatcher*>(clientData);
    self->Rate = self->Window->GetDesiredUpdateRate();
    self->LOD = std::max(self->LOD, self->Mapper->GetLastRenderStatistics().LODFactor);
  }
};
} // namespace

int TestDOViewerInteraction(int, char*[])
{
  const auto started = std::chrono::steady_clock::now();
  int failures = 0;
  using dovrTest::Check;
  auto head = dovrTest::LoadCTHead();
  if (!head)
  {
    return EXIT_FAILURE;
  }
  dovrTest::Scene scene(head, 160, 160);
  vtkDirectionalOcclusionVolumeMapper* mapper = scene.Mapper;
  double range[2];
  head->GetScalarRange(range);
  const double* s = head->GetSpacing();
  const double spacing = std::min({ s[0], s[1], s[2] });
  dovr::ApplyTransferFunction(dovr::MakePreset("ct-skin", range), spacing, scene.Property);
  // Oblique view: a middle-button drag pushes a plane along its normal by the
  // mouse motion projected on it, which is nothing when the normal looks at
  // the camera.
  scene.FrontView(1.2);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->Azimuth(40.0);
  camera->Elevation(20.0);
  camera->OrthogonalizeViewUp();
  scene.Renderer->ResetCameraClippingRange();

  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(scene.Window);
  interactor->Initialize();
  dovr::Viewer viewer(scene.Renderer, scene.Volume, mapper, mapper, range, spacing, "ct-skin");
  viewer.SetUp(interactor);
  // The frame time in the overlay changes every frame: pictures are compared
  // without the text, which is checked on its own at the end.
  viewer.SetTextVisibility(false);

  Check(failures, "interaction style",
    interactor->GetInteractorStyle() == viewer.GetInteractorStyle(),
    interactor->GetInteractorStyle() ? interactor->GetInteractorStyle()->GetClassName() : "none");
  Check(failures, "update rates",
    interactor->GetDesiredUpdateRate() == dovr::Viewer::DesiredUpdateRate &&
      interactor->GetStillUpdateRate() == dovr::Viewer::StillUpdateRate,
    "desired " + std::to_string(interactor->GetDesiredUpdateRate()) + ", still " +
      std::to_string(interactor->GetStillUpdateRate()));
  Check(failures, "one widget at start, one clipping plane",
    viewer.GetNumberOfPlaneWidgets() == 1 && NumberOfClippingPlanes(mapper) == 1,
    std::to_string(viewer.GetNumberOfPlaneWidgets()) + " widgets, " +
      std::to_string(NumberOfClippingPlanes(mapper)) + " planes");
  const std::vector<float> start = scene.RenderRGB();

  // Help key: prints, changes nothing.
  const bool helpHandled = viewer.HandleKey("h");
  const std::vector<float> afterHelp = scene.RenderRGB();
  Check(failures, "help key leaves the picture identical",
    helpHandled && dovrTest::MaxDifference(start, afterHelp) == 0.0, Describe(start, afterHelp));
  Check(failures, "VTK's own keys are forwarded", !viewer.HandleKey("r") && !viewer.HandleKey("q"),
    "r and q not taken by the viewer");

  // (a) Transfer function: 'n' typed into the interactor goes through the
  // style's OnChar to the viewer, which rebuilds the property.
  vtkColorTransferFunction* colorBefore = scene.Property->GetRGBTransferFunction();
  Replay(interactor,
    "KeyPressEvent 80 80 0 0 110 1 n\nCharEvent 80 80 0 0 110 1 n\n"
    "KeyReleaseEvent 80 80 0 0 110 1 n\n");
  const std::vector<float> afterPreset = scene.RenderRGB();
  Check(failures, "preset key: ct-skin -> ct-bone",
    viewer.GetPresetName() == "ct-bone" && scene.Property->GetRGBTransferFunction() != colorBefore,
    "preset " + viewer.GetPresetName());
  Check(failures, "preset key changes the picture", Changed(afterHelp, afterPreset),
    Describe(afterHelp, afterPreset));
  // Back to ct-skin, which shows more to cut through.
  viewer.HandleKey("N");
  const std::vector<float> skin = scene.RenderRGB();
  Check(failures, "previous preset restores the picture",
    viewer.GetPresetName() == "ct-skin" && dovrTest::MaxDifference(start, skin) == 0.0,
    "preset " + viewer.GetPresetName() + ", " + Describe(start, skin));

  // (b) Clip plane: a middle-button drag over the widget pushes its plane.
  vtkPlane* plane = viewer.GetWidgetPlane(0);
  auto* rep =
    vtkImplicitPlaneRepresentation::SafeDownCast(viewer.GetPlaneWidget(0)->GetRepresentation());
  double originBefore[3], cameraBefore[3];
  plane->GetOrigin(originBefore);
  camera->GetPosition(cameraBefore);
  RateWatcher watcher;
  watcher.Window = scene.Window;
  watcher.Mapper = mapper;
  vtkNew<vtkCallbackCommand> watch;
  watch->SetCallback(&RateWatcher::OnInteraction);
  watch->SetClientData(&watcher);
  viewer.GetPlaneWidget(0)->AddObserver(vtkCommand::InteractionEvent, watch);
  Replay(interactor,
    "MouseMoveEvent 84 76 0 0 0 0 0\n"
    "MiddleButtonPressEvent 84 76 0 0 0 0 0\n"
    "MouseMoveEvent 92 76 0 0 0 0 0\n"
    "MouseMoveEvent 100 76 0 0 0 0 0\n"
    "MouseMoveEvent 110 76 0 0 0 0 0\n"
    "MiddleButtonReleaseEvent 110 76 0 0 0 0 0\n");
  viewer.GetPlaneWidget(0)->RemoveObserver(watch);
  double originAfter[3], repOrigin[3], cameraAfter[3];
  plane->GetOrigin(originAfter);
  rep->GetOrigin(repOrigin);
  camera->GetPosition(cameraAfter);
  const double moved = std::sqrt(vtkMath::Distance2BetweenPoints(originBefore, originAfter));
  const std::vector<float> afterDrag = scene.RenderRGB();
  Check(failures, "drag moves the mapper's plane with the widget",
    moved > 2.0 * spacing && vtkMath::Distance2BetweenPoints(originAfter, repOrigin) < 1e-12 &&
      vtkMath::Distance2BetweenPoints(cameraBefore, cameraAfter) == 0.0,
    "plane moved by " + std::to_string(moved) + " mm, camera still");
  Check(failures, "interactive rate while dragging, still rate after",
    watcher.Rate == dovr::Viewer::DesiredUpdateRate &&
      scene.Window->GetDesiredUpdateRate() == dovr::Viewer::StillUpdateRate &&
      mapper->GetLastRenderStatistics().LODFactor == 1.0,
    "while dragging " + std::to_string(watcher.Rate) + ", after " +
      std::to_string(scene.Window->GetDesiredUpdateRate()) + ", LOD factor at rest " +
      std::to_string(mapper->GetLastRenderStatistics().LODFactor));
  // Informative only: whether the slices spread depends on how slow a frame
  // is against its share of 1/10 s.
  std::cout << "level-of-detail factor while dragging: " << watcher.LOD << "\n";
  Check(failures, "plane drag changes the picture", Changed(skin, afterDrag),
    Describe(skin, afterDrag));

  // A second widget: one more clipping plane, the picture cut again; removing
  // it gives the picture back.
  viewer.HandleKey("x");
  const std::vector<float> twoPlanes = scene.RenderRGB();
  Check(failures, "x adds a widget and a clipping plane",
    viewer.GetNumberOfPlaneWidgets() == 2 && NumberOfClippingPlanes(mapper) == 2,
    std::to_string(viewer.GetNumberOfPlaneWidgets()) + " widgets, " +
      std::to_string(NumberOfClippingPlanes(mapper)) + " planes");
  Check(failures, "second plane changes the picture", Changed(afterDrag, twoPlanes),
    Describe(afterDrag, twoPlanes));
  // Moved through its representation, as a drag would.
  auto* rep2 =
    vtkImplicitPlaneRepresentation::SafeDownCast(viewer.GetPlaneWidget(1)->GetRepresentation());
  double o2[3];
  rep2->GetOrigin(o2);
  rep2->SetOrigin(o2[0] + 30.0, o2[1], o2[2]);
  viewer.GetPlaneWidget(1)->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  const std::vector<float> twoMoved = scene.RenderRGB();
  Check(failures, "second plane follows its widget",
    std::abs(viewer.GetWidgetPlane(1)->GetOrigin()[0] - (o2[0] + 30.0)) < 1e-9 &&
      Changed(twoPlanes, twoMoved),
    Describe(twoPlanes, twoMoved));
  for (int i = 0; i < 5; ++i)
  {
    viewer.HandleKey("x");
  }
  Check(failures, "at most 4 widgets",
    viewer.GetNumberOfPlaneWidgets() == dovr::Viewer::MaximumNumberOfPlaneWidgets &&
      NumberOfClippingPlanes(mapper) == dovr::Viewer::MaximumNumberOfPlaneWidgets,
    std::to_string(viewer.GetNumberOfPlaneWidgets()) + " widgets, " +
      std::to_string(NumberOfClippingPlanes(mapper)) + " planes");
  for (int i = 0; i < 3; ++i)
  {
    viewer.HandleKey("z");
  }
  const std::vector<float> removed = scene.RenderRGB();
  Check(failures, "z removes widgets and their planes; picture as before",
    viewer.GetNumberOfPlaneWidgets() == 1 && NumberOfClippingPlanes(mapper) == 1 &&
      dovrTest::MaxDifference(afterDrag, removed) == 0.0,
    std::to_string(viewer.GetNumberOfPlaneWidgets()) + " widgets, " +
      std::to_string(NumberOfClippingPlanes(mapper)) + " planes, " + Describe(afterDrag, removed));

  // (c) Cone angle: 30 -> 60 degrees through six replayed period keys.
  const double coneBefore = mapper->GetConeAngle();
  std::string periods;
  for (int i = 0; i < 6; ++i)
  {
    periods += "KeyPressEvent 80 80 0 0 46 1 period\nCharEvent 80 80 0 0 46 1 period\n"
               "KeyReleaseEvent 80 80 0 0 46 1 period\n";
  }
  Replay(interactor, periods);
  const std::vector<float> wider = scene.RenderRGB();
  Check(failures, "six periods widen the cone by 6 x 5 degrees",
    mapper->GetConeAngle() == coneBefore + 6 * dovr::Viewer::ConeAngleStep,
    std::to_string(coneBefore) + " -> " + std::to_string(mapper->GetConeAngle()));
  Check(
    failures, "cone angle changes the picture", Changed(removed, wider), Describe(removed, wider));
  viewer.HandleKey("comma");
  Check(failures, "comma narrows the cone by 5 degrees", mapper->GetConeAngle() == 55.0,
    std::to_string(mapper->GetConeAngle()));
  for (int i = 0; i < 20; ++i)
  {
    viewer.HandleKey("period");
  }
  Check(failures, "cone angle clamped at 89", mapper->GetConeAngle() == 89.0,
    std::to_string(mapper->GetConeAngle()));
  for (int i = 0; i < 20; ++i)
  {
    viewer.HandleKey(",");
  }
  Check(failures, "cone angle clamped at 0", mapper->GetConeAngle() == 0.0,
    std::to_string(mapper->GetConeAngle()));
  for (int i = 0; i < 12; ++i)
  {
    viewer.HandleKey(".");
  }
  const std::vector<float> wideAgain = scene.RenderRGB();
  Check(failures, "back at 60 degrees, the same picture",
    mapper->GetConeAngle() == 60.0 && dovrTest::MaxDifference(wider, wideAgain) == 0.0,
    std::to_string(mapper->GetConeAngle()) + ", " + Describe(wider, wideAgain));

  // Occlusion mode (both modes approximate the same model: the pictures
  // differ a little), occlusion on/off and the sample distance.
  viewer.HandleKey("o");
  const std::vector<float> lines = scene.RenderRGB();
  Check(failures, "o switches to the disk blur",
    mapper->GetOcclusionMode() == vtkDirectionalOcclusionVolumeMapper::DISK_BLUR &&
      dovrTest::MaxDifference(wider, lines) > 0.02,
    Describe(wider, lines));
  viewer.HandleKey("o");
  viewer.HandleKey("d");
  const std::vector<float> off = scene.RenderRGB();
  Check(failures, "o again, then d turns the occlusion off",
    mapper->GetOcclusionMode() == vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES &&
      !mapper->GetDirectionalOcclusion() && Changed(wider, off),
    Describe(wider, off));
  viewer.HandleKey("d");
  const double fullDistance = mapper->GetLastRenderStatistics().SampleDistance;
  viewer.HandleKey("bracketright");
  const std::vector<float> coarser = scene.RenderRGB();
  Check(failures, "] makes the slices 1.25 times coarser",
    mapper->GetDirectionalOcclusion() &&
      std::abs(mapper->GetLastRenderStatistics().SampleDistance - 1.25 * fullDistance) <
        1e-9 * fullDistance &&
      Changed(wider, coarser),
    std::to_string(fullDistance) + " -> " +
      std::to_string(mapper->GetLastRenderStatistics().SampleDistance) + ", " +
      Describe(wider, coarser));
  viewer.HandleKey("[");
  const std::vector<float> back = scene.RenderRGB();
  Check(failures, "[ brings the sample distance back",
    std::abs(mapper->GetLastRenderStatistics().SampleDistance - fullDistance) <
        1e-9 * fullDistance &&
      dovrTest::MaxDifference(wider, back) < 0.01,
    std::to_string(mapper->GetLastRenderStatistics().SampleDistance) + ", " +
      Describe(wider, back));

  // The light keys, with shading on: l turns a camera light that takes the
  // headlight's place (and casts its shadows) 15 degrees right, L left; each
  // turn changes the picture, and the overlay names the light's direction.
  {
    scene.Property->ShadeOn();
    double azimuth = 0.0, elevation = 0.0;
    const bool before = viewer.GetLightDirection(azimuth, elevation);
    const std::vector<float> shaded = scene.RenderRGB();
    viewer.HandleKey("l");
    const bool after = viewer.GetLightDirection(azimuth, elevation);
    const std::vector<float> right = scene.RenderRGB();
    Check(failures, "l puts a casting light in the headlight's place, 15 degrees right",
      !before && after && std::abs(azimuth - 15.0) < 1e-9 && std::abs(elevation) < 1e-9 &&
        Changed(shaded, right) && viewer.GetStatusText().find("light 15/0") != std::string::npos &&
        mapper->GetShadowingLights() == 1 &&
        mapper->GetLastRenderStatistics().ShadowingLights == 1,
      "azimuth " + std::to_string(azimuth) + ", " + Describe(shaded, right) +
        ", shadowing lights " + std::to_string(mapper->GetShadowingLights()));
    viewer.HandleKey("L");
    viewer.HandleKey("L");
    viewer.GetLightDirection(azimuth, elevation);
    const std::vector<float> left = scene.RenderRGB();
    Check(failures, "L L turns it to 15 degrees left",
      std::abs(azimuth + 15.0) < 1e-9 && Changed(right, left),
      "azimuth " + std::to_string(azimuth) + ", " + Describe(right, left));
    scene.Property->ShadeOff();
  }

  // The overlay: frame time and settings as text in the window.
  viewer.SetTextVisibility(true);
  scene.Window->Render();
  const std::vector<float> withText = scene.RenderRGB();
  const std::string status = viewer.GetStatusText();
  Check(failures, "status text",
    viewer.GetLastFrameMilliseconds() > 0.0 && status.find("ms/frame") != std::string::npos &&
      status.find("cone 60 deg") != std::string::npos &&
      status.find("straight lines") != std::string::npos &&
      status.find("ct-skin") != std::string::npos && status.find("planes 1") != std::string::npos,
    "'" + status + "'");
  Check(failures, "text drawn in the window", dovrTest::MaxDifference(back, withText) > 0.3,
    Describe(back, withText));

  // Another mapper: the occlusion keys say they do not apply, the sample
  // distance keys reach the ray caster.
  {
    vtkNew<vtkOpenGLGPUVolumeRayCastMapper> raycast;
    raycast->SetSampleDistance(1.0f);
    dovr::Viewer other(scene.Renderer, scene.Volume, raycast, nullptr, range, spacing);
    const bool handled = other.HandleKey("period") && other.HandleKey("o") &&
      other.HandleKey("d") && other.HandleKey("]");
    Check(failures, "ray caster: keys handled, sample distance changed",
      handled && std::abs(raycast->GetSampleDistance() - 1.25f) < 1e-6f &&
        other.GetPresetName() == "ct-skin",
      "sample distance " + std::to_string(raycast->GetSampleDistance()));
  }

  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "test took " << seconds << " s\n";
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
