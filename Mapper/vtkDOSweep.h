/**
 * @class vtkDOSweep
 * @brief One frame's pass loop: groups of slices front to back, the
 * occlusion updates of each group, then its eye pass, until the slices run
 * out or no ray is left open.
 *
 * For each group of slices the occlusion passes (one per update of
 * Settings::OcclusionStride slices) write each slice's visibility into the
 * stack, and one eye pass composites the group (docs/algorithm.md). Between
 * groups, with early ray termination on, an occlusion query over the
 * open-ray test program counts the rays still open; none ends the sweep.
 * The sweep picks the programs' features, binds the textures, and sets both
 * passes' uniforms; each vtkDOVolumeInput sets its own.
 */

#ifndef vtkDOSweep_h
#define vtkDOSweep_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOLimits.h"                    // for MaximumNumberOfLights
#include "vtkDOShaderPrograms.h"            // for vtkDOShaderPrograms::Quad
#include "vtkDOShaderSource.h"              // for SliceFeatures
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDOBlendParameters;
class vtkDOConeKernel;
class vtkDOLightVisibility;
class vtkDOOcclusionBuffers;
class vtkDOSliceGeometry;
class vtkDOVolumeInput;
class vtkOpenGLRenderWindow;
class vtkPlaneCollection;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;
struct vtkDORenderStatistics;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOSweep : public vtkObject
{
public:
  static vtkDOSweep* New();
  vtkTypeMacro(vtkDOSweep, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What the mapper decided for this frame.
  struct Settings
  {
    bool Occlusion = true;            ///< occlusion passes run
    bool DirectionalOcclusion = true; ///< else V = 1 (no view occlusion either)
    double ConeAngle = 0.0;           ///< radians
    int KernelTaps = 8;               ///< disk taps (level of detail applied)
    int LineDirections = 0;           ///< > 0: straight lines
    int OcclusionStride = 1;          ///< slices per occlusion update
    int OcclusionFactor = 1;          ///< pixels per occlusion texel
    bool PrefilteredExtinction = false;
    int NearField = 0; ///< slabs in front of a sample the eye pass adds (whole updates, <= 4)
    bool Preintegration = false; ///< pre-integrated slabs where the volume allows
    bool EarlyRayTermination = true;
    bool EmptySpaceSkipping = true; ///< rays jump over empty blocks
    bool AlignedVolumes = false;
    /// Independent components mixed as vtkGPUVolumeRayCastMapper does (else
    /// by extinction).
    bool OpacityWeightedComponents = true;
    /// Shading normals from the gradient of the opacity, not of the scalars
    /// (vtkVolumeMapper::ComputeNormalFromOpacity).
    bool NormalFromOpacity = false;
    bool Jitter = true;
    vtkPlaneCollection* ClippingPlanes = nullptr;
    bool Cropping = false;
    const double* CroppingPlanes = nullptr; ///< world xmin, xmax, ... (Cropping)
    int CroppingFlags = 0;
    int TextureUnits = 16; ///< of the context
    /// Per slice, whether an occupied block reaches its slab; null: all do.
    /// Straight-line updates over slabs empty everywhere only shift the
    /// lines (shifts add up), and groups with nothing to composite need no
    /// eye pass: both are skipped.
    const std::vector<unsigned char>* OccupiedSlices = nullptr;
    /// The blend mode and what it needs (composite when null); any other
    /// mode runs no occlusion passes and one eye pass over all slices.
    const vtkDOBlendParameters* Blend = nullptr;
    /// RenderToImage: the eye passes also record each ray's first sample
    /// with opacity (the buffers need their first-hit targets).
    bool FirstHit = false;
    /// Occlusion toward the lights (docs/lights.md): the first
    /// ShadowingLights switched-on lights cast it (-1: all, 0: none), each
    /// headlight over the eye cone, the others through a visibility volume
    /// (vtkDOLightVisibility) of LightDirections directions in a cone of
    /// LightConeAngle, one texel per LightVolumeSampleDistance voxels.
    int ShadowingLights = 0;
    double LightConeAngle = 0.0; ///< radians
    int LightDirections = 8;
    double LightVolumeSampleDistance = 1.0;
    /// The box of the volumes' occupied blocks (frame texture coordinates,
    /// min xyz then max xyz), or null: the lights' volumes need cover no more.
    const double* ContentBox = nullptr;
    /// Straight lines shared between processes (vtkDODistributedOcclusion):
    /// lines are named by where they cross the update at this eye depth,
    /// the same on every process.
    double LineReferenceDepth = 0.0;
    /// Only the occlusion updates, without the near field's lag: the state
    /// left holds this piece's own occlusion per line (GetStateBuffer).
    bool OcclusionOnly = false;
    /// F_k of the pieces in front (LineDirections / 4 textures of the
    /// occlusion buffers' size), or null.
    vtkTextureObject* const* IncomingLines = nullptr;
  };

  /**
   * Draws the frame into `buffers`; returns the eye buffer (0 or 1) that
   * holds the result, -1 (with an error) when the frame cannot be drawn.
   * Shading follows the first volume's property and the renderer's lights.
   */
  int Run(vtkRenderer* renderer, vtkOpenGLRenderWindow* context, vtkDOSliceGeometry* geometry,
    const std::vector<vtkDOVolumeInput*>& volumes, vtkDOOcclusionBuffers* buffers,
    vtkDOShaderPrograms* programs, const Settings& settings, vtkDORenderStatistics& statistics);

  void ReleaseGraphicsResources(vtkWindow* window);

  ///@{
  /**
   * After Run with straight lines: the occlusion buffer set holding the
   * last update's line states, whether any update ran, and the lines'
   * shift from the reference update to it (x, y per direction, occlusion
   * texels): the line through texel p there crosses the reference update
   * at p + shift.
   */
  int GetStateBuffer() const { return this->OcclusionRead; }
  bool GetStateWritten() const { return this->StateWritten; }
  const std::vector<double>& GetStateShifts() const { return this->StateShifts; }
  /// The same at the sweep's first update (its own shift included).
  const std::vector<double>& GetFirstShifts() const { return this->FirstShifts; }
  /// The occlusion rectangle of the last Run (x, y, width, height texels).
  const std::array<int, 4>& GetCoarseRect() const { return this->CoarseRect; }
  ///@}

protected:
  vtkDOSweep();
  ~vtkDOSweep() override;

private:
  vtkDOSweep(const vtkDOSweep&) = delete;
  void operator=(const vtkDOSweep&) = delete;

  using Quad = vtkDOShaderPrograms::Quad;

  /// The renderer's switched-on lights in eye space, as the eye pass's
  /// uniforms take them (vtkOpenGLGPUVolumeRayCastMapper's light model).
  struct EyeLights
  {
    static constexpr int Most = vtkDOLimits::MaximumNumberOfLights;
    int Count = 0;
    bool Positional = false;          // some light has a position (DOVR_POSITIONAL_LIGHTS)
    float Directions[Most][3] = {};   // toward the light
    float Colors[Most][3] = {};       // diffuse colour * intensity
    float Speculars[Most][3] = {};    // specular colour * intensity
    float Positions[Most][4] = {};    // w 1: positional
    float Spots[Most][4] = {};        // axis from the light; w: cos(cone), -2 none
    float Attenuations[Most][4] = {}; // constant, linear, quadratic; w: exponent
    // Occlusion toward the lights (Settings::ShadowingLights).
    static constexpr int MostSlots = vtkDOLimits::MaximumNumberOfShadowingLights;
    bool Casting = false;                  // some light casts occlusion
    int Slot[Most] = {};                   // its visibility volume, -1: the eye cone's V
    int Slots = 0;                         // lights with a visibility volume
    float EyeCastColor[3] = {};            // Shade off: casting lights' colours without a volume
    float SlotColors[Most][3] = {};        // Shade off: each volume's light's colour
    double SlotToLight[MostSlots][3] = {}; // world, toward each volume's light
  };
  /// Fills Lights from the renderer for this frame. VTK's "default lighting"
  /// (one switched-on headlight of intensity 1) is a point light at the camera.
  void GatherLights(vtkRenderer* renderer);
  /// Whether the frame casts occlusion toward its lights at all.
  bool LightsMayCast() const;
  /// Fills the visibility volumes whose light, cone or content changed.
  bool FillLightVolumes(bool gradient);
  void SetLightUniforms(vtkShaderProgram* program);

  bool SelectFeatures(vtkRenderer* renderer, vtkVolumeProperty* property);
  bool BindPrograms();
  bool BindTextures();
  void SetCommonUniforms(vtkShaderProgram* program, bool gradient);
  void SetEyeUniforms(vtkShaderProgram* program, bool gradient);
  void SetShadingUniforms(vtkRenderer* renderer, vtkShaderProgram* program);
  void SetOcclusionUniforms(vtkShaderProgram* program, bool gradient);
  void SetPatch(vtkShaderProgram* program, int slice, const std::array<double, 4>* pixels);
  void RunOcclusionUpdates(int first, int count);
  /// Whether any slice of [first, last] (clamped to the sweep) is occupied.
  bool AnyOccupied(int first, int last) const;
  void RunEyePass(int first, int count);
  bool AnyRayOpen(int next);

  // This frame (valid during Run).
  vtkOpenGLRenderWindow* Context = nullptr;
  vtkDOSliceGeometry* Geometry = nullptr;
  const std::vector<vtkDOVolumeInput*>* Volumes = nullptr;
  vtkDOOcclusionBuffers* Buffers = nullptr;
  vtkDOShaderPrograms* Programs = nullptr;
  vtkDORenderStatistics* Statistics = nullptr;
  Settings Frame;
  vtkDOShaderSource::SliceFeatures Features;
  std::vector<float> ClipPlanes;
  std::vector<vtkTextureObject*> Textures;
  Quad* OcclusionQuad = nullptr;
  Quad* EyeQuad = nullptr;
  Quad* OpenRayQuad = nullptr;
  std::array<int, 4> CoarseRect = { { 0, 0, 0, 0 } };
  std::array<double, 4> CoarsePixels = { { 0, 0, 0, 0 } };
  int OcclusionRead = 0;
  int EyeRead = 0;
  std::vector<float> SkippedOffsets; // line offsets of the updates skipped since the last drawn
  double LineShift = 0.0;            // lines' shift since the reference update, per unit offset
  std::vector<double> StateShifts;   // LineShift of the last update drawn, per direction (texels)
  std::vector<double> FirstShifts;   // LineShift at the first update, per direction (texels)
  bool StateWritten = false;
  /// Sideways move, in occlusion texels per unit of a direction's offset,
  /// of the update whose first slice lies at `depth`.
  double UpdateShift(double depth) const;
  /// LineShift before the sweep's first update.
  double ShiftBeforeFirstUpdate() const;
  /// Whether this Run's lines are shared with other processes (the own
  /// lines, or the pieces in front read): only then are lines named.
  bool SharesLines() const;
  std::vector<float> IncomingOffsets; // StateShifts in texture units, for the shader
  EyeLights Lights;                   // this frame's, with Shade on

  vtkNew<vtkDOConeKernel> Kernel;
  vtkNew<vtkDOConeKernel> LightKernel;
  vtkNew<vtkDOLightVisibility> LightVolumes;
  std::array<double, 16>
    LightTransforms[EyeLights::MostSlots] = {}; // frame texture -> each volume's
  unsigned int OpenRayQuery = 0;
  vtkOpenGLRenderWindow* QueryContext = nullptr;
  bool WarnedShadowingLights = false; // more casting lights than visibility volumes
};

#endif
