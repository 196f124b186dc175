/**
 * @class vtkDOInputOnlyVolumeMapper
 * @brief A volume mapper that draws nothing: it holds the input, clipping
 * planes and cropping a vtkVolume hands the reference renderer, in programs
 * without OpenGL (VTK's own volume mappers need it).
 */

#ifndef vtkDOInputOnlyVolumeMapper_h
#define vtkDOInputOnlyVolumeMapper_h

#include "vtkVolumeMapper.h"

class vtkDOInputOnlyVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkDOInputOnlyVolumeMapper* New();
  vtkTypeMacro(vtkDOInputOnlyVolumeMapper, vtkVolumeMapper);
  void Render(vtkRenderer*, vtkVolume*) override {}

protected:
  vtkDOInputOnlyVolumeMapper() = default;
  ~vtkDOInputOnlyVolumeMapper() override = default;

private:
  vtkDOInputOnlyVolumeMapper(const vtkDOInputOnlyVolumeMapper&) = delete;
  void operator=(const vtkDOInputOnlyVolumeMapper&) = delete;
};

#endif
