#include "vtkDirectionalOcclusionMultiVolume.h"

#include "vtkBoundingBox.h"
#include "vtkDirectionalOcclusionVolumeMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkDirectionalOcclusionMultiVolume);

void vtkDirectionalOcclusionMultiVolume::SetVolume(vtkVolume* volume, int port)
{
  if (port < 0 || port >= vtkDirectionalOcclusionVolumeMapper::MaximumNumberOfVolumes)
  {
    vtkErrorMacro("Port " << port << " is out of range [0, "
                          << vtkDirectionalOcclusionVolumeMapper::MaximumNumberOfVolumes - 1
                          << "].");
    return;
  }
  if (volume == this)
  {
    vtkErrorMacro("A multi-volume cannot hold itself.");
    return;
  }
  auto it = this->Volumes.find(port);
  if ((it == this->Volumes.end() && !volume) || (it != this->Volumes.end() && it->second == volume))
  {
    return;
  }
  if (volume)
  {
    this->Volumes[port] = volume;
  }
  else
  {
    this->Volumes.erase(it);
  }
  this->Modified();
}

vtkVolume* vtkDirectionalOcclusionMultiVolume::GetVolume(int port)
{
  auto it = this->Volumes.find(port);
  return it == this->Volumes.end() ? nullptr : it->second.Get();
}

int vtkDirectionalOcclusionMultiVolume::GetNumberOfVolumes()
{
  int n = 0;
  while (this->GetVolume(n))
  {
    ++n;
  }
  return n;
}

double* vtkDirectionalOcclusionMultiVolume::GetBounds()
{
  vtkMath::UninitializeBounds(this->Bounds);
  auto* mapper = vtkDirectionalOcclusionVolumeMapper::SafeDownCast(this->Mapper);
  if (!mapper)
  {
    return this->Bounds;
  }
  vtkBoundingBox box;
  for (const auto& member : this->Volumes)
  {
    double local[6];
    if (!mapper->GetBoundsFromPort(member.first, local))
    {
      continue;
    }
    vtkVolume* volume = member.second;
    volume->ComputeMatrix();
    vtkMatrix4x4* matrix = volume->GetMatrix();
    for (int corner = 0; corner < 8; ++corner)
    {
      double p[4] = { local[corner & 1], local[2 + ((corner >> 1) & 1)],
        local[4 + ((corner >> 2) & 1)], 1.0 };
      matrix->MultiplyPoint(p, p);
      box.AddPoint(p[0] / p[3], p[1] / p[3], p[2] / p[3]);
    }
  }
  if (box.IsValid())
  {
    box.GetBounds(this->Bounds);
  }
  return this->Bounds;
}

vtkVolumeProperty* vtkDirectionalOcclusionMultiVolume::GetProperty()
{
  vtkVolume* first = this->GetVolume(0);
  return first ? first->GetProperty() : this->Superclass::GetProperty();
}

vtkMTimeType vtkDirectionalOcclusionMultiVolume::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  for (const auto& member : this->Volumes)
  {
    time = std::max(time, member.second->GetMTime());
  }
  return time;
}

int vtkDirectionalOcclusionMultiVolume::RenderVolumetricGeometry(vtkViewport* viewport)
{
  this->Update();
  auto* renderer = vtkRenderer::SafeDownCast(viewport);
  if (!this->Mapper || !renderer)
  {
    vtkErrorMacro("A multi-volume needs a vtkDirectionalOcclusionVolumeMapper and a renderer.");
    return 0;
  }
  this->Mapper->Render(renderer, this);
  this->EstimatedRenderTime += this->Mapper->GetTimeToDraw();
  return 1;
}

void vtkDirectionalOcclusionMultiVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Volumes: " << this->Volumes.size() << "\n";
  for (const auto& member : this->Volumes)
  {
    os << indent << "  port " << member.first << ": " << member.second.Get() << "\n";
  }
}
