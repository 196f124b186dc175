// libFuzzer target: dovr-render's command-line parser. The input is the
// arguments, separated by NUL bytes. ParseCommandLine returns or throws
// dovr::Failure (exit code 2, one line); what it accepts is in range.
#include "dovrOptions.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<std::string> args = { "dovr-render" };
  std::string arg;
  for (std::size_t i = 0; i < size && args.size() < 64; ++i)
  {
    if (data[i] == 0)
    {
      args.push_back(arg);
      arg.clear();
    }
    else
    {
      arg += static_cast<char>(data[i]);
    }
  }
  if (!arg.empty() && args.size() < 64)
  {
    args.push_back(arg);
  }
  std::vector<const char*> argv;
  for (const auto& a : args)
  {
    argv.push_back(a.c_str());
  }
  argv.push_back(nullptr);

  dovr::Options opt;
  try
  {
    opt = dovr::ParseCommandLine(static_cast<int>(args.size()), argv.data());
  }
  catch (const dovr::Failure& f)
  {
    bool printable = !f.Message.empty();
    for (char c : f.Message)
    {
      printable = printable && !(static_cast<unsigned char>(c) < 0x20 || c == 0x7f);
    }
    if (f.Code != dovr::ExitUsage || !printable)
    {
      __builtin_trap();
    }
    return 0;
  }
  if (opt.Help)
  {
    return 0;
  }
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  bool good = in(opt.Width, 1, 16384) && in(opt.Height, 1, 16384) && in(opt.ConeAngle, 0, 89) &&
    in(opt.SampleDistance, 0, 1e30) && in(opt.Kernel, 1, 64) && in(opt.Zoom, 1e-3, 1e3) &&
    std::isfinite(opt.Azimuth) && std::isfinite(opt.Elevation) &&
    in(opt.OcclusionImageSampleDistance, 0, 8) && in(opt.SlicesPerOcclusionUpdate, 1, 7) &&
    in(opt.NearFieldSlices, -1, 32) &&
    (opt.OcclusionMode == "disk-blur" || opt.OcclusionMode == "straight-lines") &&
    (opt.Mapper == "do" || opt.Mapper == "raycast" || opt.Mapper == "raycast-shadows") &&
    !(opt.Frames > 0 && opt.Interactive) && in(opt.Frames, 0, 100000) &&
    (opt.Png.empty() || opt.Png != opt.Exr);
  for (double c : opt.Background)
  {
    good = good && in(c, 0, 1);
  }
  for (const auto& plane : opt.Clips)
  {
    good = good && (plane[3] != 0.0 || plane[4] != 0.0 || plane[5] != 0.0);
  }
  if (opt.OcclusionMode == "straight-lines")
  {
    const int directions = opt.Kernel > 12 ? 16 : (opt.Kernel + 3) / 4 * 4;
    good = good && opt.SlicesPerOcclusionUpdate <= 8 - directions / 4;
  }
  if (!good)
  {
    __builtin_trap();
  }
  return 0;
}
