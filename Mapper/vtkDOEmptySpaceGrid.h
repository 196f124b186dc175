/**
 * @class vtkDOEmptySpaceGrid
 * @brief Which blocks of the volume can be seen at all under the current
 * scalar opacity, as a small 3D texture the passes test before sampling.
 *
 * The volume is cut into blocks of BlockSize^3 voxels. The range of each
 * component over each block (one voxel wider on every side, for trilinear
 * interpolation) is computed when the scalars change; whether any value in
 * those ranges has non-zero opacity in some opacity channel (one per
 * independent component, else the opacity component's) is re-evaluated when
 * the opacity tables change, through "next non-zero entry" arrays, so each
 * block costs O(1). Gradient opacity only lowers opacity, and a 2D transfer
 * function's channel holds the largest opacity over all gradients, so the
 * test stays conservative.
 */

#ifndef vtkDOEmptySpaceGrid_h
#define vtkDOEmptySpaceGrid_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkDOTransferFunctionTables.h"    // for OpacityChannel
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDataArray;
class vtkDOUploadProgress;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOEmptySpaceGrid : public vtkObject
{
public:
  static vtkDOEmptySpaceGrid* New();
  vtkTypeMacro(vtkDOEmptySpaceGrid, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Edge of a block, in voxels.
  static constexpr int BlockSize = 8;

  /**
   * Recompute the block ranges if `scalars` changed since `scalarsTime`
   * (`ranges`: each component's, which the channels' entries span), and the
   * occupancy if the ranges or the opacity `channels` changed since
   * `opacityTime`. Recomputed ranges advance `progress` (when given) by
   * GridCost per voxel and component.
   */
  bool Update(vtkOpenGLRenderWindow* context, vtkDataArray* scalars, const int dims[3],
    vtkMTimeType scalarsTime, const std::vector<std::array<double, 2>>& ranges,
    const std::vector<vtkDOTransferFunctionTables::OpacityChannel>& channels,
    vtkMTimeType opacityTime, vtkDOUploadProgress* progress = nullptr);

  vtkTextureObject* GetTexture() { return this->Texture; }

  /**
   * Volume texture coordinates times blockScale give block coordinates (one
   * unit per block); those times inverseBlocks give occupancy texture
   * coordinates.
   */
  void GetShaderScales(float blockScale[3], float inverseBlocks[3]) const;

  /**
   * Box of the blocks that hold something visible, in volume texture
   * coordinates (min x, y, z, max x, y, z); false when no block does.
   */
  bool GetOccupiedBox(double box[6]) const;

  /**
   * Appends the box of every block that holds something visible, in volume
   * texture coordinates and one voxel wider on each side (the reach of
   * interpolation), as for GetOccupiedBox.
   */
  void GetOccupiedBlockBoxes(std::vector<std::array<double, 6>>& boxes) const;

  /// Fraction of blocks that hold something visible (for tests and benchmarks).
  double GetOccupiedFraction() const;

  /// Number of blocks, and of those that are fully transparent.
  int GetNumberOfBlocks() const { return static_cast<int>(this->Occupied.size()); }
  int GetNumberOfEmptyBlocks() const { return this->EmptyBlocks; }

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOEmptySpaceGrid() = default;
  ~vtkDOEmptySpaceGrid() override;

private:
  vtkDOEmptySpaceGrid(const vtkDOEmptySpaceGrid&) = delete;
  void operator=(const vtkDOEmptySpaceGrid&) = delete;

  vtkNew<vtkTextureObject> Texture;
  std::vector<std::vector<float>> BlockMin; // per component, per block
  std::vector<std::vector<float>> BlockMax;
  std::vector<unsigned char> Occupied;
  int OccupiedBlocks[6] = { 0, -1, 0, -1, 0, -1 }; // first and last block per axis
  int EmptyBlocks = 0; // counted when the occupancy is rebuilt, not per frame
  int Dimensions[3] = { 0, 0, 0 };
  int Blocks[3] = { 0, 0, 0 };
  vtkMTimeType RangesTime = 0;
  vtkMTimeType OccupancyScalarsTime = 0;
  vtkMTimeType OccupancyOpacityTime = 0;
};

#endif
