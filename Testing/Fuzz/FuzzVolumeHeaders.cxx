// libFuzzer target: dovr-render's own header checks (Examples/dovrVolumeHeaders.h),
// which stand between untrusted files and VTK's readers. The first byte picks
// the parser (MetaImage, NRRD, NIfTI, SLC), the rest is the file's start. Each
// returns; a refusal is one printable line.
#include "dovrVolumeHeaders.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::string error;
  bool ok = false;
  bool good = true;
  switch (data[0] % 4)
  {
    case 0:
    {
      dovr::MetaImageHeader header;
      ok = dovr::ParseMetaImageHeader(text, header, error);
      good = !ok || header.Local == header.DataFile.empty();
      good = good && (!ok || header.DataOffset <= text.size());
      break;
    }
    case 1:
    {
      dovr::NrrdHeader header;
      ok = dovr::ParseNrrdHeader(text, header, error);
      good = !ok || (header.HeaderSize <= text.size() && header.DataFiles.size() <= 100000);
      for (const auto& file : header.DataFiles)
      {
        good = good && (!file.empty() || !ok);
      }
      break;
    }
    case 2:
    {
      dovr::NiftiHeader header;
      ok = dovr::ParseNiftiHeader(text, header, error);
      good = !ok || header.VoxOffset >= 348;
      break;
    }
    default:
    {
      std::istringstream in(text);
      std::uint64_t voxels = 0;
      ok = dovr::CheckSlcStream(in, voxels, error);
      good = !ok || voxels > 0;
      break;
    }
  }
  for (char c : error)
  {
    good = good && !(static_cast<unsigned char>(c) < 0x20 || c == 0x7f);
  }
  if (!good || (!ok && error.empty()))
  {
    __builtin_trap();
  }
  return 0;
}
