#include "vtkDOVolumeTexture.h"

#include "vtkDOTextures.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkDOVolumeTexture);

vtkDOVolumeTexture::~vtkDOVolumeTexture() = default;

bool vtkDOVolumeTexture::Update(vtkOpenGLRenderWindow* context, vtkImageData* image,
  vtkDataArray* scalars, bool linearInterpolation)
{
  int dims[3];
  image->GetDimensions(dims);
  this->Texture->SetContext(context);
  const bool linear = linearInterpolation;

  const bool changed = !this->Texture->GetHandle() || scalars != this->UploadedArray ||
    scalars->GetMTime() > this->UploadTime || image->GetMTime() > this->UploadTime ||
    dims[0] != this->UploadedDimensions[0] || dims[1] != this->UploadedDimensions[1] ||
    dims[2] != this->UploadedDimensions[2];
  if (changed)
  {
    const int maxSize = vtkTextureObject::GetMaximumTextureSize3D(context);
    if (maxSize > 0 && (dims[0] > maxSize || dims[1] > maxSize || dims[2] > maxSize))
    {
      vtkErrorMacro("Volume of " << dims[0] << "x" << dims[1] << "x" << dims[2]
                                 << " voxels exceeds the largest 3D texture of this context ("
                                 << maxSize << " per side).");
      return false;
    }

    const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
    const int components = scalars->GetNumberOfComponents();
    // The transfer functions span the finite values; infinities are clamped
    // to them and NaN stays NaN, which the shaders treat as empty space.
    double full[2];
    scalars->GetRange(full, 0);
    scalars->GetFiniteRange(this->ScalarRange, 0);
    if (!(this->ScalarRange[0] <= this->ScalarRange[1]))
    {
      this->ScalarRange[0] = 0.0;
      this->ScalarRange[1] = 1.0;
    }
    const bool infinite = !std::isfinite(full[0]) || !std::isfinite(full[1]);
    std::vector<float> values;
    float* data = nullptr;
    if (scalars->GetDataType() == VTK_FLOAT && components == 1 && !infinite)
    {
      data = static_cast<float*>(scalars->GetVoidPointer(0));
    }
    else
    {
      values.resize(static_cast<size_t>(count));
      for (vtkIdType i = 0; i < count; ++i)
      {
        const double v = scalars->GetComponent(i, 0);
        values[i] = static_cast<float>(
          std::isinf(v) ? (v > 0 ? this->ScalarRange[1] : this->ScalarRange[0]) : v);
      }
      data = values.data();
    }

    if (!vtkDOTextures::Create3D(this->Texture, context, dims, 1, VTK_FLOAT, data, linear))
    {
      vtkErrorMacro("Could not create the 3D texture of the volume.");
      return false;
    }
    this->UploadedArray = scalars;
    std::copy(dims, dims + 3, this->UploadedDimensions);
    this->UploadTime.Modified();
    ++this->UploadCount;
  }

  if (this->Texture->GetLinearMagnification() != linear)
  {
    vtkDOTextures::SetSampling(this->Texture, context, linear);
    vtkDOTextures::SendParameters(this->Texture);
  }
  return true;
}

void vtkDOVolumeTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
  this->UploadedArray = nullptr;
}

void vtkDOVolumeTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarRange: " << this->ScalarRange[0] << " " << this->ScalarRange[1] << "\n";
  os << indent << "UploadCount: " << this->UploadCount << "\n";
  os << indent << "UploadedDimensions: " << this->UploadedDimensions[0] << " "
     << this->UploadedDimensions[1] << " " << this->UploadedDimensions[2] << "\n";
}
