/**
 * @class vtkDOShaderSource
 * @brief The complete GLSL of each program the mapper can ask for, as text:
 * what a feature set selects, and how the GLSL files of Shaders/ are put together.
 *
 * The pass shaders (Shaders/vtkDOOcclusionFS.glsl, vtkDOEyeFS.glsl, both
 * including vtkDOCommon.glsl, which holds vtkDOVolume.glsl once per volume)
 * are specialised with #defines, so a frame without shading, clipping or
 * occlusion runs none of that code. What the GLSL repeats once per volume,
 * brick, line-state target or draw buffer is written once in the .glsl files
 * as a line
 *
 *     //DOVR::Repeat<X> text with @X@
 *
 * which becomes one copy of the text per index, over a range set here from
 * vtkDOLimits (X is V: volumes, B: bricks after the first, L: line-state
 * targets, O: draw buffers, H: the eye pass's first-hit output, S: lights with
 * a visibility volume). The sources come out final, with the version
 * line and the fragment outputs VTK's shader cache would add, so what a test
 * hands to a GLSL validator is what the mapper compiles. No OpenGL needed.
 */

#ifndef vtkDOShaderSource_h
#define vtkDOShaderSource_h

#include "dovrDirectionalOcclusionModule.h" // for export macro

#include <string> // for std::string
#include <vector> // for std::vector

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOShaderSource
{
public:
  /// How one volume of the sweep is classified (vtkDOVolume.glsl).
  struct VolumeFeatures
  {
    int Components = 1;           // 1 to 4
    bool Independent = false;     // components classified apart
    bool OpacityWeighted = false; // independent components mixed as VTK's ray caster does
    bool GradientOpacity = false;
    bool TransferFunction2D = false;
    bool Preintegrated = false;        // slabs classified from the scalars at both ends
    bool LabelMap = false;             // a label-map mask selects per voxel its label's functions
    bool LabelGradientOpacity = false; // some label has a gradient opacity function
  };

  /// What one pass program must do. Projection and jittering are uniforms
  /// (a branch per pixel, not per sample, costs nothing measurable), so they
  /// select no variant.
  struct SliceFeatures
  {
    std::vector<VolumeFeatures> Volumes = std::vector<VolumeFeatures>(1);
    bool Occlusion = true;
    int KernelTaps = 8;
    int OcclusionStride = 1;
    int LineDirections = 0;     // > 0: straight-line occlusion with this many directions
    bool IncomingLines = false; // straight lines: occlusion from other processes' pieces
    bool PrefilteredExtinction = false;
    bool Shade = false;
    bool PositionalLights = false;  // Shade: some light is positional (per-sample direction)
    bool NormalFromOpacity = false; // Shade: normals from the opacity's gradient
    int ClipPlanes = 0;
    bool Cropping = false;
    bool ViewOcclusion = false; // ConeAngle 0: V from the eye pass's own opacity
    bool EmptySpaceSkipping = true;
    bool OpenRayTest = false;    // the eye pass as the "is any ray still open" query
    int Bricks = 1;              // > 1: the volume is a grid of this many brick textures
    bool AlignedVolumes = false; // several volumes on one grid and placement
    int NearField = 0;           // eye pass: slabs of full-resolution near field (0: none)
    int Blend = 0;               // vtkVolumeMapper's blend mode: composite, maximum ... isosurface
    int IsoValues = 0; // isosurface blend: how many values (1 to MaximumNumberOfIsoValues)
    bool FirstHit =
      false; // eye pass: also the depth of the ray's first opaque sample (RenderToImage)
    /// Eye pass: lights with a visibility volume of their own (0 to
    /// vtkDOLimits::MaximumNumberOfShadowingLights; docs/lights.md).
    int ShadowingLights = 0;
    /// Eye pass: some light casts occlusion, so the emission is the casting
    /// lights' (their colours; without a visibility volume, a headlight's is V_eye).
    bool CastingLights = false;

    /// Whether some volume needs gradients for its classification.
    bool ClassifiesByGradient() const;
    /// Line-state targets (straight lines) or 1 (the disk's occlusion).
    int StateTargets() const;
  };

  /// The two sources of one program and how many fragment outputs it writes.
  struct Program
  {
    std::string Vertex;
    std::string Fragment;
    int Outputs = 1;
    /// Empty when the sources are good; else why the features were refused.
    std::string Error;
  };

  /**
   * What one pass program is made from: its template, the features that
   * matter to it, and a key (the pass and its #defines, which settle every
   * line of the source), so that a cache can find a compiled program
   * without putting its source together every frame.
   */
  struct Request
  {
    const char* Source = nullptr;
    SliceFeatures Features;
    std::string Key;
    /// Empty when the features are good; else why they were refused.
    std::string Error;
  };

  /// The occlusion update for `features` (shading and the eye pass's
  /// options do not matter to it).
  static Request OcclusionRequest(const SliceFeatures& features);

  /// One layer of a light's visibility volume (Shaders/vtkDOLightFS.glsl)
  /// with `directions` cone directions: the volumes' classification,
  /// clipping and cropping of `features`, nothing of the sweep's.
  static Request LightRequest(const SliceFeatures& features, int directions);

  /// The eye pass (or its open-ray test) for `features` (the occlusion
  /// update's options do not matter to it).
  static Request EyeRequest(const SliceFeatures& features);

  /// The sources of a request (with its error when it was refused).
  static Program Build(const Request& request);

  ///@{
  /// Build(OcclusionRequest(features)) and Build(EyeRequest(features)).
  static Program OcclusionPass(const SliceFeatures& features);
  static Program EyePass(const SliceFeatures& features);
  static Program LightPass(const SliceFeatures& features, int directions);
  ///@}

  /// The program that puts the eye buffer over the framebuffer.
  static Program Composite();

  /// The version line the sources declare (GLSL 1.50, OpenGL 3.2 core).
  static const char* Version() { return "#version 150\n"; }

private:
  static Request MakeRequest(const char* name, const char* source, const SliceFeatures& features);
  static std::string Defines(const SliceFeatures& features);
  static std::string Check(const SliceFeatures& features);
};

#endif
// VTK-HeaderTest-Exclude: vtkDOShaderSource.h
