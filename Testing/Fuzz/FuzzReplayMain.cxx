// main() for the fuzz targets without libFuzzer: runs LLVMFuzzerTestOneInput
// once on each file named, or on each file in each folder named (the seed
// corpus and the regression inputs). A crash or trap fails the run.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i)
  {
    if (fs::is_directory(argv[i]))
    {
      for (const auto& entry : fs::recursive_directory_iterator(argv[i]))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
    }
    else
    {
      files.emplace_back(argv[i]);
    }
  }
  for (const auto& file : files)
  {
    std::ifstream in(file, std::ios::binary);
    if (!in)
    {
      std::cerr << "cannot read " << file << "\n";
      return 1;
    }
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "replayed " << files.size() << " inputs\n";
  return files.empty() ? 1 : 0;
}
