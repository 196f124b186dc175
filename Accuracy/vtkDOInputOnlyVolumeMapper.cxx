#include "vtkDOInputOnlyVolumeMapper.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkDOInputOnlyVolumeMapper);
