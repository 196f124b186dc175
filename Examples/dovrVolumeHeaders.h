/**
 * dovr-render's own look at a volume file before a VTK reader gets it: the
 * parts of the MetaImage, NRRD, NIfTI and SLC headers that VTK 9.2's readers
 * trust (and crash, hang or allocate without bound on), and how much voxel
 * data the file, or the data files it names, can hold at most. Plain C++ with
 * no VTK, so that the fuzz targets (Testing/Fuzz) build from it alone.
 */

#ifndef dovrVolumeHeaders_h
#define dovrVolumeHeaders_h

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace dovr
{

/** The most decoded voxel data a volume file can deliver. */
struct DataBound
{
  static constexpr std::uint64_t Unknown = UINT64_MAX;
  std::uint64_t MaxBytes = Unknown;  // bytes of binary voxel data
  std::uint64_t MaxValues = Unknown; // values (text encodings)
  std::string What;                  // where the bound comes from, for messages
};

/** Most bytes zlib's deflate can expand one byte into (1032:1), rounded up. */
constexpr std::uint64_t DeflateMaxRatio = 1033;

/** A MetaImage header (.mhd/.mha) as far as the data behind it goes. */
struct MetaImageHeader
{
  bool Local = false;         // ElementDataFile = LOCAL: data follows the header
  std::string DataFile;       // otherwise: one data file, relative to the header
  std::size_t DataOffset = 0; // LOCAL: first byte after the header
  bool Compressed = false;
  bool Binary = true;
  std::int64_t HeaderSize = 0; // bytes skipped in the data file; -1: data at the end
  std::uint64_t CompressedDataSize = 0;
};

/**
 * Parses the text of a MetaImage header (it may go on with the data). Refuses
 * what MetaIO mishandles: NDims outside [1, 10], DimSize not NDims positive
 * integers, bad channel counts, a HeaderSize below -1, no ElementDataFile, and
 * file lists or patterns (LIST, '%'), which dovr-render does not read.
 */
bool ParseMetaImageHeader(const std::string& text, MetaImageHeader& header, std::string& error);

/** A NRRD header (.nrrd/.nhdr) as vtkNrrdReader reads it. */
struct NrrdHeader
{
  enum Encodings
  {
    Raw,
    Ascii,
    Gzip
  };
  Encodings Encoding = Raw;
  std::vector<std::string> DataFiles; // empty: the data follows the header
  std::size_t HeaderSize = 0;         // bytes of the header, blank line included
};

/**
 * Parses the start of a NRRD file (up to 4 MiB, as vtkNrrdReader does) with
 * vtkNrrdReader's rules. Refuses what makes that reader loop forever, index
 * out of bounds or hand a header's text to snprintf as a format: a header that
 * does not end, a dimension outside [1, 16], missing or non-positive sizes, an
 * empty data file, and file patterns other than one integer conversion with a
 * positive step and at most 100000 files; also encodings it cannot read.
 */
bool ParseNrrdHeader(const std::string& text, NrrdHeader& header, std::string& error);

/** The first bytes of an uncompressed NIfTI-1 or NIfTI-2 file. */
struct NiftiHeader
{
  int Version = 0;
  std::uint64_t VoxOffset = 0; // first byte of the voxels
};

/** Parses the first 540 bytes (or fewer) of an uncompressed .nii file. */
bool ParseNiftiHeader(const std::string& bytes, NiftiHeader& header, std::string& error);

/**
 * Reads a whole SLC file the way vtkSLCReader does (header, icon, each slice,
 * each run-length code) and refuses what would make it allocate without
 * bound or run past its buffers: sizes that are not positive or whose slice
 * overflows an int, an icon larger than the file, and a slice that is
 * missing, truncated or decodes to more than one slice. Sets `voxels`.
 */
bool CheckSlcStream(std::istream& in, std::uint64_t& voxels, std::string& error);

/**
 * Checks the header of `path` (by its name's ending: .mhd/.mha, .nrrd/.nhdr,
 * .nii/.nii.gz, .vti, .slc) with the functions above and sizes the data
 * files it names. Fills `bound` (Unknown where the data is compressed in a
 * way with no ratio limit); returns false with one line in `error`.
 */
bool InspectVolumeFile(const std::string& path, DataBound& bound, std::string& error);

} // namespace dovr

#endif
