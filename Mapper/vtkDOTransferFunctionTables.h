/**
 * @class vtkDOTransferFunctionTables
 * @brief Float lookup tables of a vtkVolumeProperty's transfer functions.
 *
 * Two textures: colour and scalar opacity (RGBA, opacity per
 * ScalarOpacityUnitDistance as the user set it, no sample-distance
 * correction: the shader corrects per sample in optical depth) over the data's
 * scalar range, and the gradient opacity over the gradient TF's own range. They
 * are rebuilt only when the property (its transfer functions included) or the
 * scalar range changed.
 */

#ifndef vtkDOTransferFunctionTables_h
#define vtkDOTransferFunctionTables_h

#include "dovrDirectionalOcclusionModule.h" // for export macro
#include "vtkNew.h"                         // for vtkNew
#include "vtkObject.h"

#include <vector> // for std::vector

class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

class DOVRDIRECTIONALOCCLUSION_EXPORT vtkDOTransferFunctionTables : public vtkObject
{
public:
  static vtkDOTransferFunctionTables* New();
  vtkTypeMacro(vtkDOTransferFunctionTables, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Entries of the colour/opacity table. Range [2, 65536]; default 4096.
  vtkSetClampMacro(TableSize, int, 2, 65536);
  vtkGetMacro(TableSize, int);

  /**
   * Rebuild the tables if `property` or `scalarRange` changed since the last
   * build. Returns false if a texture could not be created.
   */
  bool Update(
    vtkOpenGLRenderWindow* context, vtkVolumeProperty* property, const double scalarRange[2]);

  vtkTextureObject* GetColorOpacityTexture() { return this->ColorOpacity; }
  vtkTextureObject* GetGradientOpacityTexture() { return this->GradientOpacity; }

  /**
   * Texture coordinate in the colour/opacity table of a scalar normalised
   * over GetTableRange() (0 at its start, 1 at its end, as vtkDOVolumeTexture
   * stores them) is s * scale + shift, centred on the table's texels.
   */
  void GetNormalizedScalarToTexture(float& scale, float& shift) const;

  /**
   * The same for a gradient magnitude in normalised scalar units in the
   * gradient opacity table (whose range is in data units).
   */
  void GetGradientToTexture(float& scale, float& shift) const;

  /// Scalar opacity entries of the last build, over GetTableRange().
  const std::vector<float>& GetOpacityValues() const { return this->OpacityValues; }
  void GetTableRange(double range[2]) const;

  /// Time of the last rebuild.
  vtkMTimeType GetBuildTime() const { return this->BuildTime.GetMTime(); }

  /// Whether the property asks for gradient opacity (1D mode, not disabled).
  vtkGetMacro(UsesGradientOpacity, bool);

  /// ScalarOpacityUnitDistance of the property at the last build.
  vtkGetMacro(UnitDistance, double);

  /// Number of rebuilds so far (for tests of the caching).
  vtkGetMacro(BuildCount, int);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkDOTransferFunctionTables() = default;
  ~vtkDOTransferFunctionTables() override;

private:
  vtkDOTransferFunctionTables(const vtkDOTransferFunctionTables&) = delete;
  void operator=(const vtkDOTransferFunctionTables&) = delete;

  static constexpr int GradientTableSize = 1024;

  vtkNew<vtkTextureObject> ColorOpacity;
  vtkNew<vtkTextureObject> GradientOpacity;
  vtkTimeStamp BuildTime;
  std::vector<float> OpacityValues;
  vtkVolumeProperty* BuiltFor = nullptr; // identity only, never dereferenced
  int TableSize = 4096;
  int BuiltTableSize = 0;
  double Range[2] = { 0.0, 1.0 };
  double GradientRange[2] = { 0.0, 1.0 };
  double UnitDistance = 1.0;
  bool UsesGradientOpacity = false;
  int BuildCount = 0;
};

#endif
