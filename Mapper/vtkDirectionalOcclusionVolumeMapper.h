/**
 * @class vtkDirectionalOcclusionVolumeMapper
 * @brief Slice-based directional-occlusion volume mapper (Schott et al. 2009).
 *
 * Renders vtkImageData point scalars with view-aligned slices drawn front to
 * back. Beside the usual eye buffer, an occlusion buffer is carried from slice to
 * slice and blurred by a cone kernel, so every sample is lit by the average
 * transmittance toward the viewer over a cone of half-angle ConeAngle
 * (docs/model.md sections 1-2, docs/shading.md). With DirectionalOcclusion off the mapper
 * performs plain emission-absorption compositing. Render orchestrates: each
 * input port's vtkDOVolumeInput brings its resources up to date,
 * vtkDOSliceGeometry lays out the slices, vtkDOSweep draws the passes into
 * vtkDOOcclusionBuffers, and the result is composited over the framebuffer.
 * TimeToDraw holds the last render's seconds, as VTK's level-of-detail
 * machinery expects.
 *
 * The mapper honours what VTK pipelines already set: point or cell scalars
 * (cell values sit at the cells' centres, over the box of those centres),
 * ghost arrays and vtkUniformGrid blanking (as VTK's mapper, a voxel with a
 * ghost flag on its point or first cell is not drawn; vtkDOInputAdaptor),
 * vtkVolumeProperty colour,
 * scalar opacity (with ScalarOpacityUnitDistance) and gradient opacity transfer
 * functions, 2D transfer functions (TF_2D, scalar against gradient magnitude,
 * for single-component input), 1 to 4 components with IndependentComponents
 * on (each with its own functions and ComponentWeight) or off (2 components:
 * colour, opacity; 4: RGB, opacity), nearest/linear interpolation, Shade with
 * the Phong coefficients, the clipping planes of vtkAbstractMapper, the
 * cropping regions of vtkVolumeMapper, the vtkVolume's matrix and opaque
 * geometry already drawn in the renderer (the volume stops at the scene's
 * depth buffer). Rendered through a vtkDirectionalOcclusionMultiVolume, the
 * inputs of ports 0 to MaximumNumberOfVolumes - 1 are sampled on the same
 * slices, so overlapping volumes occlude and shadow each other.
 *
 * Every blend mode of vtkVolumeMapper renders, the others as
 * vtkOpenGLGPUVolumeRayCastMapper defines them, for one volume with a 1D
 * transfer function (vtkDOBlendParameters.h): maximum and minimum intensity
 * (the transfer functions at the extreme sample), average (of opacity *
 * scalar over the samples within AverageIPScalarRange) and additive (the sum
 * of opacity * scalar per ScalarOpacityUnitDistance), all without early ray
 * termination; isosurfaces (vtkVolumeProperty::GetIsoSurfaceValues(), at
 * most 16, each crossing composited with the transfer functions' colour and
 * opacity at its value, shaded with Shade); slice (the volume where the ray
 * meets the property's SliceFunction, a vtkPlane). Directional occlusion
 * applies where the model defines it, the composite, and on isosurfaces,
 * which occlude as surfaces that let 1 - opacity through (no near field,
 * no pre-integration there); the projections and the slice have no light
 * transport to occlude (a maximum is not an integral along the ray), so they
 * ignore DirectionalOcclusion. Empty-space skipping stays on where a
 * transparent sample changes nothing (composite, additive, isosurfaces,
 * slice) and is off for maximum, minimum and average, where it counts.
 * With RenderToImage on (vtkGPUVolumeRayCastMapper's API) a render leaves
 * the window alone and makes a colour and a depth image of the viewport
 * instead (GetColorImage, GetDepthImage, ClampDepthToBackface,
 * DepthImageScalarType); the depth takes one more eye-buffer target, made
 * only then.
 * The mapper does not take part in the renderer's depth peeling of volumes
 * (UseDepthPeelingForVolumes with translucent geometry in the scene): there it
 * draws nothing and warns once; with that option off, the volume is drawn
 * after the translucent geometry.
 *
 * A render that uploads a volume (new or modified scalars) reports it as a
 * vtkAlgorithm does: StartEvent, ProgressEvent with a double* rising from 0 to
 * exactly 1 over the finite range, the float 3D texture (sent in slabs of
 * z-slices), the empty-space grid and the extinction volume, then EndEvent
 * (vtkDOUploadProgress.h); renders without an upload fire none of them.
 */

#ifndef vtkDirectionalOcclusionVolumeMapper_h
#define vtkDirectionalOcclusionVolumeMapper_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOLimits.h"                    // for the limits
#include "vtkDORenderStatistics.h"          // for vtkDORenderStatistics
#include "vtkNew.h"                         // for vtkNew
#include "vtkSmartPointer.h"                // for vtkSmartPointer
#include "vtkWeakPointer.h"                 // for vtkWeakPointer

#include "vtkVolumeMapper.h"

#include <array>  // for std::array
#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkDataArray;
class vtkDODistributedOcclusion;
class vtkDOBlendParameters;
class vtkDOInputAdaptor;
class vtkDOOcclusionBuffers;
class vtkDOShaderPrograms;
class vtkDOSliceGeometry;
class vtkDOSweep;
class vtkDOVolumeInput;
class vtkImageData;
class vtkInformation;
class vtkMultiProcessController;
class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkVolumeProperty;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDirectionalOcclusionVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkDirectionalOcclusionVolumeMapper* New();
  vtkTypeMacro(vtkDirectionalOcclusionVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Half-angle, in degrees, of the cone toward the viewer over which the
   * occlusion is averaged. Range [0, 89]; default 30. 0 gives hard
   * occlusion along the view ray only; near 90 the cone's disk is far wider
   * than the image, whose border then stands for what lies beyond it.
   */
  vtkSetClampMacro(ConeAngle, double, 0.0, 89.0);
  vtkGetMacro(ConeAngle, double);
  ///@}

  ///@{
  /**
   * How many of the renderer's switched-on lights, in its order, cast
   * directional occlusion toward themselves (docs/lights.md). Range [-1, 6]:
   * 0 (default) none, the model as it was: every light's terms and the
   * ambient term get the eye cone's visibility; N the first N; -1 all. A
   * casting headlight keeps the eye cone (its light is at the eye); every
   * other casting light gets a visibility volume of its own, lit over a cone
   * of LightConeAngle around the direction toward it, at most
   * vtkDOLimits::MaximumNumberOfShadowingLights (4) of them (further ones
   * fall back to the eye cone, with a warning). A positional light's
   * direction is taken from the volumes' centre. Only the composite and
   * isosurface blends occlude.
   */
  vtkSetClampMacro(ShadowingLights, int, -1, 6);
  vtkGetMacro(ShadowingLights, int);
  ///@}

  ///@{
  /**
   * Half-angle, in degrees, of the cone around the direction toward each
   * shadowing light (not a headlight, which keeps ConeAngle): 0 gives hard
   * shadows, wider cones softer ones. Range [0, 60]; default 30.
   */
  vtkSetClampMacro(LightConeAngle, double, 0.0, 60.0);
  vtkGetMacro(LightConeAngle, double);
  ///@}

  ///@{
  /**
   * Cone directions per shadowing light, each followed along a straight line
   * through its visibility volume; rounded up to a multiple of 4. Range
   * [4, 16]; default 8.
   */
  vtkSetClampMacro(LightDirections, int, 4, 16);
  vtkGetMacro(LightDirections, int);
  ///@}

  ///@{
  /**
   * Voxels of the (first) volume per texel of a light's visibility volume,
   * along each axis. Range [0.5, 8]; default 0.75 (on the CT head as close
   * to the reference as the eye cone's defaults; 1 is 2.4 times cheaper to
   * fill and 1.6 times the error, docs/lights.md). Larger is faster and
   * blurs the shadows. Interactive level of detail (AutoAdjustSampleDistances)
   * multiplies it by its factor. Volumes stay within 512 texels an axis and
   * 32 Mi texels in all (coarser if need be).
   */
  vtkSetClampMacro(LightVolumeSampleDistance, double, 0.5, 8.0);
  vtkGetMacro(LightVolumeSampleDistance, double);
  ///@}

  ///@{
  /**
   * Distance between two slices, in world units. Range [0, 1e30]; default 0,
   * which derives it from the input: the smallest voxel spacing in world
   * coordinates (the volume's matrix included).
   */
  vtkSetClampMacro(SampleDistance, double, 0.0, 1.0e30);
  vtkGetMacro(SampleDistance, double);
  ///@}

  /// How the occlusion follows the cone (SetOcclusionMode).
  enum OcclusionModes
  {
    /// Schott et al.'s recursive blur: each update averages the previous
    /// occlusion over the cone's disk. Paths zig-zag, so the spread grows like
    /// the square root of the depth; a bias no refinement removes.
    DISK_BLUR = 0,
    /// One transmittance per cone direction, each followed along its own
    /// straight line (shifted per update along its direction): converges to
    /// the model's cone integral as slices and directions increase.
    STRAIGHT_LINES = 1
  };

  ///@{
  /**
   * The occlusion mode, STRAIGHT_LINES (default) or DISK_BLUR (the paper's
   * update, the default before issue 12: faster by a little, biased); see
   * OcclusionModes, docs/shading.md and docs/accuracy.md.
   */
  vtkSetClampMacro(OcclusionMode, int, DISK_BLUR, STRAIGHT_LINES);
  vtkGetMacro(OcclusionMode, int);
  void SetOcclusionModeToDiskBlur() { this->SetOcclusionMode(DISK_BLUR); }
  void SetOcclusionModeToStraightLines() { this->SetOcclusionMode(STRAIGHT_LINES); }
  ///@}

  ///@{
  /**
   * DISK_BLUR: taps of the cone kernel read by each occlusion update, spread
   * uniformly over the projected disk. STRAIGHT_LINES: cone directions of
   * equal solid angle, rounded up to a multiple of 4 and at most 16 (each
   * takes one fetch per update and a quarter of an RGBA32F buffer).
   * Range [1, 64]; default 8.
   */
  vtkSetClampMacro(KernelSamples, int, 1, 64);
  vtkGetMacro(KernelSamples, int);
  ///@}

  ///@{
  /**
   * Distance in pixels between two samples of the occlusion buffers, which
   * hold the cone-blurred transmittance at 1/N of the viewport's resolution
   * in each direction. Range [0, 8]; default 0: automatic, an occlusion
   * texel about 2.5 voxels wide at the volume's centre (1 to 8 pixels; 4 for
   * a 256^2 CT head filling a 512^2 window), so the occlusion follows the
   * data's resolution rather than the window's. The occlusion is smooth
   * away from the sample (a cone average), so it is computed coarser than
   * the image, which the eye pass samples at every pixel with bilinear
   * interpolation of the occlusion; near the sample the near field
   * (NearFieldSlices) takes over at full resolution. GetLastRenderStatistics()
   * says what was used.
   */
  vtkSetClampMacro(OcclusionImageSampleDistance, int, 0, 8);
  vtkGetMacro(OcclusionImageSampleDistance, int);
  ///@}

  ///@{
  /**
   * Whether the occlusion passes read the extinction averaged over 2^3
   * voxels when OcclusionImageSampleDistance is above 1. On by default. It
   * keeps thin layers from aliasing into stripes (the CT's skin) but smears
   * layers about a voxel thick (docs/accuracy.md, error budget); off, the
   * occlusion passes point-sample the volume as at full resolution.
   */
  vtkSetMacro(PrefilterOcclusionExtinction, bool);
  vtkGetMacro(PrefilterOcclusionExtinction, bool);
  vtkBooleanMacro(PrefilterOcclusionExtinction, bool);
  ///@}

  ///@{
  /**
   * Slabs in front of each sample whose occlusion the eye pass adds itself,
   * at full resolution along the pixel's own ray; the occlusion buffers
   * then carry only what lies farther in front (the far field), which is
   * smooth enough for their coarse resolution. Straight-line transmittance
   * is a product along the line, so the split is exact but for the near
   * field's short lines following the ray (docs/model.md section 2.5). It
   * spans whole occlusion updates (SlicesPerOcclusionUpdate), at most four.
   * Range [-1, 32]; default 0: off; -1: automatic, as many slabs as an
   * occlusion texel is wide at the volume's centre, none at full occlusion
   * resolution. Off by default for its cost: on the CT head at 512^2 the
   * automatic near field takes RMSE from 0.016 to 0.014 for about 20% more
   * time per frame on llvmpipe (docs/accuracy.md).
   */
  vtkSetClampMacro(NearFieldSlices, int, -1, 32);
  vtkGetMacro(NearFieldSlices, int);
  ///@}

  ///@{
  /**
   * Pre-integrated classification (Engel, Kraus and Ertl 2001) in the eye
   * pass: each slab's colour and opacity are the means over the scalars
   * between its front and back, read from a 2D table, instead of the value
   * at its middle, so thin layers (a CT's skin) need far fewer slices. Used
   * for one input of one component with a 1D transfer function and no
   * gradient opacity; other inputs classify at the slab's middle.
   */
  vtkSetMacro(PreIntegration, bool);
  vtkGetMacro(PreIntegration, bool);
  vtkBooleanMacro(PreIntegration, bool);
  ///@}

  ///@{
  /**
   * Slices one occlusion update spans. The cone blur runs once per update,
   * with the disk the cone has at that distance; within an update each pixel
   * attenuates along its own ray, slice by slice, and the visibility of every
   * slice is kept. 1 is Schott et al.'s update, once per slice. Range [1, 7];
   * default 4; STRAIGHT_LINES with D directions allows at most 8 - D/4. Larger
   * strides cost fewer passes.
   */
  vtkSetClampMacro(SlicesPerOcclusionUpdate, int, 1, 7);
  vtkGetMacro(SlicesPerOcclusionUpdate, int);
  ///@}

  ///@{
  /**
   * Number of consecutive slices one eye pass composites. The occlusion
   * passes of those slices run first, one per slice, and store each slice's
   * visibility in a stack of this many layers (rounded up to a multiple of
   * SlicesPerOcclusionUpdate, and lowered so the stack stays under 64 MiB).
   * Range [1, 256]; default 128. Larger groups cost more memory and fewer
   * eye passes.
   */
  vtkSetClampMacro(SlicesPerPass, int, 1, 256);
  vtkGetMacro(SlicesPerPass, int);
  ///@}

  ///@{
  /**
   * Upper bound on the number of slices of one frame, which guards against
   * a tiny SampleDistance on a large volume. Range [1, 16384]; default 4096.
   * When the bound is hit the slices are spread evenly and a warning is printed
   * once.
   */
  vtkSetClampMacro(MaximumNumberOfSlices, int, 1, 16384);
  vtkGetMacro(MaximumNumberOfSlices, int);
  ///@}

  ///@{
  /**
   * Directional occlusion on (default) or off. Off gives plain
   * emission-absorption compositing, V == 1 everywhere.
   */
  vtkSetMacro(DirectionalOcclusion, bool);
  vtkGetMacro(DirectionalOcclusion, bool);
  vtkBooleanMacro(DirectionalOcclusion, bool);
  ///@}

  ///@{
  /**
   * Each pixel samples its slabs at a fixed offset of its own (interleaved
   * gradient noise), which turns the wood-grain rings that thin layers show
   * under slicing into fine, stable noise. On by default; the same frame still
   * renders identically every time.
   */
  vtkSetMacro(UseJittering, bool);
  vtkGetMacro(UseJittering, bool);
  vtkBooleanMacro(UseJittering, bool);
  ///@}

  ///@{
  /**
   * When on, each render reads the volume's linear, premultiplied float RGBA
   * (before it is composited over the framebuffer) back into FloatImage.
   * Off by default: the read-back stalls the pipeline.
   */
  vtkSetMacro(CaptureFloatImage, bool);
  vtkGetMacro(CaptureFloatImage, bool);
  vtkBooleanMacro(CaptureFloatImage, bool);
  ///@}

  /**
   * The last captured float image: 4 components (premultiplied RGB, alpha),
   * one tuple per pixel of the renderer's viewport, rows bottom to top. Empty
   * until a render with CaptureFloatImage on.
   */
  vtkImageData* GetFloatImage();

  ///@{
  /**
   * vtkGPUVolumeRayCastMapper's RenderToImage: when on, a render draws
   * nothing into the render window (the scene's depth is still read, so
   * the volume stops at opaque geometry) and instead makes a colour and a
   * depth image of the renderer's viewport, fetched with GetColorImage()
   * and GetDepthImage(). Off by default. The images ignore the other props
   * and the background, as VTK's: the colour image is the volume over a
   * transparent white background. Each render with it on reads both
   * images back, which stalls the pipeline.
   */
  vtkSetMacro(RenderToImage, vtkTypeBool);
  vtkGetMacro(RenderToImage, vtkTypeBool);
  vtkBooleanMacro(RenderToImage, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The scalar type of the depth image: VTK_FLOAT (default), or
   * VTK_UNSIGNED_CHAR or VTK_UNSIGNED_SHORT, the depth scaled to their
   * whole range (as a normalised texture of that type holds it). Other
   * types are refused with an error. Applies from the next render.
   */
  void SetDepthImageScalarType(int type);
  vtkGetMacro(DepthImageScalarType, int);
  void SetDepthImageScalarTypeToUnsignedChar();
  void SetDepthImageScalarTypeToUnsignedShort();
  void SetDepthImageScalarTypeToFloat();
  ///@}

  ///@{
  /**
   * RenderToImage: where no sample of a pixel's ray has opacity, the depth
   * image holds 1 when off (default), or when on, where the ray meets the
   * volume's box (in front of opaque geometry), the depth of its first
   * sample there, SampleDistance behind the box's face toward the viewer
   * (vtkOpenGLGPUVolumeRayCastMapper's shader records its first sample,
   * though its documentation speaks of the back face).
   */
  vtkSetMacro(ClampDepthToBackface, vtkTypeBool);
  vtkGetMacro(ClampDepthToBackface, vtkTypeBool);
  vtkBooleanMacro(ClampDepthToBackface, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The images of the last render with RenderToImage on, deep-copied into
   * `image`: extent [0, width - 1] x [0, height - 1] x [0, 0] of the
   * renderer's viewport in pixels, origin 0, spacing 1, rows bottom to top.
   * GetColorImage: 4 unsigned chars a pixel, the premultiplied colour C and
   * opacity A of the volume as C + (1 - A) (over white) and A.
   * GetDepthImage: one component of DepthImageScalarType, the window depth
   * (in [0, 1], as the depth buffer's) of the ray's first sample with
   * opacity above 0 (composite: a slab's; isosurfaces: the first crossing
   * with opacity; the projections and the slice record none), else as
   * ClampDepthToBackface says. A null `image`, or no such render yet, is an
   * error and leaves `image` as it is.
   */
  void GetColorImage(vtkImageData* image);
  void GetDepthImage(vtkImageData* image);
  ///@}

  /**
   * What the last render did: slices, passes, skipped work, the level of
   * detail, programs compiled, uploads and table builds so far (each
   * happens only when its input changed). See vtkDORenderStatistics.
   */
  const vtkDORenderStatistics& GetLastRenderStatistics() const { return this->Statistics; }

  ///@{
  /**
   * GetLastRenderStatistics() one field at a time, for the wrapped languages
   * (Python), which cannot take the struct: `name` is a field of
   * vtkDORenderStatistics as spelled there ("NumberOfSlices",
   * "SampleDistance", "PreIntegrated", ...; a bool is 0 or 1). An unknown
   * name (or nullptr) is an error and gives NaN.
   * GetNumberOfLastRenderStatistics() and GetLastRenderStatisticName(i) list
   * every field's name in the struct's order (nullptr outside the range).
   */
  double GetLastRenderStatistic(const char* name);
  static int GetNumberOfLastRenderStatistics();
  static const char* GetLastRenderStatisticName(int index);
  ///@}

  ///@{
  /**
   * Largest 3D texture, in MiB, that holds the volume or one brick of it.
   * A volume over this (as 32-bit floats), or longer than the context's
   * GL_MAX_3D_TEXTURE_SIZE along an axis, is split into at most 8 bricks
   * that share their boundary voxels, so the picture has no seams; one that
   * would need more is refused with an error. Range [1, 1048576]; default
   * 512.
   */
  vtkSetClampMacro(BrickMemoryLimit, int, 1, 1048576);
  vtkGetMacro(BrickMemoryLimit, int);
  ///@}

  ///@{
  /**
   * Most GPU memory, in MiB, that this process's volume textures may take
   * (the scalars as 32-bit floats); a volume that needs more is refused with
   * an error naming both, and nothing is drawn. 0 (default) sets no limit.
   * Split over MPI processes (SetController), each process needs only its
   * piece. Range [0, 1048576].
   */
  vtkSetClampMacro(TextureMemoryLimit, int, 0, 1048576);
  vtkGetMacro(TextureMemoryLimit, int);
  ///@}

  ///@{
  /**
   * The processes that each draw one piece of the same image (the input is
   * this process's piece, an extent of the whole image), for occlusion that
   * crosses the pieces (docs/distributed.md). With a controller of more than
   * one process and the straight-line occlusion mode, each frame the
   * processes exchange their pieces' transmittance along every cone
   * direction, so each piece is darkened by the pieces in front of it as one
   * process drawing the whole image would; their images are then meant to be
   * composited in visibility order (ParaView's IceT). Render is then
   * collective: every process must render each frame, an empty piece too.
   * The disk blur, lights casting occlusion (ShadowingLights) and blend
   * modes other than composite are not shared: each piece is then occluded
   * by itself only. nullptr (default): one process, nothing shared.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  ///@{
  /**
   * World bounds of the whole image the processes' pieces make up. With a
   * controller of more than one process, GetBounds reports these instead of
   * this piece's, so every process culls the volume alike: a process whose
   * own piece is out of view or empty must still render to take part in the
   * frame. Unset (default, nullptr or empty bounds, min > max): the piece's
   * bounds.
   */
  void SetWholeBounds(const double bounds[6]);
  const double* GetWholeBounds() const VTK_SIZEHINT(6) { return this->WholeBounds; }
  ///@}

  ///@{
  /**
   * The part of the input this process owns, in the input's point indices
   * (an extent inside the input's): only it is drawn, and the rest of the
   * input is a ghost layer that the interpolation and the gradients read
   * across the pieces' seams. Unset (default, nullptr or an empty extent):
   * all of the input.
   */
  void SetPieceExtent(const int extent[6]);
  const int* GetPieceExtent() const VTK_SIZEHINT(6) { return this->PieceExtent; }
  ///@}

  using Superclass::GetBounds;
  /// The input's bounds, or the whole image's (SetWholeBounds) while shared.
  double* GetBounds() override;

  /**
   * Whether this frame's settings share the occlusion across processes:
   * a controller of more than one process, composite blending, straight
   * lines with a cone wider than 0, and no light casting occlusion.
   */
  bool SharesOcclusion() const;

  ///@{
  /**
   * What a frame skips; each is on by default and can be turned off to
   * measure what it saves (Benchmarks/dovr-skip-bench).
   * - EmptySpaceSkipping: rays jump over 8^3-voxel blocks that the opacity
   *   makes fully transparent (when at least 5% of the blocks are), and
   *   slices cover only the blocks' bounding box.
   * - TightSlicing: the slices' depth range and screen rectangle are cut to
   *   the volume box after clipping planes and cropping.
   * - EarlyRayTermination: a ray stops once its opacity reaches 0.998
   *   (TerminationOpacity), and the sweep stops when no ray of the screen
   *   rectangle is left open: each is either that opaque or meets no
   *   occupied block in the slices still to come (an occlusion query after
   *   each group of slices).
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  vtkSetMacro(TightSlicing, bool);
  vtkGetMacro(TightSlicing, bool);
  vtkBooleanMacro(TightSlicing, bool);
  vtkSetMacro(EarlyRayTermination, bool);
  vtkGetMacro(EarlyRayTermination, bool);
  vtkBooleanMacro(EarlyRayTermination, bool);
  ///@}

  ///@{
  /**
   * Interactive level of detail, as VTK's AutoAdjustSampleDistances: while
   * the render window asks for interactive frame rates (the volume's
   * allocated render time, from vtkRenderWindow::DesiredUpdateRate, is under
   * one second) and the last frame took longer than allocated, slices are
   * spread up to MaximumLODFactor times further apart and the disk blur or
   * straight lines use half their taps; at rest (VTK's still update rate)
   * every frame is at full quality. On by default.
   */
  vtkSetMacro(AutoAdjustSampleDistances, bool);
  vtkGetMacro(AutoAdjustSampleDistances, bool);
  vtkBooleanMacro(AutoAdjustSampleDistances, bool);
  ///@}

  ///@{
  /**
   * Most the slices spread under interactive level of detail. Range [1, 8];
   * default 4.
   */
  vtkSetClampMacro(MaximumLODFactor, double, 1.0, 8.0);
  vtkGetMacro(MaximumLODFactor, double);
  ///@}

  ///@{
  /**
   * A mask on the volume's grid (port 0), as vtkGPUVolumeRayCastMapper's.
   * With MaskType BINARY_MASK the volume is drawn only where the mask is not
   * 0 (its first component; VTK's convention is 255 inside, 0 outside); a
   * sample is left out where no mask voxel around it is non-zero, as VTK's
   * interpolated mask test does. With MaskType LABEL_MAP_MASK (VTK's
   * default) the mask's value at the nearest voxel is a label L: where
   * 1 <= L <= the largest label given a function (vtkVolumeProperty's
   * SetLabelColor, SetLabelScalarOpacity, SetLabelGradientOpacity) the
   * sample takes label L's functions, or the main ones for those L lacks;
   * elsewhere (0 among them) the main functions. As VTK's, a label's
   * opacity is per sample at VTK's sample distance (the smallest voxel
   * spacing in world units), not per ScalarOpacityUnitDistance, and the main
   * gradient opacity does not apply to it. Label maps need single-component
   * input, 1D transfer functions and the composite blend (an error
   * otherwise); the occlusion passes see the same labelled material. The
   * mask must have the volume's dimensions (its cell dimensions for cell
   * scalars).
   */
  void SetMaskInput(vtkImageData* mask);
  vtkImageData* GetMaskInput();
  ///@}

  /// Mask types (SetMaskType), numbered as vtkGPUVolumeRayCastMapper's.
  enum MaskTypes
  {
    BINARY_MASK = 0,
    LABEL_MAP_MASK = 1
  };

  ///@{
  /**
   * The mask's type, BINARY_MASK or LABEL_MAP_MASK (default, as VTK's).
   * Range [0, 1].
   */
  vtkSetClampMacro(MaskType, int, BINARY_MASK, LABEL_MAP_MASK);
  vtkGetMacro(MaskType, int);
  void SetMaskTypeToBinary() { this->SetMaskType(BINARY_MASK); }
  void SetMaskTypeToLabelMap() { this->SetMaskType(LABEL_MAP_MASK); }
  ///@}

  ///@{
  /**
   * As vtkGPUVolumeRayCastMapper's: where a label applies, its colour and
   * per-sample opacity mixed with the main functions' by this weight (1: the
   * label's alone; 0: label maps are ignored). Range [0, 1]; default 1.
   */
  vtkSetClampMacro(MaskBlendFactor, float, 0.0f, 1.0f);
  vtkGetMacro(MaskBlendFactor, float);
  ///@}

  /**
   * As vtkGPUVolumeRayCastMapper's: 1 when `window` is an OpenGL render
   * window (the mapper needs OpenGL 3.2, which VTK's OpenGL2 backend
   * requires anyway), else 0. The property is not needed to decide.
   */
  int IsRenderSupported(vtkRenderWindow* window, vtkVolumeProperty* property);

  ///@{
  /**
   * vtkGPUVolumeRayCastMapper's volumetric-shadow knobs, accepted so that
   * code written for it runs unchanged; they do not change the picture.
   * This mapper's shadows are its directional occlusion toward the viewer
   * (DirectionalOcclusion, ConeAngle), which has no reach or scattering
   * blend to set. GlobalIlluminationReach: range [0, 1], default 0;
   * VolumetricScatteringBlending: range [0, 2], default 0.
   */
  vtkSetClampMacro(GlobalIlluminationReach, float, 0.0f, 1.0f);
  vtkGetMacro(GlobalIlluminationReach, float);
  vtkSetClampMacro(VolumetricScatteringBlending, float, 0.0f, 2.0f);
  vtkGetMacro(VolumetricScatteringBlending, float);
  ///@}

  /// How independent components mix at one sample (SetIndependentComponentMixing).
  enum IndependentComponentMixings
  {
    OPACITY_WEIGHTED_MIXING = 0,
    EXTINCTION_MIXING = 1
  };

  ///@{
  /**
   * How the components of input with IndependentComponents on mix where
   * several are visible at one sample (docs/multivolume.md).
   * OPACITY_WEIGHTED_MIXING (default) is vtkGPUVolumeRayCastMapper's: from
   * each component's opacity a over one sample distance and its weight w,
   * opacity sum(a^2) / sum(w a) and opacity-weighted colour sum(w a colour),
   * each component lit apart with its own Phong coefficients; pictures match
   * VTK's. EXTINCTION_MIXING mixes them as absorbers in one medium, as
   * overlapping volumes mix: the extinctions add and the colour is their
   * extinction-weighted mean (independent of the sample distance; two equal
   * components at half the opacity per unit distance look like one).
   * Range [0, 1].
   */
  vtkSetClampMacro(IndependentComponentMixing, int, OPACITY_WEIGHTED_MIXING, EXTINCTION_MIXING);
  vtkGetMacro(IndependentComponentMixing, int);
  void SetIndependentComponentMixingToOpacityWeighted()
  {
    this->SetIndependentComponentMixing(OPACITY_WEIGHTED_MIXING);
  }
  void SetIndependentComponentMixingToExtinction()
  {
    this->SetIndependentComponentMixing(EXTINCTION_MIXING);
  }
  ///@}

  /// Opacity at which a ray stops when EarlyRayTermination is on.
  static constexpr double TerminationOpacity = vtkDOLimits::TerminationOpacity;

  /// Most clipping planes one render takes.
  static constexpr int MaximumNumberOfClippingPlanes = vtkDOLimits::MaximumNumberOfClippingPlanes;

  /// Most volumes (input ports) one vtkDirectionalOcclusionMultiVolume renders.
  static constexpr int MaximumNumberOfVolumes = vtkDOLimits::MaximumNumberOfVolumes;

  /**
   * Bounds of the data on input port `port` (data coordinates); false when
   * nothing is connected there. For vtkDirectionalOcclusionMultiVolume.
   */
  bool GetBoundsFromPort(int port, double bounds[6]);

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkDirectionalOcclusionVolumeMapper();
  ~vtkDirectionalOcclusionVolumeMapper() override;

  double ConeAngle = 30.0;
  int ShadowingLights = 0;
  double LightConeAngle = 30.0;
  int LightDirections = 8;
  double LightVolumeSampleDistance = 0.75;
  // This frame's box of occupied blocks (frame texture coordinates), when
  // the frame trims to it.
  std::array<double, 6> FrameContentBox{};
  bool HasFrameContentBox = false;
  double SampleDistance = 0.0;
  int KernelSamples = 8;
  int MaximumNumberOfSlices = 4096;
  int OcclusionImageSampleDistance = 0;
  bool PrefilterOcclusionExtinction = true;
  int SlicesPerPass = 128;
  int SlicesPerOcclusionUpdate = 4;
  int NearFieldSlices = 0;
  bool PreIntegration = true;
  // This frame's occlusion resolution and near field (the automatic ones resolved).
  int FrameOcclusionFactor = 1;
  int FrameNearField = 0;
  int OcclusionMode = STRAIGHT_LINES;
  bool DirectionalOcclusion = true;
  bool CaptureFloatImage = false;
  vtkTypeBool RenderToImage = 0;
  int DepthImageScalarType = VTK_FLOAT;
  vtkTypeBool ClampDepthToBackface = 0;
  bool UseJittering = true;
  int BrickMemoryLimit = 512;
  int TextureMemoryLimit = 0;
  bool EmptySpaceSkipping = true;
  bool TightSlicing = true;
  bool EarlyRayTermination = true;
  bool AutoAdjustSampleDistances = true;
  double MaximumLODFactor = 4.0;
  float GlobalIlluminationReach = 0.0f;
  float VolumetricScatteringBlending = 0.0f;
  int MaskType = LABEL_MAP_MASK;
  float MaskBlendFactor = 1.0f;
  int IndependentComponentMixing = OPACITY_WEIGHTED_MIXING;

private:
  vtkDirectionalOcclusionVolumeMapper(const vtkDirectionalOcclusionVolumeMapper&) = delete;
  void operator=(const vtkDirectionalOcclusionVolumeMapper&) = delete;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  // The prop's member volumes (vtkDirectionalOcclusionMultiVolume) or the
  // prop itself, validated, into Inputs; false, with an error, when one is
  // unusable.
  bool CollectVolumes(vtkVolume* vol);
  bool ValidateInput(vtkImageData* input, vtkVolume* vol, int port);
  double ComputeSampleDistance() const;
  // Whether the label-map mask fits volume 0 (its adapted image and scalars).
  bool ValidateLabelMap(vtkImageData* image, vtkDataArray* scalars, vtkVolume* vol);
  double ComputeLODFactor(vtkVolume* vol) const;
  // All volumes' voxel boxes (or boxes of occupied blocks) together, in the
  // frame's texture coordinates; false when no volume has any.
  bool ComputeFrameBox(bool occupied, std::array<double, 6>& box) const;
  // Whether every volume has the first one's grid and placement.
  bool VolumesAligned() const;
  bool UsesPrefilteredExtinction() const;
  // Whether the slices are cut to the occupied blocks (EmptySpaceSkipping
  // in a blend mode that transparent samples do not change).
  bool TrimsToContent() const;
  // Whether the blend mode takes directional occlusion (composite, isosurfaces).
  bool OccludesInBlendMode() const;
  bool UsesPreIntegration() const;
  /// Resolves the automatic occlusion resolution and near field for a frame.
  void ChooseOcclusionResolution(
    vtkRenderer* ren, vtkVolume* vol, const int size[2], double sampleDistance);
  // Whether occlusion passes run: occlusion on and a cone wider than 0.
  bool RunsOcclusionPasses() const;
  bool UpdateResources(vtkOpenGLRenderWindow* context, const int size[2], int occlusionFactor);
  // Lays out this frame's slices; false when nothing is to be drawn.
  bool LayOutSlices(vtkRenderer* ren, const int size[2], double sampleDistance, int occlusionFactor,
    vtkDOSliceGeometry* geometry);
  int StackDepth(const int size[2], int factor) const;
  // Straight lines: directions (multiple of 4, <= 16); else 0.
  int LineDirections() const;
  // Slices per occlusion update the render targets allow.
  int OcclusionStride() const;
  // Draws the slices into the buffers; the eye buffer of the result, -1 on failure.
  int Sweep(vtkRenderer* ren, vtkDOSliceGeometry* geometry);
  /// The pieces' occlusion shared (SharesOcclusion): this piece's own
  /// lines, the exchange, then the sweep with the pieces in front; the eye
  /// buffer of the result, -1 on failure.
  int SharedSweep(vtkRenderer* ren, vtkVolume* vol, vtkDOSliceGeometry* geometry);
  /// World bounds of this process's own piece (the input's box through the volume's matrix).
  void PieceWorldBounds(vtkVolume* vol, double bounds[6]);
  /// Bytes the volume textures of this frame's volumes take.
  double VolumeTextureBytes() const;
  void ReadFloatImage(int target);
  // RenderToImage: ColorImage and DepthImage from eye buffer `target`.
  void MakeImages(vtkRenderer* ren, int target);
  void Composite(const int origin[2], vtkDOSliceGeometry* geometry, int target);
  void FinishStatistics(double seconds);
  // Frees this mapper's OpenGL objects when `context` goes away (and those
  // of the previous window when it changes).
  void WatchContext(vtkOpenGLRenderWindow* context);

  std::array<vtkNew<vtkDOInputAdaptor>, MaximumNumberOfVolumes> Adaptors;
  std::array<vtkNew<vtkDOVolumeInput>, MaximumNumberOfVolumes> VolumeInputs;
  std::vector<vtkDOVolumeInput*> Inputs; // this frame's, VolumeInputs[0 .. count - 1]
  vtkNew<vtkDOOcclusionBuffers> Buffers;
  vtkNew<vtkDOShaderPrograms> Programs;
  vtkNew<vtkDOSweep> SweepPasses;
  vtkNew<vtkDODistributedOcclusion> Shared;
  // This frame's sweep (SharedSweep sets them around each Sweep).
  bool SweepOwnLinesOnly = false;
  bool SweepIncomingLines = false;
  double SweepLineReferenceDepth = 0.0;
  // The pieces' joint centre, which picks the occlusion resolution of a shared frame.
  bool HasSharedCentre = false;
  double WholeBounds[6] = { 1, -1, 1, -1, 1, -1 };
  int PieceExtent[6] = { 0, -1, 0, -1, 0, -1 };
  // Whether PieceExtent is set and inside the input's extent.
  bool HasPieceExtent();
  double SharedCentre[3] = { 0, 0, 0 };
  std::unique_ptr<vtkDOBlendParameters> BlendParameters;
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  unsigned long ContextObserver = 0;
  vtkNew<vtkImageData> FloatImage;
  vtkNew<vtkImageData> ColorImage; // RenderToImage's, empty until its first render
  vtkNew<vtkImageData> DepthImage;
  bool HasImages = false;
  vtkSmartPointer<vtkImageData> MaskInput;
  vtkDORenderStatistics Statistics;
  double LastRenderSeconds = 0.0;
  int LoggedVolumeUploads = 0; // uploads already logged
  bool WarnedSliceLimit = false;
  bool WarnedDepthCopy = false;
  bool WarnedVolumePeeling = false;
  bool WarnedNoIsoValues = false;
};

#endif
