// vtkDirectionalOcclusionVolumeMapper::GetLastRenderStatistic and the list of
// names it takes: vtkDORenderStatistics field by field, for the wrapped
// languages, which cannot take the struct. Testing/Python/TestDovrPythonAPI.py
// checks that every field of vtkDORenderStatistics.h is here, in its order.

#include "vtkDirectionalOcclusionVolumeMapper.h"

#include <cstring> // for std::strcmp
#include <limits>  // for std::numeric_limits

namespace
{
// Calls visit(name, value) for every field of `s`, in the struct's order.
template<typename Visit>
void ForEachStatistic(const vtkDORenderStatistics& s, Visit&& visit)
{
#define DOVR_VISIT(field) visit(#field, static_cast<double>(s.field))
  DOVR_VISIT(NumberOfSlices);
  DOVR_VISIT(SampleDistance);
  DOVR_VISIT(LODFactor);
  DOVR_VISIT(OcclusionImageSampleDistance);
  DOVR_VISIT(NearFieldSlices);
  DOVR_VISIT(PreIntegrated);
  DOVR_VISIT(EyePasses);
  DOVR_VISIT(OcclusionPasses);
  DOVR_VISIT(PixelSlices);
  DOVR_VISIT(SkippedSlices);
  DOVR_VISIT(SkippedOcclusionUpdates);
  DOVR_VISIT(SkippedEyePasses);
  DOVR_VISIT(ShadowingLights);
  DOVR_VISIT(LightLayers);
  DOVR_VISIT(EmptyBlocks);
  DOVR_VISIT(Blocks);
  DOVR_VISIT(Bricks);
  DOVR_VISIT(VolumeTextureBytes);
  DOVR_VISIT(SharingProcesses);
  DOVR_VISIT(PiecesInFront);
  DOVR_VISIT(ExchangeBytesSent);
  DOVR_VISIT(ExchangeBytesReceived);
  DOVR_VISIT(ExchangeMessages);
  DOVR_VISIT(ExchangeSeconds);
  DOVR_VISIT(CommunicationSeconds);
  DOVR_VISIT(OwnLinesSeconds);
  DOVR_VISIT(ProgramsCompiled);
  DOVR_VISIT(CachedPrograms);
  DOVR_VISIT(Seconds);
  DOVR_VISIT(TotalVolumeUploads);
  DOVR_VISIT(TotalTableBuilds);
  DOVR_VISIT(TotalProgramsCompiled);
#undef DOVR_VISIT
}
}

//------------------------------------------------------------------------------
double vtkDirectionalOcclusionVolumeMapper::GetLastRenderStatistic(const char* name)
{
  bool found = false;
  double value = std::numeric_limits<double>::quiet_NaN();
  if (name)
  {
    ForEachStatistic(this->Statistics,
      [&](const char* field, double v)
      {
        if (!found && std::strcmp(field, name) == 0)
        {
          found = true;
          value = v;
        }
      });
  }
  if (!found)
  {
    vtkErrorMacro("GetLastRenderStatistic: no statistic named '"
      << (name ? name : "(null)")
      << "' (GetLastRenderStatisticName lists them: the fields of vtkDORenderStatistics)");
  }
  return value;
}

//------------------------------------------------------------------------------
int vtkDirectionalOcclusionVolumeMapper::GetNumberOfLastRenderStatistics()
{
  int count = 0;
  ForEachStatistic(vtkDORenderStatistics{}, [&](const char*, double) { ++count; });
  return count;
}

//------------------------------------------------------------------------------
const char* vtkDirectionalOcclusionVolumeMapper::GetLastRenderStatisticName(int index)
{
  const char* name = nullptr;
  int i = 0;
  ForEachStatistic(vtkDORenderStatistics{},
    [&](const char* field, double)
    {
      if (i++ == index)
      {
        name = field;
      }
    });
  return name;
}
