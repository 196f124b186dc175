/**
 * Volume input for dovr-render: picks a VTK reader from the file name,
 * keeps the readers' own error text off the terminal, and checks that the
 * result is something the volume mappers can draw.
 */

#ifndef dovrInput_h
#define dovrInput_h

#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;

namespace dovr
{

/** File name endings ReadVolume understands, for messages. */
const char* SupportedExtensions();

/**
 * Reads `path` (.mhd/.mha, .nii/.nii.gz, .nrrd/.nhdr, .vti, .slc). NIfTI
 * scl_slope/scl_inter are applied (float output). The header is checked
 * first (dovrVolumeHeaders.h), and the size it claims, before any voxel is
 * allocated, against what the data file can hold and against half the
 * available memory. On failure returns nullptr and sets `error` to one line.
 * A non-empty `progressLabel` shows the reader's progress on stderr under
 * that label (dovrProgress.h), when reading takes more than a second.
 */
vtkSmartPointer<vtkImageData> ReadVolume(
  const std::string& path, std::string& error, const std::string& progressLabel = std::string());

/**
 * Checks a volume for the mappers: non-empty, at least 2 samples along every
 * axis, non-zero spacing, and one-component point scalars (the first
 * one-component point array is made active when none is). Returns false and
 * sets `error` otherwise.
 */
bool ValidateVolume(vtkImageData* image, std::string& error);

/**
 * Updates `algorithm` (a reader, filter or writer; with `informationOnly`,
 * only its UpdateInformation) with VTK's and MetaIO's messages kept off the
 * terminal. Returns false, with the first error message as one line in
 * `error`, when it reported an error.
 */
bool UpdateQuietly(vtkAlgorithm* algorithm, std::string& error, bool informationOnly = false);

/** The smallest absolute voxel spacing: the default sample distance. */
double SmallestSpacing(vtkImageData* image);

/**
 * The range of component 0 of `scalars` as vtkDataArray::GetRange(range)
 * gives it (NaN left out, infinities kept), in a plain loop over the values:
 * VTK 9.2's, in ParaView 5.11's build (Sequential SMP backend), takes about
 * 30 times as long (3 s for 512^3 voxels, 24 s for 1024^3) and reports no
 * progress.
 */
void ScalarRange(vtkDataArray* scalars, double range[2]);

} // namespace dovr

#endif
