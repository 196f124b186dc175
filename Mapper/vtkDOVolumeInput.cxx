#include "vtkDOVolumeInput.h"

#include "vtkDOEmptySpaceGrid.h"
#include "vtkDOExtinctionVolume.h"
#include "vtkDOLabelMap.h"
#include "vtkDOSliceGeometry.h"
#include "vtkDOTransferFunctionTables.h"
#include "vtkDOUniforms.h"
#include "vtkDOUploadProgress.h"
#include "vtkDOVolumeTexture.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDOVolumeInput);

using vtkDOUniforms::Indexed;

vtkDOVolumeInput::vtkDOVolumeInput() = default;
vtkDOVolumeInput::~vtkDOVolumeInput() = default;

void vtkDOVolumeInput::SetInput(
  int index, vtkImageData* image, vtkDataArray* scalars, vtkVolume* volume)
{
  this->Index = index;
  this->Image = image;
  this->Scalars = scalars;
  this->Volume = volume;
}

void vtkDOVolumeInput::SetLabelMap(vtkImageData* labels, float blendFactor)
{
  this->Labels = labels;
  this->LabelBlendFactor = blendFactor;
}

bool vtkDOVolumeInput::UsesLabelMap() const
{
  return this->Labels && this->LabelBlendFactor > 0.0f &&
    vtkDOLabelMap::HasLabelFunctions(this->Volume->GetProperty());
}

double vtkDOVolumeInput::SmallestVoxelStep() const
{
  vtkNew<vtkMatrix4x4> indexToWorld;
  vtkMatrix4x4::Multiply4x4(
    this->Volume->GetMatrix(), this->Image->GetIndexToPhysicalMatrix(), indexToWorld);
  double smallest = VTK_DOUBLE_MAX;
  for (int a = 0; a < 3; ++a)
  {
    double length = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      length += indexToWorld->GetElement(r, a) * indexToWorld->GetElement(r, a);
    }
    smallest = std::min(smallest, std::sqrt(length));
  }
  return smallest;
}

double vtkDOVolumeInput::LabelSampleDistance() const
{
  const double smallest = this->SmallestVoxelStep();
  return smallest > 0.0 && smallest < VTK_DOUBLE_MAX ? smallest : 1.0;
}

vtkMTimeType vtkDOVolumeInput::DataTime() const
{
  return std::max(this->Scalars->GetMTime(), this->Image->GetMTime());
}

bool vtkDOVolumeInput::DirectColor() const
{
  return !this->Volume->GetProperty()->GetIndependentComponents() &&
    this->Scalars->GetNumberOfComponents() == 4;
}

double vtkDOVolumeInput::GetUploadWork(double brickLimitBytes, bool extinction) const
{
  if (!this->Texture->NeedsUpload(this->Image, this->Scalars, brickLimitBytes, this->DirectColor()))
  {
    return 0.0;
  }
  const int components = std::min(4, std::max(1, this->Scalars->GetNumberOfComponents()));
  const double voxels = static_cast<double>(this->Image->GetNumberOfPoints());
  return voxels *
    (components *
        (vtkDOUploadProgress::RangeCost + vtkDOUploadProgress::AllocationCost +
          vtkDOUploadProgress::TextureCost + vtkDOUploadProgress::GridCost) +
      (extinction && components == 1 ? vtkDOUploadProgress::ExtinctionCost : 0.0));
}

bool vtkDOVolumeInput::Update(vtkOpenGLRenderWindow* context, double brickLimitBytes,
  bool allowBricks, std::string& error, vtkDOUploadProgress* progress)
{
  vtkVolumeProperty* property = this->Volume->GetProperty();
  if (!this->Texture->Update(context, this->Image, this->Scalars,
        property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION, brickLimitBytes,
        this->DirectColor(), error, progress))
  {
    if (this->Index > 0)
    {
      error = "Volume on port " + std::to_string(this->Index) + ": " + error;
    }
    return false;
  }
  if (!allowBricks && this->Texture->GetNumberOfBricks() > 1)
  {
    error = "The volume on port " + std::to_string(this->Index) + " needs " +
      std::to_string(this->Texture->GetNumberOfBricks()) +
      " bricks; only the first volume may be split: raise BrickMemoryLimit or resample it.";
    return false;
  }
  // The tables and the grid report their own errors.
  if (!this->Tables->Update(context, property, this->Texture))
  {
    return false;
  }
  std::vector<std::array<double, 2>> ranges;
  for (int c = 0; c < this->Texture->GetNumberOfComponents(); ++c)
  {
    ranges.push_back({ this->Texture->GetScalarRange(c)[0], this->Texture->GetScalarRange(c)[1] });
  }
  // Where a label's functions show what the main ones hide, blocks are
  // occupied too: the channel takes the larger opacity of both.
  const bool labelled = this->UsesLabelMap();
  std::vector<vtkDOTransferFunctionTables::OpacityChannel> channels =
    this->Tables->GetOpacityChannels();
  vtkMTimeType opacityTime = this->Tables->GetBuildTime();
  if (labelled)
  {
    if (!this->LabelMap->Update(context, this->Labels, property, this->Texture, error))
    {
      return false;
    }
    const std::vector<float>& labelOpacity = this->LabelMap->GetMaximumOpacity();
    std::vector<float>& values = channels.front().Values;
    const double last = vtkDOLabelMap::Entries - 1.0;
    for (size_t i = 0; i < values.size(); ++i)
    {
      // The label entries either side of this one's scalar.
      const double t = values.size() > 1 ? i * last / (values.size() - 1.0) : 0.0;
      const float label = std::max(labelOpacity[static_cast<size_t>(std::floor(t))],
        labelOpacity[static_cast<size_t>(std::ceil(t))]);
      values[i] = std::max(values[i], label);
    }
    opacityTime = std::max(opacityTime, this->LabelMap->GetBuildTime());
  }
  if (labelled != this->LabelMapInGrid)
  {
    this->LabelMapToggled.Modified();
    this->LabelMapInGrid = labelled;
  }
  opacityTime = std::max(opacityTime, this->LabelMapToggled.GetMTime());
  if (!this->EmptySpace->Update(context, this->Scalars, this->Texture->GetDimensions(),
        this->DataTime(), ranges, channels, opacityTime, progress))
  {
    return false;
  }
  return true;
}

bool vtkDOVolumeInput::SupportsPrefilteredExtinction(
  vtkOpenGLRenderWindow* context, double limitBytes) const
{
  // The block means are of one opacity.
  if (this->Tables->GetUsesGradientOpacity() || this->Tables->GetUsesTransferFunction2D() ||
    this->Texture->GetNumberOfComponents() != 1 || this->UsesLabelMap())
  {
    return false;
  }
  // The blocks' texture is one brick: too large, and the occlusion passes
  // point-sample the volume instead.
  const int* dims = this->Texture->GetDimensions();
  const int f = vtkDOExtinctionVolume::Factor;
  const int maxSide = context ? vtkTextureObject::GetMaximumTextureSize3D(context) : 0;
  double bytes = 4.0;
  for (int a = 0; a < 3; ++a)
  {
    const int blocks = (dims[a] + f - 1) / f;
    if (maxSide > 0 && blocks > maxSide)
    {
      return false;
    }
    bytes *= blocks;
  }
  return bytes <= limitBytes;
}

bool vtkDOVolumeInput::UpdateExtinction(
  vtkOpenGLRenderWindow* context, vtkDOUploadProgress* progress)
{
  return this->Extinction->Update(context, this->Scalars, this->Texture->GetDimensions(),
    this->DataTime(), this->Tables->GetOpacityChannels()[0].Values,
    this->Texture->GetScalarRange(0), this->Tables->GetBuildTime(), progress);
}

vtkDOShaderSource::VolumeFeatures vtkDOVolumeInput::GetFeatures() const
{
  vtkDOShaderSource::VolumeFeatures f;
  f.Components = this->Texture->GetNumberOfComponents();
  f.Independent = this->Tables->GetNumberOfClasses() > 1;
  f.GradientOpacity = this->Tables->GetUsesGradientOpacity();
  f.TransferFunction2D = this->Tables->GetUsesTransferFunction2D();
  f.LabelMap = this->UsesLabelMap();
  f.LabelGradientOpacity = f.LabelMap && this->LabelMap->GetUsesGradientOpacity();
  return f;
}

void vtkDOVolumeInput::AddTextures(
  std::vector<vtkTextureObject*>& textures, bool prefiltered, bool preintegrated) const
{
  for (int b = 0; b < this->Texture->GetNumberOfBricks(); ++b)
  {
    textures.push_back(this->Texture->GetTexture(b));
  }
  textures.push_back(this->EmptySpace->GetTexture());
  textures.push_back(this->Tables->GetColorOpacityTexture());
  textures.push_back(this->Tables->GetGradientOpacityTexture());
  if (this->Tables->GetUsesTransferFunction2D())
  {
    textures.push_back(this->Tables->GetTransfer2DTexture());
  }
  if (prefiltered)
  {
    textures.push_back(this->Extinction->GetTexture());
  }
  if (preintegrated)
  {
    textures.push_back(this->Tables->GetPreintegratedTexture());
  }
  if (this->UsesLabelMap())
  {
    textures.push_back(this->LabelMap->GetLabelTexture());
    textures.push_back(this->LabelMap->GetTableTexture());
    textures.push_back(this->LabelMap->GetGradientOpacityTexture());
  }
}

glm::dmat4 vtkDOVolumeInput::TextureToTextureOf(const vtkDOVolumeInput* other) const
{
  return glm::inverse(
           vtkDOSliceGeometry::TextureToWorld(other->Image, other->Volume->GetMatrix())) *
    vtkDOSliceGeometry::TextureToWorld(this->Image, this->Volume->GetMatrix());
}

bool vtkDOVolumeInput::AlignedWith(const vtkDOVolumeInput* other) const
{
  int dims[3], otherDims[3];
  this->Image->GetDimensions(dims);
  other->Image->GetDimensions(otherDims);
  if (!std::equal(dims, dims + 3, otherDims))
  {
    return false;
  }
  const glm::dmat4 map = other->TextureToTextureOf(this);
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      // Texture coordinates: a millionth of the volume is far below a voxel.
      if (std::abs(map[c][r] - (c == r ? 1.0 : 0.0)) > 1e-6)
      {
        return false;
      }
    }
  }
  return true;
}

namespace
{
// Grows `out` (min x, y, z, max x, y, z) by the corners of `box` mapped by `m`.
void GrowByCorners(const glm::dmat4& m, const double box[6], std::array<double, 6>& out)
{
  for (int corner = 0; corner < 8; ++corner)
  {
    glm::dvec4 p(1.0);
    for (int a = 0; a < 3; ++a)
    {
      p[a] = box[a + (((corner >> a) & 1) ? 3 : 0)];
    }
    const glm::dvec4 q = m * p;
    for (int a = 0; a < 3; ++a)
    {
      out[a] = std::min(out[a], q[a]);
      out[a + 3] = std::max(out[a + 3], q[a]);
    }
  }
}
}

void vtkDOVolumeInput::AddOccupiedBlockBoxes(
  const vtkDOVolumeInput* frame, std::vector<std::array<double, 6>>& boxes) const
{
  std::vector<std::array<double, 6>> local;
  this->EmptySpace->GetOccupiedBlockBoxes(local);
  if (frame == this)
  {
    boxes.insert(boxes.end(), local.begin(), local.end());
    return;
  }
  const glm::dmat4 toFrame = this->TextureToTextureOf(frame);
  for (const std::array<double, 6>& box : local)
  {
    std::array<double, 6> out = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
      -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    GrowByCorners(toFrame, box.data(), out);
    boxes.push_back(out);
  }
}

bool vtkDOVolumeInput::GrowFrameBox(
  const vtkDOVolumeInput* frame, bool occupied, std::array<double, 6>& box) const
{
  int dims[3];
  this->Image->GetDimensions(dims);
  double local[6];
  if (occupied)
  {
    if (!this->EmptySpace->GetOccupiedBox(local))
    {
      return false;
    }
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      local[a] = 0.5 / dims[a];
      local[a + 3] = 1.0 - 0.5 / dims[a];
    }
  }
  GrowByCorners(this->TextureToTextureOf(frame), local, box);
  return true;
}

void vtkDOVolumeInput::SetBrickUniforms(vtkShaderProgram* program) const
{
  const int bricks = this->Texture->GetNumberOfBricks();
  std::vector<float> scales(3 * bricks), shifts(3 * bricks);
  for (int b = 0; b < bricks; ++b)
  {
    if (b > 0)
    {
      program->SetUniformi(
        Indexed("volumeBrick", b).c_str(), this->Texture->GetTexture(b)->GetTextureUnit());
    }
    this->Texture->GetBrickTransform(b, &scales[3 * b], &shifts[3 * b]);
  }
  program->SetUniform3fv("brickScale", bricks, reinterpret_cast<float(*)[3]>(scales.data()));
  program->SetUniform3fv("brickShift", bricks, reinterpret_cast<float(*)[3]>(shifts.data()));
  const vtkDOVolumeTexture::BrickGrid& grid = this->Texture->GetBrickGrid();
  const int* dims = this->Texture->GetDimensions();
  const float dimensions[3] = { float(dims[0]), float(dims[1]), float(dims[2]) };
  const float step[3] = { float(grid.Step[0]), float(grid.Step[1]), float(grid.Step[2]) };
  const float counts[3] = { float(grid.Counts[0]), float(grid.Counts[1]), float(grid.Counts[2]) };
  program->SetUniform3f("volumeDimensions", dimensions);
  program->SetUniform3f("brickStep", step);
  program->SetUniform3f("brickCounts", counts);
}

void vtkDOVolumeInput::SetPlacementUniforms(
  vtkShaderProgram* program, const vtkDOVolumeInput* frame, glm::dmat3& gradientToWorld) const
{
  const int v = this->Index;
  const int* dims = this->Texture->GetDimensions();
  const glm::dmat4 frameToVolume = frame->TextureToTextureOf(this);
  vtkDOUniforms::SetMat4(program, Indexed("frameToVolume", v).c_str(), frameToVolume);
  const glm::dvec3 boxMin(0.5 / dims[0], 0.5 / dims[1], 0.5 / dims[2]);
  vtkDOUniforms::SetVec3(program, Indexed("volumeBoxMin", v).c_str(), boxMin);
  vtkDOUniforms::SetVec3(program, Indexed("volumeBoxMax", v).c_str(), glm::dvec3(1.0) - boxMin);
  // Gradients are covectors: index_v = A index_0 + b gives grad_0 = A^T grad_v.
  const int* frameDims = frame->Texture->GetDimensions();
  glm::dmat3 toIndex(1.0), fromFrameIndex(1.0), fromIndex(1.0);
  for (int a = 0; a < 3; ++a)
  {
    toIndex[a][a] = dims[a];
    fromFrameIndex[a][a] = 1.0 / frameDims[a];
    fromIndex[a][a] = 1.0 / dims[a];
  }
  vtkDOUniforms::SetMat3(program, Indexed("gradientToFrame", v).c_str(),
    glm::transpose(toIndex * glm::dmat3(frameToVolume) * fromFrameIndex));
  const glm::dmat3 textureToWorld(
    vtkDOSliceGeometry::TextureToWorld(this->Image, this->Volume->GetMatrix()));
  gradientToWorld = glm::transpose(glm::inverse(textureToWorld * fromIndex));
}

void vtkDOVolumeInput::SetClassificationUniforms(
  vtkShaderProgram* program, const glm::dmat3& gradientToWorld, bool gradient) const
{
  const int v = this->Index;
  vtkDOTransferFunctionTables* tables = this->Tables;
  if (gradient)
  {
    const int* dims = this->Texture->GetDimensions();
    const float texel[3] = { 1.0f / dims[0], 1.0f / dims[1], 1.0f / dims[2] };
    program->SetUniform3f(Indexed("texelSize", v).c_str(), texel);
  }
  if (tables->GetUsesGradientOpacity())
  {
    vtkDOUniforms::SetMat3(program, Indexed("gradientToWorld", v).c_str(), gradientToWorld);
    program->SetUniformi(Indexed("gradientOpacityTable", v).c_str(),
      tables->GetGradientOpacityTexture()->GetTextureUnit());
    float scales[4], shifts[4];
    for (int c = 0; c < 4; ++c)
    {
      tables->GetGradientToTexture(
        std::min(c, tables->GetNumberOfClasses() - 1), scales[c], shifts[c]);
    }
    program->SetUniform4f(Indexed("gradientToTableScale", v).c_str(), scales);
    program->SetUniform4f(Indexed("gradientToTableShift", v).c_str(), shifts);
  }
  if (tables->GetUsesTransferFunction2D())
  {
    program->SetUniformi(
      Indexed("transfer2D", v).c_str(), tables->GetTransfer2DTexture()->GetTextureUnit());
    float mapping[4];
    tables->GetTransfer2DMapping(mapping);
    program->SetUniform4f(Indexed("transfer2DMapping", v).c_str(), mapping);
  }
}

void vtkDOVolumeInput::SetLabelMapUniforms(
  vtkShaderProgram* program, const glm::dmat3& gradientToWorld) const
{
  const int v = this->Index;
  vtkDOLabelMap* labels = this->LabelMap;
  program->SetUniformi(
    Indexed("labelTexture", v).c_str(), labels->GetLabelTexture()->GetTextureUnit());
  program->SetUniformf(Indexed("labelTextureScale", v).c_str(), labels->GetLabelTextureScale());
  program->SetUniformi(
    Indexed("labelTable", v).c_str(), labels->GetTableTexture()->GetTextureUnit());
  program->SetUniformf(
    Indexed("labelRows", v).c_str(), static_cast<float>(labels->GetNumberOfRows()));
  float scale, shift;
  labels->GetNormalizedScalarToTexture(scale, shift);
  const float toTable[2] = { scale, shift };
  program->SetUniform2f(Indexed("labelScalarToTable", v).c_str(), toTable);
  program->SetUniformf(
    Indexed("labelSampleDistance", v).c_str(), static_cast<float>(this->LabelSampleDistance()));
  program->SetUniformf(Indexed("labelBlend", v).c_str(), this->LabelBlendFactor);
  if (labels->GetUsesGradientOpacity())
  {
    program->SetUniformi(Indexed("labelGradientTable", v).c_str(),
      labels->GetGradientOpacityTexture()->GetTextureUnit());
    labels->GetGradientToTexture(scale, shift);
    const float toGradient[2] = { scale, shift };
    program->SetUniform2f(Indexed("labelGradientToTable", v).c_str(), toGradient);
    vtkDOUniforms::SetMat3(program, Indexed("labelGradientToWorld", v).c_str(), gradientToWorld);
  }
}

void vtkDOVolumeInput::SetUniforms(vtkShaderProgram* program, vtkDOSliceGeometry* geometry,
  const vtkDOVolumeInput* frame, bool multiple, bool gradient, bool prefiltered,
  bool preintegrated) const
{
  const int v = this->Index;
  if (v == 0 && this->Texture->GetNumberOfBricks() > 1)
  {
    this->SetBrickUniforms(program);
  }
  program->SetUniformi(
    Indexed("volumeTexture", v).c_str(), this->Texture->GetTexture(0)->GetTextureUnit());
  program->SetUniformi(Indexed("colorOpacityTable", v).c_str(),
    this->Tables->GetColorOpacityTexture()->GetTextureUnit());
  float scale, shift;
  this->Tables->GetNormalizedScalarToTexture(scale, shift);
  const float scalarToTable[2] = { scale, shift };
  program->SetUniform2f(Indexed("scalarToTable", v).c_str(), scalarToTable);
  program->SetUniform4f(
    Indexed("extinctionScale", v).c_str(), this->Tables->GetExtinctionScales().data());
  if (this->Tables->GetNumberOfClasses() > 1)
  {
    program->SetUniform4f(
      Indexed("classWeight", v).c_str(), this->Tables->GetClassWeights().data());
  }
  program->SetUniformi(
    Indexed("occupancyTexture", v).c_str(), this->EmptySpace->GetTexture()->GetTextureUnit());
  float blockScale[3], inverseBlocks[3];
  this->EmptySpace->GetShaderScales(blockScale, inverseBlocks);
  program->SetUniform3f(Indexed("blockScale", v).c_str(), blockScale);
  program->SetUniform3f(Indexed("inverseBlocks", v).c_str(), inverseBlocks);

  glm::dmat3 gradientToWorld = geometry->GetIndexGradientToWorld();
  if (multiple)
  {
    this->SetPlacementUniforms(program, frame, gradientToWorld);
  }
  this->SetClassificationUniforms(program, gradientToWorld, gradient);
  if (this->UsesLabelMap())
  {
    this->SetLabelMapUniforms(program, gradientToWorld);
  }
  if (prefiltered)
  {
    program->SetUniformi(
      Indexed("extinctionTexture", v).c_str(), this->Extinction->GetTexture()->GetTextureUnit());
    float scale3[3];
    this->Extinction->GetTextureScale(scale3);
    program->SetUniform3f(Indexed("extinctionTextureScale", v).c_str(), scale3);
  }
  if (preintegrated && v == 0)
  {
    program->SetUniformi(Indexed("preintegratedTable", v).c_str(),
      this->Tables->GetPreintegratedTexture()->GetTextureUnit());
    this->Tables->GetNormalizedScalarToPreintegrated(scale, shift);
    const float toTable[2] = { scale, shift };
    program->SetUniform2f(Indexed("scalarToPreintegrated", v).c_str(), toTable);
  }
}

int vtkDOVolumeInput::GetNumberOfUploads() const
{
  return this->Texture->GetUploadCount();
}

int vtkDOVolumeInput::GetNumberOfTableBuilds() const
{
  return this->Tables->GetBuildCount();
}

void vtkDOVolumeInput::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
  this->Tables->ReleaseGraphicsResources(window);
  this->EmptySpace->ReleaseGraphicsResources(window);
  this->Extinction->ReleaseGraphicsResources(window);
  this->LabelMap->ReleaseGraphicsResources(window);
}

void vtkDOVolumeInput::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Index: " << this->Index << "\n";
  os << indent << "Image: " << this->Image << "\n";
  os << indent << "Volume: " << this->Volume << "\n";
  os << indent << "Bricks: " << this->Texture->GetNumberOfBricks() << "\n";
  os << indent << "Uploads: " << this->Texture->GetUploadCount() << "\n";
  os << indent << "TableBuilds: " << this->Tables->GetBuildCount() << "\n";
  os << indent << "Labels: " << this->Labels << "\n";
  os << indent << "LabelBlendFactor: " << this->LabelBlendFactor << "\n";
  os << indent << "UsesLabelMap: " << (this->Volume && this->UsesLabelMap()) << "\n";
}
