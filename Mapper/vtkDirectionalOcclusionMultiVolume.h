/**
 * @class vtkDirectionalOcclusionMultiVolume
 * @brief Several overlapping volumes drawn by one
 * vtkDirectionalOcclusionVolumeMapper in a single slice sweep, so that each
 * occludes the others and shadows them with directional occlusion.
 *
 * In the spirit of VTK's vtkMultiVolume (which only its GPU ray caster can
 * render): each member vtkVolume brings its own vtkVolumeProperty and its
 * own placement (position, orientation, scale, user matrix); the data comes
 * from the mapper's input port of the same number. Set the mapper on this
 * prop, not on the members, and add only this prop to the renderer:
 *
 * @code
 * mapper->SetInputConnection(0, ct->GetOutputPort());
 * mapper->SetInputConnection(1, labels->GetOutputPort());
 * multi->SetMapper(mapper);
 * multi->SetVolume(ctVolume, 0);
 * multi->SetVolume(labelVolume, 1);
 * renderer->AddVolume(multi);
 * @endcode
 *
 * Ports must be filled from 0 on without gaps; at most
 * vtkDirectionalOcclusionVolumeMapper::MaximumNumberOfVolumes. The prop's own
 * matrix is not used (move the members instead); its bounds are those of all
 * members together. Shading (on or off and the Phong coefficients, from the
 * first member's property) and the mapper's clipping planes and cropping (in
 * the first volume's data coordinates) apply to all members alike; each
 * member's transfer functions, components, weights, unit distance and
 * interpolation type are its own. Only the first volume may be split into
 * bricks. Slices cover only the members' occupied blocks; rays jump over
 * empty blocks only when all members share the first one's grid and
 * placement (as a segmentation on the CT's grid does).
 * docs/multivolume.md compares this with separate volumes and mappers, which
 * VTK depth-sorts and composites one after another.
 */

#ifndef vtkDirectionalOcclusionMultiVolume_h
#define vtkDirectionalOcclusionMultiVolume_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkSmartPointer.h"                // for vtkSmartPointer
#include "vtkVolume.h"

#include <map> // for std::map

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDirectionalOcclusionMultiVolume : public vtkVolume
{
public:
  static vtkDirectionalOcclusionMultiVolume* New();
  vtkTypeMacro(vtkDirectionalOcclusionMultiVolume, vtkVolume);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The member volume of mapper input port `port` (nullptr removes it).
   * GetVolume returns nullptr for an empty port.
   */
  void SetVolume(vtkVolume* volume, int port = 0);
  vtkVolume* GetVolume(int port = 0);
  void RemoveVolume(int port) { this->SetVolume(nullptr, port); }
  ///@}

  /// Ports 0, 1, ... filled without a gap.
  int GetNumberOfVolumes();

  /// World bounds of all members (each through its own matrix).
  double* GetBounds() override;
  using vtkVolume::GetBounds;

  /// The first member's property; the members' properties are the ones used.
  vtkVolumeProperty* GetProperty() override;

  /// Includes the members' matrices and properties.
  vtkMTimeType GetMTime() override;

  /**
   * Renders all members with the mapper. (vtkVolume's own insists on a
   * property of the prop itself, which a multi-volume does not use.)
   */
  int RenderVolumetricGeometry(vtkViewport* viewport) override;

protected:
  vtkDirectionalOcclusionMultiVolume() = default;
  ~vtkDirectionalOcclusionMultiVolume() override = default;

private:
  vtkDirectionalOcclusionMultiVolume(const vtkDirectionalOcclusionMultiVolume&) = delete;
  void operator=(const vtkDirectionalOcclusionMultiVolume&) = delete;

  std::map<int, vtkSmartPointer<vtkVolume>> Volumes;
};

#endif
