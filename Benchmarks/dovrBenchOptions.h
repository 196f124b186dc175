/**
 * @file dovrBenchOptions.h
 * @brief The command line the frame-timing benchmarks share:
 * [--size N] [--frames N] [--rounds N] [--data DIR].
 */
#ifndef dovrBenchOptions_h
#define dovrBenchOptions_h

#include "dovrDataDirectory.h"
#include "dovrInput.h"
#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace dovr
{
struct BenchOptions
{
  int Size = 512;   // window width and height, pixels
  int Frames = 5;   // timed frames per configuration and round
  int Rounds = 3;   // rounds over all configurations
  std::string Data; // folder of the fetched volumes

  /**
   * Parses argv; on a bad argument prints the usage of `program` and returns
   * false (the caller exits with 2).
   */
  bool Parse(int argc, char* argv[])
  {
    this->Data = dovr::DataDirectory();
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if ((arg == "--size" || arg == "--frames" || arg == "--rounds") && i + 1 < argc)
      {
        const int v = std::atoi(argv[++i]);
        if (v < 1 || v > 8192)
        {
          return this->Usage(argv[0]);
        }
        (arg == "--size" ? this->Size : (arg == "--frames" ? this->Frames : this->Rounds)) = v;
      }
      else if (arg == "--data" && i + 1 < argc)
      {
        this->Data = argv[++i];
      }
      else
      {
        return this->Usage(argv[0]);
      }
    }
    return true;
  }

  /// The CT head from Data, or nullptr with a message naming `program`.
  vtkSmartPointer<vtkImageData> LoadCTHead(const char* program) const
  {
    std::string error;
    vtkSmartPointer<vtkImageData> ct = dovr::ReadVolume(this->Data + "/cranium_ct.mhd", error);
    if (!ct)
    {
      std::cerr << program << ": " << error << " (run scripts/fetch-data.sh)\n";
    }
    return ct;
  }

private:
  static bool Usage(const char* program)
  {
    std::cerr << "Usage: " << program << " [--size N] [--frames N] [--rounds N] [--data DIR]\n"
              << "  defaults: --size 512 --frames 5 --rounds 3 --data $DOVR_DATA_DIR, else "
                 "$XDG_CACHE_HOME/dovr, else ~/.cache/dovr\n";
    return false;
  }
};
}

#endif
