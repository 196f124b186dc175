"""Directional-occlusion volume rendering for VTK (ParaView 5.11's VTK).

    from dovr import vtkDirectionalOcclusionVolumeMapper, vtkDirectionalOcclusionMultiVolume

The classes are the C++ ones, wrapped like VTK's own (vtkmodules); the
module imports the VTK modules they derive from. The statistics of the last
render are GetLastRenderStatistic(name), with the names listed by
GetLastRenderStatisticName(i) for i < GetNumberOfLastRenderStatistics().
"""

from .dovrDirectionalOcclusion import *  # noqa: F401,F403
