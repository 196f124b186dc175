/**
 * @class vtkDirectionalOcclusionRepresentation
 * @brief ParaView volume representation rendered by vtkDirectionalOcclusionVolumeMapper.
 *
 * vtkDirectionalOcclusionRepresentation is ParaView's image volume
 * representation (vtkImageVolumeRepresentation) with its mapper replaced by
 * vtkDirectionalOcclusionVolumeMapper, in the way ParaView's pvNVIDIAIndeX
 * plugin replaces it with its own. The colour and opacity transfer
 * functions, gradient opacity, 2D transfer function, shading and cropping
 * come from the standard volume representation (the server-manager XML shares
 * its properties); this class adds the mapper's own parameters and up to
 * two clipping planes (vtkPlane, or ParaView's vtkPVPlane whose Offset shifts
 * the origin along the normal). A clipping plane keeps the half-space its
 * normal points into, as VTK's mapper clipping planes do.
 *
 * Distributed data: directional occlusion darkens a sample by the material
 * between it and the viewer, so a rank that rendered only its own piece
 * would miss the occlusion cast by the other pieces, and compositing the
 * pieces' images afterwards cannot put it back. When the data is split over
 * several processes (pvbatch or pvserver under MPI), RequestData therefore
 * gathers every rank's vtkImageData piece onto rank 0 (one
 * vtkMultiProcessController::Gather, then the pieces' point data are copied
 * into one image over the union of their extents). Rank 0 renders the whole
 * volume; the other ranks render nothing for this representation and
 * ParaView's compositing passes rank 0's image through. The cost is one
 * transfer of the whole volume to rank 0 each time the data or the
 * representation's input changes (not each frame), rank 0 holding the whole
 * volume in memory, and rendering on one rank. Opaque geometry of other
 * representations that lives on other ranks is not in rank 0's depth buffer
 * when the volume is drawn, so it does not stop the volume's rays there
 * (compositing still orders it by depth against the finished volume image).
 * Partitioned (multi-piece) inputs are not supported by the mapper: the
 * superclass warns and nothing is drawn.
 */

#ifndef vtkDirectionalOcclusionRepresentation_h
#define vtkDirectionalOcclusionRepresentation_h

#include "dovrDirectionalOcclusionRepresentationModule.h" // for export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <vector> // for std::vector

class vtkDirectionalOcclusionVolumeMapper;
class vtkImageData;
class vtkImplicitFunction;
class vtkMultiProcessController;
class vtkPlane;

class DOVRDIRECTIONALOCCLUSIONREPRESENTATION_EXPORT vtkDirectionalOcclusionRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkDirectionalOcclusionRepresentation* New();
  vtkTypeMacro(vtkDirectionalOcclusionRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Mapper parameters (vtkDirectionalOcclusionVolumeMapper documents them).
  /// ConeAngle in degrees [0, 89]; SampleDistance in world units, 0 derives it
  /// from the spacing; KernelSamples [1, 64]; OcclusionMode 0 = disk blur,
  /// 1 = straight lines; DirectionalOcclusion off = plain compositing.
  void SetConeAngle(double angle);
  double GetConeAngle();
  void SetSampleDistance(double distance);
  double GetSampleDistance();
  void SetKernelSamples(int samples);
  int GetKernelSamples();
  void SetOcclusionMode(int mode);
  int GetOcclusionMode();
  void SetDirectionalOcclusion(bool on);
  bool GetDirectionalOcclusion();
  /// ShadowingLights [-1, 6]: how many of the view's lights, in the
  /// renderer's order (the Light Kit's key, fill, head and back lights when
  /// the Light Kit is on, then the Light Inspector's), cast directional
  /// occlusion toward themselves; 0 none (the eye cone only), -1 all.
  /// LightConeAngle [0, 60]: their cones' half-angle in degrees.
  void SetShadowingLights(int count);
  int GetShadowingLights();
  void SetLightConeAngle(double angle);
  double GetLightConeAngle();
  /// Blend mode (vtkVolumeMapper's); the superclass's, noting whether the
  /// pieces may still be drawn apart.
  void SetBlendMode(int mode);
  ///@}

  ///@{
  /**
   * Under MPI (pvbatch, pvserver with several ranks): whether each rank
   * draws its own piece (on, default) where the settings allow it, with the
   * occlusion shared across the pieces (docs/distributed.md), or every
   * piece is gathered onto rank 0, which draws the whole volume (off, and
   * always for the settings that cannot be shared: the disk blur, lights
   * casting occlusion, ConeAngle 0 and blend modes other than composite).
   */
  void SetDistributeVolume(bool on);
  vtkGetMacro(DistributeVolume, bool);
  ///@}

  ///@{
  /**
   * Most texture memory, in MiB, the volume may take on one rank (0, the
   * default: no limit); see vtkDirectionalOcclusionVolumeMapper.
   */
  void SetTextureMemoryLimit(int mebibytes);
  int GetTextureMemoryLimit();
  ///@}

  /// Whether the last data update left each rank drawing its own piece.
  vtkGetMacro(DrawsPiecesApart, bool);

  ///@{
  /**
   * Clipping plane `index` (0 or 1): the implicit function (a vtkPlane; other
   * functions are ignored) and whether it clips. Set from the ClipPlane1/2
   * and UseClipPlane1/2 properties.
   */
  void SetClipPlane1(vtkImplicitFunction* plane) { this->SetClipPlane(0, plane); }
  void SetClipPlane2(vtkImplicitFunction* plane) { this->SetClipPlane(1, plane); }
  void SetUseClipPlane1(bool use) { this->SetUseClipPlane(0, use); }
  void SetUseClipPlane2(bool use) { this->SetUseClipPlane(1, use); }
  void SetClipPlane(int index, vtkImplicitFunction* plane);
  void SetUseClipPlane(int index, bool use);
  ///@}

  /// Number of clipping planes this representation offers.
  static constexpr int NumberOfClipPlanes = 2;

  /// The mapper, e.g. for its GetLastRenderStatistics() in tests.
  vtkDirectionalOcclusionVolumeMapper* GetDirectionalOcclusionMapper();

  ///@{
  /**
   * What the last RequestData did with distributed data: the number of
   * processes whose pieces were gathered (1 when nothing was gathered), and
   * the wall time of the gather and merge on this rank in milliseconds.
   */
  vtkGetMacro(LastNumberOfGatheredPieces, int);
  vtkGetMacro(LastGatherTime, double);
  ///@}

protected:
  vtkDirectionalOcclusionRepresentation();
  ~vtkDirectionalOcclusionRepresentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Drawing pieces apart: one ghost layer around each piece, for the
  /// gradients across the seams.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Whether this update draws the pieces apart (MPI, DistributeVolume, the settings).
  bool WantsPiecesApart();

  /**
   * Also turns the render view's depth peeling of volumes off
   * (vtkPVRenderView::SetUseDepthPeelingForVolumes, ParaView's default is on):
   * that pass draws volumes once per peel through the GPU ray caster's shader
   * hooks, which the mapper cannot take part in (it would draw nothing and
   * warn). Volumes are then drawn after the peeled translucent geometry.
   */
  bool AddToView(vtkView* view) override;

  /// Passes the clipping planes on and hides the volume on ranks that hold no data.
  void UpdateMapperParameters() override;

  /**
   * Gathers this rank's image piece (this->Cache) onto rank 0 and merges the
   * pieces there; other ranks keep an empty image. Collective over the
   * global controller's processes.
   */
  void GatherPieces();
  /// Whether the mapper's settings can be drawn piece by piece (shared or not needed).
  bool SettingsAllowPieces();
  /// After a setter: re-run RequestData when whether pieces are drawn apart changed.
  void NotePieceSettings(bool before);
  /// Every rank's piece extent; false when two non-empty pieces overlap
  /// (collective over the data-server ranks).
  static bool PiecesSeparate(vtkMultiProcessController* controller, const int extent[6]);
  /// Each rank keeps its piece and the mapper shares the occlusion.
  void DrawPiecesApart(vtkMultiProcessController* controller, vtkImageData* input);

  /// One image over the union of the pieces' extents with their point data.
  static vtkSmartPointer<vtkImageData> MergePieces(
    const std::vector<vtkSmartPointer<vtkImageData>>& pieces);

  vtkSmartPointer<vtkPlane> ClipPlanes[NumberOfClipPlanes];
  /// What the mapper gets: the planes with any vtkPVPlane Offset applied.
  vtkSmartPointer<vtkPlane> MapperPlanes[NumberOfClipPlanes];
  /// Which planes the mapper holds now (bit i: plane i).
  int MapperPlaneMask = 0;
  bool UseClipPlanes[NumberOfClipPlanes] = { false, false };
  bool HasLocalData = true;
  bool DistributeVolume = true;
  bool DrawsPiecesApart = false;
  int LastNumberOfGatheredPieces = 1;
  double LastGatherTime = 0.0;

private:
  vtkDirectionalOcclusionRepresentation(const vtkDirectionalOcclusionRepresentation&) = delete;
  void operator=(const vtkDirectionalOcclusionRepresentation&) = delete;
};

#endif
