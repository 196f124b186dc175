#include "vtkDOEmptySpaceGrid.h"

#include "vtkDOScalarNormalization.h"
#include "vtkDOTextures.h"

#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkDOEmptySpaceGrid);

vtkDOEmptySpaceGrid::~vtkDOEmptySpaceGrid() = default;

bool vtkDOEmptySpaceGrid::Update(vtkOpenGLRenderWindow* context, vtkDataArray* scalars,
  const int dims[3], vtkMTimeType scalarsTime, const std::vector<float>& opacity,
  const double tableRange[2], vtkMTimeType opacityTime)
{
  const vtkDOScalarNormalization normalize(tableRange);
  const bool newRanges = scalarsTime != this->RangesTime || dims[0] != this->Dimensions[0] ||
    dims[1] != this->Dimensions[1] || dims[2] != this->Dimensions[2] || this->BlockMin.empty();
  if (newRanges)
  {
    std::copy(dims, dims + 3, this->Dimensions);
    for (int a = 0; a < 3; ++a)
    {
      this->Blocks[a] = (dims[a] + BlockSize - 1) / BlockSize;
    }
    const size_t count = static_cast<size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
    this->BlockMin.assign(count, std::numeric_limits<float>::max());
    this->BlockMax.assign(count, std::numeric_limits<float>::lowest());
    // Each voxel widens the range of every block whose one-voxel-wider box holds it.
    vtkIdType id = 0;
    for (int k = 0; k < dims[2]; ++k)
    {
      const int k0 = std::max(0, (k - 1) / BlockSize),
                k1 = std::min(this->Blocks[2] - 1, (k + 1) / BlockSize);
      for (int j = 0; j < dims[1]; ++j)
      {
        const int j0 = std::max(0, (j - 1) / BlockSize),
                  j1 = std::min(this->Blocks[1] - 1, (j + 1) / BlockSize);
        for (int i = 0; i < dims[0]; ++i, ++id)
        {
          const int i0 = std::max(0, (i - 1) / BlockSize),
                    i1 = std::min(this->Blocks[0] - 1, (i + 1) / BlockSize);
          const double raw = scalars->GetComponent(id, 0);
          if (std::isnan(raw))
          {
            continue; // empty space for the shaders
          }
          // Normalised like the texture; infinities clamp to the finite range.
          const float v = static_cast<float>(std::min(1.0, std::max(0.0, normalize(raw))));
          for (int bk = k0; bk <= k1; ++bk)
          {
            for (int bj = j0; bj <= j1; ++bj)
            {
              for (int bi = i0; bi <= i1; ++bi)
              {
                const size_t b =
                  (static_cast<size_t>(bk) * this->Blocks[1] + bj) * this->Blocks[0] + bi;
                this->BlockMin[b] = std::min(this->BlockMin[b], v);
                this->BlockMax[b] = std::max(this->BlockMax[b], v);
              }
            }
          }
        }
      }
    }
    this->RangesTime = scalarsTime;
  }

  const bool newOccupancy = newRanges || opacityTime != this->OccupancyOpacityTime ||
    this->OccupancyScalarsTime != this->RangesTime || !this->Texture->GetHandle();
  if (!newOccupancy)
  {
    return true;
  }

  // nextVisible[i]: the first table entry at or after i with non-zero opacity.
  const int n = static_cast<int>(opacity.size());
  std::vector<int> nextVisible(n + 1, n);
  for (int i = n - 1; i >= 0; --i)
  {
    nextVisible[i] = opacity[i] > 0.0f ? i : nextVisible[i + 1];
  }
  auto entry = [&](double s, bool roundUp)
  {
    const double x = s * (n - 1);
    const double e = roundUp ? std::ceil(x) : std::floor(x);
    return static_cast<int>(std::min<double>(n - 1, std::max<double>(0.0, e)));
  };
  this->Occupied.resize(this->BlockMin.size());
  int* ob = this->OccupiedBlocks;
  ob[0] = ob[2] = ob[4] = std::numeric_limits<int>::max();
  ob[1] = ob[3] = ob[5] = -1;
  size_t b = 0;
  for (int bk = 0; bk < this->Blocks[2]; ++bk)
  {
    for (int bj = 0; bj < this->Blocks[1]; ++bj)
    {
      for (int bi = 0; bi < this->Blocks[0]; ++bi, ++b)
      {
        // Linear interpolation between entries: widen to the enclosing entries.
        const int lo = entry(this->BlockMin[b], false);
        const int hi = entry(this->BlockMax[b], true);
        this->Occupied[b] = nextVisible[lo] <= hi ? 255 : 0;
        if (this->Occupied[b])
        {
          const int cell[3] = { bi, bj, bk };
          for (int a = 0; a < 3; ++a)
          {
            ob[2 * a] = std::min(ob[2 * a], cell[a]);
            ob[2 * a + 1] = std::max(ob[2 * a + 1], cell[a]);
          }
        }
      }
    }
  }

  if (!vtkDOTextures::Create3D(
        this->Texture, context, this->Blocks, 1, VTK_UNSIGNED_CHAR, this->Occupied.data(), false))
  {
    vtkErrorMacro("Could not create the empty-space texture.");
    return false;
  }
  this->OccupancyScalarsTime = this->RangesTime;
  this->OccupancyOpacityTime = opacityTime;
  return true;
}

void vtkDOEmptySpaceGrid::GetShaderScales(float blockScale[3], float inverseBlocks[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    blockScale[a] = static_cast<float>(this->Dimensions[a]) / BlockSize;
    inverseBlocks[a] = this->Blocks[a] > 0 ? 1.0f / this->Blocks[a] : 1.0f;
  }
}

bool vtkDOEmptySpaceGrid::GetOccupiedBox(double box[6]) const
{
  if (this->OccupiedBlocks[1] < 0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    // Block c spans voxels [cB, (c+1)B), texture [cB / n, (c+1)B / n); one
    // voxel more on each side for the interpolation reach.
    const double n = this->Dimensions[a];
    box[a] = std::max(0.0, (this->OccupiedBlocks[2 * a] * BlockSize - 1.0) / n);
    box[a + 3] = std::min(1.0, ((this->OccupiedBlocks[2 * a + 1] + 1.0) * BlockSize + 1.0) / n);
  }
  return true;
}

double vtkDOEmptySpaceGrid::GetOccupiedFraction() const
{
  if (this->Occupied.empty())
  {
    return 1.0;
  }
  const auto count = std::count(this->Occupied.begin(), this->Occupied.end(), 255);
  return static_cast<double>(count) / this->Occupied.size();
}

void vtkDOEmptySpaceGrid::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
}

void vtkDOEmptySpaceGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Blocks: " << this->Blocks[0] << " " << this->Blocks[1] << " " << this->Blocks[2]
     << "\n";
  os << indent << "OccupiedFraction: " << this->GetOccupiedFraction() << "\n";
}
