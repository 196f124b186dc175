#include "vtkDOExtinctionVolume.h"

#include "vtkDOScalarNormalization.h"
#include "vtkDOTextures.h"

#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDOExtinctionVolume);

vtkDOExtinctionVolume::~vtkDOExtinctionVolume() = default;

bool vtkDOExtinctionVolume::Update(vtkOpenGLRenderWindow* context, vtkDataArray* scalars,
  const int dims[3], vtkMTimeType scalarsTime, const std::vector<float>& opacity,
  const double tableRange[2], vtkMTimeType opacityTime)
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

  const size_t blocks = static_cast<size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
  std::vector<float> sum(blocks, 0.0f);
  std::vector<unsigned char> count(blocks, 0);
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      const size_t row =
        (static_cast<size_t>(k / Factor) * this->Blocks[1] + j / Factor) * this->Blocks[0];
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        // The opacity table is linear between entries, like the GPU lookup;
        // the optical depth per unit distance is -ln(1 - a).
        const double v = scalars->GetComponent(id, 0);
        if (std::isnan(v))
        {
          ++count[row + i / Factor]; // empty space, as in the shaders
          continue;
        }
        const double x = std::min<double>(n - 1, std::max(0.0, normalize(v) * (n - 1)));
        const int e = std::min(n - 2, static_cast<int>(x));
        const double t = x - e;
        const double a = (1.0 - t) * opacity[e] + t * opacity[e + 1];
        sum[row + i / Factor] += static_cast<float>(-std::log1p(-std::min(0.999999, a)));
        ++count[row + i / Factor];
      }
    }
  }
  for (size_t b = 0; b < blocks; ++b)
  {
    sum[b] = count[b] ? sum[b] / count[b] : 0.0f;
  }

  if (!vtkDOTextures::Create3D(
        this->Texture, context, this->Blocks, 1, VTK_FLOAT, sum.data(), true))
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
