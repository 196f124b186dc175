#include "vtkDOExtinctionVolume.h"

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

vtkStandardNewMacro(vtkDOExtinctionVolume);

vtkDOExtinctionVolume::~vtkDOExtinctionVolume() = default;

namespace
{
// Mean optical depth of each block of Factor^3 voxels; NaN voxels count as
// empty space, as in the shaders. Rows of blocks (along x) in parallel;
// `progress` advances by `unitsPerVoxel` per voxel.
template<typename T>
void BlockMeans(const T* values, const int dims[3], const int blocks[3],
  const vtkDOScalarNormalization& normalize, const std::vector<double>& depth, float* mean,
  vtkDOUploadProgress* progress, double unitsPerVoxel)
{
  const int f = vtkDOExtinctionVolume::Factor;
  const int n = static_cast<int>(depth.size());
  vtkDOUploadProgress::ForBlockRows(progress, dims, blocks, unitsPerVoxel,
    [&](int bj, int bk)
    {
      const size_t row = static_cast<size_t>(bk) * blocks[1] + bj;
      const int k1 = std::min(dims[2], f * bk + f);
      const int j1 = std::min(dims[1], f * bj + f);
      for (int bi = 0; bi < blocks[0]; ++bi)
      {
        const int i1 = std::min(dims[0], f * bi + f);
        double sum = 0.0;
        int count = 0;
        for (int k = f * bk; k < k1; ++k)
        {
          for (int j = f * bj; j < j1; ++j)
          {
            const T* line = values + (static_cast<size_t>(k) * dims[1] + j) * dims[0];
            for (int i = f * bi; i < i1; ++i, ++count)
            {
              const double v = static_cast<double>(line[i]);
              if (std::isnan(v))
              {
                continue;
              }
              const double x = std::min<double>(n - 1, std::max(0.0, normalize(v) * (n - 1)));
              const int e = std::min(n - 2, static_cast<int>(x));
              const double t = x - e;
              sum += (1.0 - t) * depth[e] + t * depth[e + 1];
            }
          }
        }
        mean[row * blocks[0] + bi] = count ? static_cast<float>(sum / count) : 0.0f;
      }
    });
}
}

bool vtkDOExtinctionVolume::Update(vtkOpenGLRenderWindow* context, vtkDataArray* scalars,
  const int dims[3], vtkMTimeType scalarsTime, const std::vector<float>& opacity,
  const double tableRange[2], vtkMTimeType opacityTime, vtkDOUploadProgress* progress)
{
  if (this->Texture->GetHandle() && scalarsTime == this->ScalarsTime &&
    opacityTime == this->OpacityTime && std::equal(dims, dims + 3, this->Dimensions))
  {
    return true;
  }
  std::copy(dims, dims + 3, this->Dimensions);
  for (int a = 0; a < 3; ++a)
  {
    this->Blocks[a] = (dims[a] + Factor - 1) / Factor;
  }

  const int n = static_cast<int>(opacity.size());
  const vtkDOScalarNormalization normalize(tableRange);

  // Optical depth per unit distance of each table entry, -ln(1 - a),
  // interpolated between entries like the table itself.
  std::vector<double> depth(n);
  for (int e = 0; e < n; ++e)
  {
    depth[e] = -std::log1p(-std::min(0.999999, double(opacity[e])));
  }
  const size_t blocks = static_cast<size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
  std::vector<float> mean(blocks, 0.0f);
  void* data = scalars->GetVoidPointer(0);
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(BlockMeans(static_cast<const VTK_TT*>(data), dims, this->Blocks, normalize,
      depth, mean.data(), progress, vtkDOUploadProgress::ExtinctionCost));
    default:
      vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString() << ".");
      return false;
  }

  if (!vtkDOTextures::Create3D(
        this->Texture, context, this->Blocks, 1, VTK_FLOAT, mean.data(), true))
  {
    vtkErrorMacro("Could not create the extinction texture.");
    return false;
  }
  this->ScalarsTime = scalarsTime;
  this->OpacityTime = opacityTime;
  return true;
}

void vtkDOExtinctionVolume::GetTextureScale(float scale[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    scale[a] = this->Blocks[a] > 0
      ? static_cast<float>(double(this->Dimensions[a]) / (Factor * this->Blocks[a]))
      : 1.0f;
  }
}

void vtkDOExtinctionVolume::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
}

void vtkDOExtinctionVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Blocks: " << this->Blocks[0] << " " << this->Blocks[1] << " " << this->Blocks[2]
     << "\n";
}
