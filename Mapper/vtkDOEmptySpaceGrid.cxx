#include "vtkDOEmptySpaceGrid.h"

#include "vtkDOScalarNormalization.h"
#include "vtkDOTextures.h"
#include "vtkDOUploadProgress.h"

#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkDOEmptySpaceGrid);

vtkDOEmptySpaceGrid::~vtkDOEmptySpaceGrid() = default;

namespace
{
// Normalised value range of each block's one-voxel-wider box (what linear
// interpolation inside the block can reach), NaN voxels left out. Blocks
// with nothing but NaN keep an empty range (min > max). Rows of blocks (along
// x) in parallel; `progress` advances by `unitsPerVoxel` per voxel.
template<typename T>
void BlockRanges(const T* values, int components, int component, const int dims[3],
  const int blocks[3], const vtkDOScalarNormalization& normalize, float* blockMin, float* blockMax,
  vtkDOUploadProgress* progress, double unitsPerVoxel)
{
  const int size = vtkDOEmptySpaceGrid::BlockSize;
  vtkDOUploadProgress::ForBlockRows(progress, dims, blocks, unitsPerVoxel,
    [&](int bj, int bk)
    {
      const size_t row = static_cast<size_t>(bk) * blocks[1] + bj;
      const int k0 = std::max(0, size * bk - 1), k1 = std::min(dims[2] - 1, size * bk + size);
      const int j0 = std::max(0, size * bj - 1), j1 = std::min(dims[1] - 1, size * bj + size);
      for (int bi = 0; bi < blocks[0]; ++bi)
      {
        const int i0 = std::max(0, size * bi - 1), i1 = std::min(dims[0] - 1, size * bi + size);
        bool any = false;
        T lo = T(), hi = T();
        for (int k = k0; k <= k1; ++k)
        {
          for (int j = j0; j <= j1; ++j)
          {
            const T* line =
              values + (static_cast<size_t>(k) * dims[1] + j) * dims[0] * components + component;
            for (int i = i0; i <= i1; ++i)
            {
              const T v = line[static_cast<size_t>(i) * components];
              if (!(v == v))
              {
                continue; // NaN: empty space for the shaders
              }
              lo = any ? std::min(lo, v) : v;
              hi = any ? std::max(hi, v) : v;
              any = true;
            }
          }
        }
        if (any)
        {
          // Normalised like the texture; infinities clamp to [0, 1].
          const size_t b = row * blocks[0] + bi;
          blockMin[b] = static_cast<float>(std::min(1.0, std::max(0.0, normalize(lo))));
          blockMax[b] = static_cast<float>(std::min(1.0, std::max(0.0, normalize(hi))));
        }
      }
    });
}
}

bool vtkDOEmptySpaceGrid::Update(vtkOpenGLRenderWindow* context, vtkDataArray* scalars,
  const int dims[3], vtkMTimeType scalarsTime, const std::vector<std::array<double, 2>>& ranges,
  const std::vector<vtkDOTransferFunctionTables::OpacityChannel>& channels,
  vtkMTimeType opacityTime, vtkDOUploadProgress* progress)
{
  const int components = static_cast<int>(ranges.size());
  const bool newRanges = scalarsTime != this->RangesTime || dims[0] != this->Dimensions[0] ||
    dims[1] != this->Dimensions[1] || dims[2] != this->Dimensions[2] ||
    static_cast<int>(this->BlockMin.size()) != components;
  if (newRanges)
  {
    std::copy(dims, dims + 3, this->Dimensions);
    for (int a = 0; a < 3; ++a)
    {
      this->Blocks[a] = (dims[a] + BlockSize - 1) / BlockSize;
    }
    const size_t count = static_cast<size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
    this->BlockMin.assign(components, std::vector<float>(count, std::numeric_limits<float>::max()));
    this->BlockMax.assign(
      components, std::vector<float>(count, std::numeric_limits<float>::lowest()));
    void* data = scalars->GetVoidPointer(0);
    for (int c = 0; c < components; ++c)
    {
      const vtkDOScalarNormalization normalize(ranges[c].data());
      switch (scalars->GetDataType())
      {
        vtkTemplateMacro(
          BlockRanges(static_cast<const VTK_TT*>(data), scalars->GetNumberOfComponents(), c, dims,
            this->Blocks, normalize, this->BlockMin[c].data(), this->BlockMax[c].data(), progress,
            vtkDOUploadProgress::GridCost));
        default:
          vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString() << ".");
          return false;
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

  // Per channel, nextVisible[i]: the first entry at or after i with non-zero
  // opacity.
  std::vector<std::vector<int>> nextVisible;
  for (const auto& channel : channels)
  {
    const std::vector<float>& opacity = channel.Values;
    const int n = static_cast<int>(opacity.size());
    std::vector<int> next(n + 1, n);
    for (int i = n - 1; i >= 0; --i)
    {
      next[i] = opacity[i] > 0.0f ? i : next[i + 1];
    }
    nextVisible.push_back(std::move(next));
  }
  auto entry = [](double s, int n, bool roundUp)
  {
    const double x = s * (n - 1);
    const double e = roundUp ? std::ceil(x) : std::floor(x);
    return static_cast<int>(std::min<double>(n - 1, std::max<double>(0.0, e)));
  };
  const size_t count = static_cast<size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
  this->Occupied.resize(count);
  this->EmptyBlocks = 0;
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
        bool visible = false;
        for (size_t k = 0; k < channels.size() && !visible; ++k)
        {
          const int c = channels[k].Component;
          const int n = static_cast<int>(channels[k].Values.size());
          const int lo = entry(this->BlockMin[c][b], n, false);
          const int hi = entry(this->BlockMax[c][b], n, true);
          visible = nextVisible[k][lo] <= hi;
        }
        this->Occupied[b] = visible ? 255 : 0;
        this->EmptyBlocks += this->Occupied[b] ? 0 : 1;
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

void vtkDOEmptySpaceGrid::GetOccupiedBlockBoxes(std::vector<std::array<double, 6>>& boxes) const
{
  size_t b = 0;
  for (int bk = 0; bk < this->Blocks[2]; ++bk)
  {
    for (int bj = 0; bj < this->Blocks[1]; ++bj)
    {
      for (int bi = 0; bi < this->Blocks[0]; ++bi, ++b)
      {
        if (b >= this->Occupied.size() || !this->Occupied[b])
        {
          continue;
        }
        const int cell[3] = { bi, bj, bk };
        std::array<double, 6> box;
        for (int a = 0; a < 3; ++a)
        {
          const double n = this->Dimensions[a];
          box[a] = std::max(0.0, (cell[a] * BlockSize - 1.0) / n);
          box[a + 3] = std::min(1.0, ((cell[a] + 1.0) * BlockSize + 1.0) / n);
        }
        boxes.push_back(box);
      }
    }
  }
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
