/**
 * A small interactive viewer for dovr-render --interactive: trackball camera,
 * up to MaximumNumberOfPlaneWidgets clipping-plane widgets, keys that change
 * the directional-occlusion mapper's parameters and the transfer-function
 * preset while the window is open, and a text overlay with the frame time
 * and the current settings.
 *
 * Keys (HandleKey; case-insensitive except n/N):
 *
 *   ,  .    cone angle -/+ 5 degrees (ConeAngle, clamped to [0, 89])
 *   [  ]    sample distance finer/coarser (divided/multiplied by 1.25)
 *   o       occlusion mode DISK_BLUR <-> STRAIGHT_LINES
 *   d       directional occlusion on/off
 *   n  N    next/previous transfer-function preset
 *   x       add a clipping-plane widget (up to 4)
 *   z       remove the last clipping-plane widget
 *   h       print the keys on stdout
 *
 * Everything else goes to vtkInteractorStyleTrackballCamera (r resets the
 * camera, q/e quit, ...), and the arrow keys move the plane widgets. With a
 * mapper other than vtkDirectionalOcclusionVolumeMapper, the cone angle,
 * occlusion mode and occlusion keys print that they do not apply; the sample
 * distance keys work for vtkGPUVolumeRayCastMapper.
 *
 * While a mouse button is down the interactor asks for DesiredUpdateRate
 * (10 frames/s), so the mapper's level of detail (AutoAdjustSampleDistances)
 * spreads the slices; at rest (StillUpdateRate 0.001) frames are at full
 * quality.
 */

#ifndef dovrViewer_h
#define dovrViewer_h

#include <memory>
#include <string>

class vtkDirectionalOcclusionVolumeMapper;
class vtkImplicitPlaneWidget2;
class vtkInteractorStyle;
class vtkPlane;
class vtkRenderWindowInteractor;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;

namespace dovr
{

/**
 * Interaction for one volume in one renderer. Construct it, call SetUp with
 * the interactor before the first render, then Start the interactor (or, in
 * a test, call HandleKey and render).
 */
class Viewer
{
public:
  /// Most clipping-plane widgets at a time.
  static constexpr int MaximumNumberOfPlaneWidgets = 4;
  /// Step of the cone-angle keys, degrees.
  static constexpr double ConeAngleStep = 5.0;
  /// Factor of the sample-distance keys.
  static constexpr double SampleDistanceFactor = 1.25;
  /// Step of the light keys (azimuth of the first camera light), degrees.
  static constexpr double LightAzimuthStep = 15.0;
  /// Interactor's DesiredUpdateRate (while dragging) and StillUpdateRate.
  static constexpr double DesiredUpdateRate = 10.0;
  static constexpr double StillUpdateRate = 0.001;

  /**
   * `mapper` renders `volume` in `renderer`; `doMapper` is the same mapper
   * when it is a vtkDirectionalOcclusionVolumeMapper, else nullptr.
   * `scalarRange` and `spacing` (smallest voxel spacing) rebuild presets;
   * `presetName` is the preset the volume's property starts with (empty:
   * dovr::DefaultPresetName(scalarRange)).
   */
  Viewer(vtkRenderer* renderer, vtkVolume* volume, vtkVolumeMapper* mapper,
    vtkDirectionalOcclusionVolumeMapper* doMapper, const double scalarRange[2], double spacing,
    const std::string& presetName = std::string());
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /**
   * Installs the interaction style, the update rates, the text overlay, the
   * frame timer and one clipping-plane widget (through the volume's centre,
   * normal +y) on `interactor`, whose render window holds the renderer.
   * Call once.
   */
  void SetUp(vtkRenderWindowInteractor* interactor);

  /**
   * Acts on one key, named by its X keysym ("comma", "bracketleft", "n", ...)
   * or its character (",", "["). Does not render. Returns whether the key is
   * one of the viewer's (also when it does not apply to this mapper).
   */
  bool HandleKey(const std::string& keySym);

  /// Adds a clipping-plane widget; false (and a message) at the maximum.
  bool AddPlaneWidget();
  /// Removes the last clipping-plane widget; false when there is none.
  bool RemovePlaneWidget();

  /// Number of clipping-plane widgets (each is one clipping plane of the mapper).
  int GetNumberOfPlaneWidgets() const;
  /// Widget `i`, or nullptr.
  vtkImplicitPlaneWidget2* GetPlaneWidget(int i) const;
  /// Mapper's clipping plane that widget `i` drives, or nullptr.
  vtkPlane* GetWidgetPlane(int i) const;

  /// Current transfer-function preset.
  const std::string& GetPresetName() const;
  /**
   * Whether the light keys have a light to turn: the renderer's first
   * switched-on camera light (--light-azimuth), or the one the first key
   * press puts in place of the automatic headlight. With it, its azimuth and
   * elevation (degrees, as vtkLight::SetDirectionAngle takes them).
   */
  bool GetLightDirection(double& azimuth, double& elevation) const;
  /**
   * Status text of the overlay, two lines: the last frame's milliseconds,
   * the preset and the number of plane widgets; the cone angle and occlusion
   * mode, and the full-quality sample distance followed by "xF" when the
   * last frame spread its slices F times (level of detail while dragging).
   */
  std::string GetStatusText() const;
  /// One-line key summary shown at the top of the window.
  static const char* GetHelpLine();
  /// Key list printed by 'h'.
  static const char* GetHelpText();
  /// Duration of the last render in milliseconds (0 before the first).
  double GetLastFrameMilliseconds() const;

  /// Shows or hides the two text lines (on by default).
  void SetTextVisibility(bool visible);
  bool GetTextVisibility() const;

  /// The installed interaction style (after SetUp).
  vtkInteractorStyle* GetInteractorStyle() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace dovr

#endif
