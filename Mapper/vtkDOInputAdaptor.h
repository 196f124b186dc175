/**
 * @class vtkDOInputAdaptor
 * @brief What the mapper samples for one input: point scalars on the input's
 * own grid, made from cell scalars or with ghost-blanked voxels when needed.
 *
 * The sweep samples point scalars (one texel per point). Two inputs VTK's
 * GPU ray caster renders need a different grid or values first:
 * - cell scalars: a point image of one fewer point per axis whose points are
 *   the cells' centres (the same array, not copied), so cell values are
 *   interpolated between centres as VTK's mapper does;
 * - ghost arrays (vtkDataSetAttributes' point and cell ghost types, which
 *   vtkUniformGrid's blanking sets too): as VTK 9.2's mapper, a voxel whose
 *   point, or the cell it is the first corner of, has any ghost flag is not
 *   drawn; its value becomes NaN, which every pass treats as empty space (a
 *   float copy of the scalars, double for double input);
 * - a binary mask (vtkGPUVolumeRayCastMapper::SetMaskInput with
 *   SetMaskTypeToBinary): voxels whose mask is 0 and has no non-zero
 *   neighbour are not drawn (VTK interpolates the mask and skips a sample
 *   where it is 0; the neighbour rule makes the NaN's one-voxel reach
 *   match that).
 * Anything else passes through untouched. The adapted image is kept while
 * the input, its scalars and its ghost arrays are unchanged, so a frame
 * without changes re-uploads nothing.
 */

#ifndef vtkDOInputAdaptor_h
#define vtkDOInputAdaptor_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string

class vtkDataArray;
class vtkImageData;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOInputAdaptor : public vtkObject
{
public:
  static vtkDOInputAdaptor* New();
  vtkTypeMacro(vtkDOInputAdaptor, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Prepares `input` whose rendered array is `scalars`, point data or (when
   * `cellData`) cell data. False, with `error` set, when it cannot be drawn
   * (cell data with fewer than 2 cells along an axis).
   */
  bool Update(vtkImageData* input, vtkDataArray* scalars, bool cellData, vtkImageData* mask,
    std::string& error);

  ///@{
  /// The image and its point scalars to sample (the input's own when nothing
  /// had to change).
  vtkImageData* GetImage() const { return this->Image; }
  vtkDataArray* GetScalars() const { return this->Scalars; }
  ///@}

  /// Whether the last Update blanked voxels for ghost arrays.
  bool GetBlanked() const { return this->Blanked; }

protected:
  vtkDOInputAdaptor();
  ~vtkDOInputAdaptor() override;

private:
  vtkDOInputAdaptor(const vtkDOInputAdaptor&) = delete;
  void operator=(const vtkDOInputAdaptor&) = delete;

  // The newest modification time of what the adapted image is made from.
  static vtkMTimeType SourceTime(vtkImageData* input, vtkDataArray* scalars, vtkImageData* mask);

  vtkImageData* Image = nullptr;
  vtkDataArray* Scalars = nullptr;
  vtkNew<vtkImageData> Adapted;
  vtkSmartPointer<vtkDataArray> BlankedScalars;
  vtkImageData* LastInput = nullptr;
  vtkDataArray* LastScalars = nullptr;
  vtkImageData* LastMask = nullptr;
  bool LastCellData = false;
  vtkMTimeType BuildTime = 0;
  bool Blanked = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkDOInputAdaptor.h
