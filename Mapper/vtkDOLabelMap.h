/**
 * @class vtkDOLabelMap
 * @brief A label-map mask's textures: per voxel its label, per label its
 * transfer functions, as vtkGPUVolumeRayCastMapper's label maps (VTK 9.2).
 *
 * Label L (the mask's first component, rounded) selects row L of the label
 * tables when 1 <= L <= the largest label that has a function in the
 * property (vtkVolumeProperty::GetLabelMapLabels); any other value (0,
 * negative, larger) keeps the main functions. Row L holds label L's colour
 * and scalar opacity (SetLabelColor, SetLabelScalarOpacity), or the main
 * ones where the label has none, over component 0's scalar range; its
 * gradient opacity table (SetLabelGradientOpacity, only when some label has
 * one) holds 1 where the label has none. As in VTK a label's opacity is per
 * sample at VTK's sample distance (the smallest voxel spacing) and not per
 * ScalarOpacityUnitDistance, the main gradient opacity is left out where a
 * label applies, and MaskBlendFactor mixes the main functions' per-sample
 * colour and opacity with the label's.
 *
 * The label texture holds each voxel's row (0 for the main functions),
 * sampled at the nearest voxel; it is rebuilt when the mask or the number of
 * rows changes, the tables when the property, one of its label functions or
 * the scalar range changes.
 */

#ifndef vtkDOLabelMap_h
#define vtkDOLabelMap_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDOVolumeTexture;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOLabelMap : public vtkObject
{
public:
  static vtkDOLabelMap* New();
  vtkTypeMacro(vtkDOLabelMap, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Brings the textures up to date for the mask `labels` (point scalars on
   * the uploaded `volume`'s grid), the label functions of `property` and
   * component 0's range of `volume`. False, with `error`, when the mask does
   * not fit the volume or a texture could not be made.
   */
  bool Update(vtkOpenGLRenderWindow* context, vtkImageData* labels, vtkVolumeProperty* property,
    const vtkDOVolumeTexture* volume, std::string& error);

  /// Whether the property gives any label a function (else the label map
  /// changes nothing and needs no textures).
  static bool HasLabelFunctions(vtkVolumeProperty* property);

  vtkTextureObject* GetLabelTexture() { return this->Labels; }
  vtkTextureObject* GetTableTexture() { return this->Table; }
  vtkTextureObject* GetGradientOpacityTexture() { return this->GradientOpacity; }

  /// Rows of the tables: the largest label with a function, plus 1.
  int GetNumberOfRows() const { return this->Rows; }

  /// Texel value of the label texture to row: row = round(value * scale).
  float GetLabelTextureScale() const { return this->LabelScale; }

  /// Whether some label has a gradient opacity function.
  bool GetUsesGradientOpacity() const { return this->UsesGradientOpacity; }

  /// Table coordinate of a normalised scalar: s * scale + shift.
  void GetNormalizedScalarToTexture(float& scale, float& shift) const;

  /// Gradient table coordinate of a gradient magnitude in normalised
  /// scalar units per world unit: g * scale + shift.
  void GetGradientToTexture(float& scale, float& shift) const;

  /**
   * Per normalised scalar (Entries values over [0, 1]), the largest opacity
   * of any row, for the empty-space grid: where it and the main functions
   * are 0 nothing can be seen.
   */
  const std::vector<float>& GetMaximumOpacity() const { return this->MaximumOpacity; }

  /// Time of the last rebuild of the tables.
  vtkMTimeType GetBuildTime() const { return this->TableTime.GetMTime(); }

  /// Rebuilds of the tables and uploads of the label texture so far.
  int GetTableBuildCount() const { return this->TableBuilds; }
  int GetUploadCount() const { return this->Uploads; }

  /// Entries of each table row.
  static constexpr int Entries = 1024;

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOLabelMap() = default;
  ~vtkDOLabelMap() override;

private:
  vtkDOLabelMap(const vtkDOLabelMap&) = delete;
  void operator=(const vtkDOLabelMap&) = delete;

  bool UploadLabels(vtkOpenGLRenderWindow* context, vtkImageData* labels, std::string& error);
  bool BuildTables(vtkOpenGLRenderWindow* context, vtkVolumeProperty* property,
    const double range[2], std::string& error);
  // The newest modification time of the property and its label functions.
  static vtkMTimeType LabelFunctionTime(vtkVolumeProperty* property);

  vtkNew<vtkTextureObject> Labels;
  vtkNew<vtkTextureObject> Table;
  vtkNew<vtkTextureObject> GradientOpacity;
  std::vector<float> MaximumOpacity;
  vtkTimeStamp LabelTime;
  vtkTimeStamp TableTime;
  vtkImageData* LabelsFor = nullptr;     // identity only, never dereferenced
  vtkVolumeProperty* TableFor = nullptr; // identity only, never dereferenced
  int LabelRows = 0;                     // rows the label texture was encoded for
  std::array<double, 2> TableRange{};
  int TableRows = 0; // rows the tables were built with
  int Rows = 0;
  float LabelScale = 255.0f;
  double GradientMaximum = 1.0; // the gradient tables span [0, this] in data units
  double ScalarSpan = 1.0;      // component 0's range width at the last build
  bool UsesGradientOpacity = false;
  int TableBuilds = 0;
  int Uploads = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkDOLabelMap.h
