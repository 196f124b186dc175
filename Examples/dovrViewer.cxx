#include "dovrViewer.h"

#include "dovrPresets.h"

#include "vtkDirectionalOcclusionVolumeMapper.h"

#include "vtkAutoInit.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCoordinate.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <utility>
#include <vector>

// vtkTextActor needs a text renderer, which VTK::RenderingFreeType's object
// factory provides; initialised here so that every program using the viewer
// gets it, whatever its own autoinit lists.
VTK_MODULE_INIT(vtkRenderingFreeType);

namespace
{
// Trackball camera that offers each character to the viewer first.
class ViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera);

  dovr::Viewer* Owner = nullptr;

  void OnChar() override
  {
    vtkRenderWindowInteractor* rwi = this->Interactor;
    const char* sym = rwi->GetKeySym();
    std::string key = sym && *sym ? std::string(sym) : std::string();
    if (key.empty() && rwi->GetKeyCode() != 0)
    {
      key = std::string(1, rwi->GetKeyCode());
    }
    if (key == "n" && rwi->GetShiftKey())
    {
      key = "N"; // some keymaps give the unshifted keysym
    }
    if (this->Owner && !key.empty() && this->Owner->HandleKey(key))
    {
      rwi->Render();
      return;
    }
    this->Superclass::OnChar();
  }
};
vtkStandardNewMacro(ViewerStyle);

// One clipping-plane widget and the mapper's plane it drives.
struct PlaneWidget
{
  vtkNew<vtkImplicitPlaneRepresentation> Representation;
  vtkNew<vtkImplicitPlaneWidget2> Widget;
  vtkNew<vtkPlane> Plane;
  vtkNew<vtkCallbackCommand> Moved;

  static void OnMoved(vtkObject*, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<PlaneWidget*>(clientData);
    self->Representation->GetPlane(self->Plane);
  }
};

// Named keysyms the viewer uses, as characters.
std::string NormalizeKey(const std::string& keySym)
{
  static const std::pair<const char*, const char*> names[] = { { "comma", "," }, { "less", "," },
    { "period", "." }, { "greater", "." }, { "bracketleft", "[" }, { "braceleft", "[" },
    { "bracketright", "]" }, { "braceright", "]" } };
  for (const auto& n : names)
  {
    if (keySym == n.first)
    {
      return n.second;
    }
  }
  if (keySym.size() == 1 && keySym != "N" && keySym != "L")
  {
    return std::string(1, static_cast<char>(std::tolower(static_cast<unsigned char>(keySym[0]))));
  }
  return keySym;
}

std::string Format(const char* format, double v)
{
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}
} // namespace

namespace dovr
{

struct Viewer::Internals
{
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkVolume> Volume;
  vtkSmartPointer<vtkVolumeMapper> Mapper;
  vtkDirectionalOcclusionVolumeMapper* DOMapper = nullptr; // same object as Mapper
  double Range[2] = { 0.0, 1.0 };
  double Spacing = 1.0;
  std::string Preset;

  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<ViewerStyle> Style;
  std::vector<std::unique_ptr<PlaneWidget>> Planes;
  vtkSmartPointer<vtkLight> Light; // the light keys' camera light, once there is one
  vtkNew<vtkTextActor> Status;
  vtkNew<vtkTextActor> Help;
  bool TextVisible = true;

  // Frame timer: the window's StartEvent to its EndEvent.
  vtkNew<vtkCallbackCommand> FrameStarted;
  vtkNew<vtkCallbackCommand> FrameEnded;
  unsigned long StartTag = 0;
  unsigned long EndTag = 0;
  std::chrono::steady_clock::time_point FrameBegin;
  double LastMs = 0.0;

  Viewer* Owner = nullptr;

  static void OnFrameStarted(vtkObject*, unsigned long, void* clientData, void*)
  {
    static_cast<Internals*>(clientData)->FrameBegin = std::chrono::steady_clock::now();
  }

  static void OnFrameEnded(vtkObject*, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<Internals*>(clientData);
    self->LastMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - self->FrameBegin)
        .count();
    self->UpdateStatus(); // shown by the next frame
  }

  void UpdateStatus() { this->Status->SetInput(this->Owner->GetStatusText().c_str()); }

  // The renderer's first switched-on camera light, or nullptr.
  vtkLight* FindCameraLight() const
  {
    vtkCollectionSimpleIterator it;
    this->Renderer->GetLights()->InitTraversal(it);
    while (vtkLight* light = this->Renderer->GetLights()->GetNextLight(it))
    {
      if (light->GetSwitch() && light->LightTypeIsCameraLight())
      {
        return light;
      }
    }
    return nullptr;
  }

  // Turns the light keys' light by `degrees` of azimuth; the first press
  // without a camera light puts one where the headlight was (azimuth 0).
  void TurnLight(double degrees)
  {
    if (!this->Light)
    {
      this->Light = this->FindCameraLight();
    }
    if (!this->Light)
    {
      bool headlightOnly = true;
      vtkCollectionSimpleIterator it;
      this->Renderer->GetLights()->InitTraversal(it);
      while (vtkLight* light = this->Renderer->GetLights()->GetNextLight(it))
      {
        headlightOnly = headlightOnly && light->LightTypeIsHeadlight();
      }
      if (headlightOnly)
      {
        this->Renderer->RemoveAllLights();
      }
      this->Light = vtkSmartPointer<vtkLight>::New();
      this->Light->SetLightTypeToCameraLight();
      this->Light->SetDirectionAngle(0.0, 0.0);
      this->Renderer->AddLight(this->Light);
      // In the headlight's place it casts the headlight's occlusion: its own
      // shadows follow it as it turns (docs/lights.md).
      if (headlightOnly && this->DOMapper && this->DOMapper->GetShadowingLights() == 0)
      {
        this->DOMapper->SetShadowingLights(1);
      }
    }
    double azimuth = 0.0, elevation = 0.0;
    this->Owner->GetLightDirection(azimuth, elevation);
    azimuth = std::remainder(azimuth + degrees, 360.0) + 0.0; // + 0.0: no "-0"
    this->Light->SetDirectionAngle(elevation, azimuth);
    std::cout << "light azimuth " << Format("%.0f", azimuth) << " elevation "
              << Format("%.0f", elevation) << " degrees" << std::endl;
  }

  // Full-quality distance between slices or samples (before level of detail).
  double CurrentSampleDistance() const
  {
    if (this->DOMapper)
    {
      if (this->DOMapper->GetSampleDistance() > 0.0)
      {
        return this->DOMapper->GetSampleDistance();
      }
      const double last = this->DOMapper->GetLastRenderStatistics().SampleDistance;
      const double lod = this->DOMapper->GetLastRenderStatistics().LODFactor;
      return last > 0.0 && lod > 0.0 ? last / lod : this->Spacing;
    }
    if (auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(this->Mapper))
    {
      return gpu->GetSampleDistance();
    }
    return this->Spacing;
  }

  static bool NotApplicable(const char* what)
  {
    std::cout << what << ": applies to the directional-occlusion mapper only (--mapper do)"
              << std::endl;
    return true;
  }

  bool ChangeConeAngle(double step)
  {
    if (!this->DOMapper)
    {
      return NotApplicable("cone angle");
    }
    vtkDirectionalOcclusionVolumeMapper* m = this->DOMapper;
    m->SetConeAngle(
      std::clamp(m->GetConeAngle() + step, m->GetConeAngleMinValue(), m->GetConeAngleMaxValue()));
    std::cout << "cone angle " << m->GetConeAngle() << " degrees" << std::endl;
    return true;
  }

  bool ChangeSampleDistance(double factor)
  {
    auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(this->Mapper);
    if (!this->DOMapper && !gpu)
    {
      return NotApplicable("sample distance");
    }
    const double current = this->CurrentSampleDistance();
    // Within [spacing/8, 8 spacing], or wherever the command line put it.
    const double lo = std::min(current, this->Spacing / 8.0);
    const double hi = std::max(current, 8.0 * this->Spacing);
    const double next = std::clamp(current * factor, lo, hi);
    if (this->DOMapper)
    {
      this->DOMapper->SetSampleDistance(next);
    }
    else
    {
      gpu->SetSampleDistance(static_cast<float>(next));
    }
    std::cout << "sample distance " << next << std::endl;
    return true;
  }

  bool ToggleOcclusionMode()
  {
    if (!this->DOMapper)
    {
      return NotApplicable("occlusion mode");
    }
    vtkDirectionalOcclusionVolumeMapper* m = this->DOMapper;
    const bool disk = m->GetOcclusionMode() == vtkDirectionalOcclusionVolumeMapper::DISK_BLUR;
    m->SetOcclusionMode(disk ? vtkDirectionalOcclusionVolumeMapper::STRAIGHT_LINES
                             : vtkDirectionalOcclusionVolumeMapper::DISK_BLUR);
    std::cout << "occlusion mode " << (disk ? "STRAIGHT_LINES" : "DISK_BLUR") << std::endl;
    return true;
  }

  bool ToggleOcclusion()
  {
    if (!this->DOMapper)
    {
      return NotApplicable("directional occlusion");
    }
    this->DOMapper->SetDirectionalOcclusion(!this->DOMapper->GetDirectionalOcclusion());
    std::cout << "directional occlusion "
              << (this->DOMapper->GetDirectionalOcclusion() ? "on" : "off") << std::endl;
    return true;
  }

  // Replaces colour, scalar and gradient opacity by the next (or previous)
  // preset's; shading, lighting and the unit distance stay as they are.
  bool CyclePreset(int direction)
  {
    const auto& names = dovr::PresetNames();
    const auto it = std::find(names.begin(), names.end(), this->Preset);
    const int n = static_cast<int>(names.size());
    const int index = it == names.end() ? 0 : static_cast<int>(it - names.begin());
    this->Preset = names[((index + direction) % n + n) % n];

    vtkVolumeProperty* property = this->Volume->GetProperty();
    dovr::TransferFunction tf = dovr::MakePreset(this->Preset, this->Range);
    tf.UnitDistance = property->GetScalarOpacityUnitDistance();
    tf.Shade = property->GetShade() != 0;
    tf.Ambient = property->GetAmbient();
    tf.Diffuse = property->GetDiffuse();
    tf.Specular = property->GetSpecular();
    tf.SpecularPower = property->GetSpecularPower();
    dovr::ApplyTransferFunction(tf, this->Spacing, property);
    if (tf.Gradient.empty() && property->HasGradientOpacity())
    {
      property->SetGradientOpacity(nullptr);
    }
    std::cout << "transfer function " << this->Preset << std::endl;
    return true;
  }
};

//------------------------------------------------------------------------------
Viewer::Viewer(vtkRenderer* renderer, vtkVolume* volume, vtkVolumeMapper* mapper,
  vtkDirectionalOcclusionVolumeMapper* doMapper, const double scalarRange[2], double spacing,
  const std::string& presetName)
  : Impl(new Internals)
{
  Internals& d = *this->Impl;
  d.Owner = this;
  d.Renderer = renderer;
  d.Volume = volume;
  d.Mapper = mapper;
  d.DOMapper = doMapper;
  d.Range[0] = scalarRange[0];
  d.Range[1] = scalarRange[1];
  d.Spacing = spacing > 0.0 ? spacing : 1.0;
  d.Preset = presetName.empty() ? dovr::DefaultPresetName(scalarRange) : presetName;
  d.Style->Owner = this;
}

//------------------------------------------------------------------------------
Viewer::~Viewer()
{
  Internals& d = *this->Impl;
  while (this->RemovePlaneWidget())
  {
  }
  d.Style->Owner = nullptr;
  if (d.Window)
  {
    d.Window->RemoveObserver(d.StartTag);
    d.Window->RemoveObserver(d.EndTag);
  }
  d.Renderer->RemoveViewProp(d.Status);
  d.Renderer->RemoveViewProp(d.Help);
  if (d.Interactor && d.Interactor->GetInteractorStyle() == d.Style.Get())
  {
    d.Interactor->SetInteractorStyle(nullptr);
  }
}

//------------------------------------------------------------------------------
void Viewer::SetUp(vtkRenderWindowInteractor* interactor)
{
  Internals& d = *this->Impl;
  d.Interactor = interactor;
  d.Window = interactor->GetRenderWindow();

  d.Style->SetDefaultRenderer(d.Renderer);
  interactor->SetInteractorStyle(d.Style);
  // Dragging asks for 10 frames/s: the mapper's level of detail spreads the
  // slices while the last frame was slower than that; at rest, full quality.
  interactor->SetDesiredUpdateRate(DesiredUpdateRate);
  interactor->SetStillUpdateRate(StillUpdateRate);

  for (vtkTextActor* text : { d.Status.Get(), d.Help.Get() })
  {
    vtkTextProperty* p = text->GetTextProperty();
    p->SetFontSize(12);
    p->SetColor(1.0, 1.0, 0.85);
    p->SetFontFamilyToCourier();
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    text->SetVisibility(d.TextVisible);
    d.Renderer->AddViewProp(text);
  }
  d.Status->GetPositionCoordinate()->SetValue(0.01, 0.01);
  d.Help->GetTextProperty()->SetVerticalJustificationToTop();
  d.Help->GetPositionCoordinate()->SetValue(0.01, 0.99);
  d.Help->SetInput(GetHelpLine());
  d.UpdateStatus();

  if (d.Window)
  {
    d.FrameStarted->SetCallback(&Internals::OnFrameStarted);
    d.FrameStarted->SetClientData(&d);
    d.FrameEnded->SetCallback(&Internals::OnFrameEnded);
    d.FrameEnded->SetClientData(&d);
    d.StartTag = d.Window->AddObserver(vtkCommand::StartEvent, d.FrameStarted);
    d.EndTag = d.Window->AddObserver(vtkCommand::EndEvent, d.FrameEnded);
  }

  this->AddPlaneWidget();
}

//------------------------------------------------------------------------------
bool Viewer::HandleKey(const std::string& keySym)
{
  Internals& d = *this->Impl;
  const std::string key = NormalizeKey(keySym);
  bool handled = true;
  if (key == ",")
  {
    d.ChangeConeAngle(-ConeAngleStep);
  }
  else if (key == ".")
  {
    d.ChangeConeAngle(ConeAngleStep);
  }
  else if (key == "[")
  {
    d.ChangeSampleDistance(1.0 / SampleDistanceFactor);
  }
  else if (key == "]")
  {
    d.ChangeSampleDistance(SampleDistanceFactor);
  }
  else if (key == "o")
  {
    d.ToggleOcclusionMode();
  }
  else if (key == "d")
  {
    d.ToggleOcclusion();
  }
  else if (key == "n")
  {
    d.CyclePreset(1);
  }
  else if (key == "N")
  {
    d.CyclePreset(-1);
  }
  else if (key == "l")
  {
    d.TurnLight(LightAzimuthStep);
  }
  else if (key == "L")
  {
    d.TurnLight(-LightAzimuthStep);
  }
  else if (key == "x")
  {
    this->AddPlaneWidget();
  }
  else if (key == "z")
  {
    const int count = this->GetNumberOfPlaneWidgets();
    std::cout << (this->RemovePlaneWidget()
                     ? "clipping-plane widget " + std::to_string(count) + " removed"
                     : std::string("no clipping-plane widget to remove"))
              << std::endl;
  }
  else if (key == "h")
  {
    std::cout << GetHelpText() << std::flush;
  }
  else
  {
    handled = false;
  }
  if (handled)
  {
    d.UpdateStatus();
  }
  return handled;
}

//------------------------------------------------------------------------------
bool Viewer::AddPlaneWidget()
{
  Internals& d = *this->Impl;
  const int count = this->GetNumberOfPlaneWidgets();
  vtkPlaneCollection* planes = d.Mapper->GetClippingPlanes();
  const int mapperPlanes = planes ? planes->GetNumberOfItems() : 0;
  if (!d.Interactor || count >= MaximumNumberOfPlaneWidgets || (d.DOMapper && mapperPlanes >= 16))
  {
    std::cout << "no more clipping-plane widgets (" << count << " of at most "
              << MaximumNumberOfPlaneWidgets << ", " << mapperPlanes
              << " clipping planes on the mapper)" << std::endl;
    return false;
  }

  auto p = std::make_unique<PlaneWidget>();
  double bounds[6];
  d.Volume->GetBounds(bounds);
  vtkImplicitPlaneRepresentation* rep = p->Representation;
  rep->SetPlaceFactor(1.0);
  rep->PlaceWidget(bounds);
  rep->SetOrigin(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  // The first faces the default camera and keeps the front half: pushing it
  // peels the CT head from the face inwards. The others cut across it.
  static const double normals[MaximumNumberOfPlaneWidgets][3] = { { 0.0, 1.0, 0.0 },
    { 1.0, 0.0, 0.0 }, { 0.0, 0.0, -1.0 }, { -1.0, 0.0, 0.0 } };
  const double* normal = normals[count % MaximumNumberOfPlaneWidgets];
  rep->SetNormal(normal[0], normal[1], normal[2]);
  rep->GetPlaneProperty()->SetOpacity(0.2);
  rep->OutlineTranslationOff();
  rep->ScaleEnabledOff();
  rep->GetPlane(p->Plane);
  d.Mapper->AddClippingPlane(p->Plane);

  vtkImplicitPlaneWidget2* widget = p->Widget;
  widget->SetInteractor(d.Interactor);
  widget->SetDefaultRenderer(d.Renderer);
  widget->SetRepresentation(rep);
  widget->KeyPressActivationOff(); // 'i' would toggle every widget
  p->Moved->SetCallback(&PlaneWidget::OnMoved);
  p->Moved->SetClientData(p.get());
  widget->AddObserver(vtkCommand::InteractionEvent, p->Moved);
  widget->On();
  d.Planes.push_back(std::move(p));
  std::cout << "clipping-plane widget " << d.Planes.size() << " added" << std::endl;
  return true;
}

//------------------------------------------------------------------------------
bool Viewer::RemovePlaneWidget()
{
  Internals& d = *this->Impl;
  if (d.Planes.empty())
  {
    return false;
  }
  PlaneWidget& p = *d.Planes.back();
  p.Widget->Off();
  p.Widget->RemoveObserver(p.Moved);
  p.Widget->SetInteractor(nullptr);
  d.Mapper->RemoveClippingPlane(p.Plane);
  d.Planes.pop_back();
  return true;
}

//------------------------------------------------------------------------------
int Viewer::GetNumberOfPlaneWidgets() const
{
  return static_cast<int>(this->Impl->Planes.size());
}

vtkImplicitPlaneWidget2* Viewer::GetPlaneWidget(int i) const
{
  return i >= 0 && i < this->GetNumberOfPlaneWidgets() ? this->Impl->Planes[i]->Widget.Get()
                                                       : nullptr;
}

vtkPlane* Viewer::GetWidgetPlane(int i) const
{
  return i >= 0 && i < this->GetNumberOfPlaneWidgets() ? this->Impl->Planes[i]->Plane.Get()
                                                       : nullptr;
}

const std::string& Viewer::GetPresetName() const
{
  return this->Impl->Preset;
}

double Viewer::GetLastFrameMilliseconds() const
{
  return this->Impl->LastMs;
}

vtkInteractorStyle* Viewer::GetInteractorStyle() const
{
  return this->Impl->Style;
}

//------------------------------------------------------------------------------
bool Viewer::GetLightDirection(double& azimuth, double& elevation) const
{
  const Internals& d = *this->Impl;
  vtkLight* light = d.Light ? d.Light.Get() : d.FindCameraLight();
  if (!light)
  {
    return false;
  }
  // A camera light's position relative to its focal point, in camera
  // coordinates: (cos e sin a, sin e, cos e cos a) for vtkLight::SetDirectionAngle(e, a).
  const double* p = light->GetPosition();
  const double* f = light->GetFocalPoint();
  const double v[3] = { p[0] - f[0], p[1] - f[1], p[2] - f[2] };
  const double length = vtkMath::Norm(v);
  if (!(length > 0.0))
  {
    return false;
  }
  elevation = vtkMath::DegreesFromRadians(std::asin(std::clamp(v[1] / length, -1.0, 1.0)));
  azimuth = vtkMath::DegreesFromRadians(std::atan2(v[0], v[2]));
  return true;
}

//------------------------------------------------------------------------------
std::string Viewer::GetStatusText() const
{
  const Internals& d = *this->Impl;
  // Two lines, so that a 512-pixel window shows all of it.
  std::string s = d.LastMs > 0.0 ? Format("%.1f ms/frame", d.LastMs) : "- ms/frame";
  s += "  " + d.Preset + "  planes " + std::to_string(d.Planes.size()) + "\n";
  if (d.DOMapper)
  {
    if (d.DOMapper->GetDirectionalOcclusion())
    {
      s += "cone " + Format("%.0f", d.DOMapper->GetConeAngle()) + " deg  " +
        (d.DOMapper->GetOcclusionMode() == vtkDirectionalOcclusionVolumeMapper::DISK_BLUR
            ? "disk blur"
            : "straight lines") +
        "  ";
    }
    else
    {
      s += "occlusion off  ";
    }
  }
  double azimuth = 0.0, elevation = 0.0;
  if (this->GetLightDirection(azimuth, elevation))
  {
    s += "light " + Format("%.0f", azimuth) + "/" + Format("%.0f", elevation) + "  ";
  }
  s += "step " + Format("%.3g", d.CurrentSampleDistance());
  if (d.DOMapper && d.DOMapper->GetLastRenderStatistics().LODFactor > 1.0)
  {
    s += " x" + Format("%.2f", d.DOMapper->GetLastRenderStatistics().LODFactor);
  }
  return s;
}

const char* Viewer::GetHelpLine()
{
  return "h:help ,.:cone []:step o:mode d:occl n:preset x/z:plane";
}

const char* Viewer::GetHelpText()
{
  return R"(Keys:
  ,  .   cone angle -/+ 5 degrees (0..89)
  [  ]   sample distance finer / coarser (x 1/1.25, x 1.25)
  o      occlusion mode: disk blur <-> straight lines
  d      directional occlusion on / off
  n  N   next / previous transfer-function preset
  l  L   turn the light 15 degrees right / left (azimuth; the first press
         puts a light in place of the headlight, casting its shadows;
         shading with --shade)
  x      add a clipping-plane widget (at most 4)
  z      remove the last clipping-plane widget
  h      this list
  mouse  left: rotate, middle or shift+left: pan, right or wheel: zoom;
         on a plane widget: drag the plane to push it, its arrow to turn
         it (the arrow keys push it too)
  r      reset the camera;  q or e: quit
)";
}

//------------------------------------------------------------------------------
void Viewer::SetTextVisibility(bool visible)
{
  Internals& d = *this->Impl;
  d.TextVisible = visible;
  d.Status->SetVisibility(visible);
  d.Help->SetVisibility(visible);
}

bool Viewer::GetTextVisibility() const
{
  return this->Impl->TextVisible;
}

} // namespace dovr
