#include "dovrExrWriter.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <cstddef>
#include <exception>
#include <vector>

namespace dovr
{

bool WriteExrRgba(
  const std::string& path, int width, int height, const float* rgba, std::string& error)
{
  if (width <= 0 || height <= 0 || !rgba)
  {
    error = "empty image";
    return false;
  }

  // One plane per channel, top row first.
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::vector<float> planes(4 * pixels);
  for (int y = 0; y < height; ++y)
  {
    const float* src = rgba + 4 * static_cast<size_t>(height - 1 - y) * width;
    const size_t row = static_cast<size_t>(y) * width;
    for (int x = 0; x < width; ++x)
    {
      for (int c = 0; c < 4; ++c)
      {
        planes[c * pixels + row + x] = src[4 * x + c];
      }
    }
  }

  try
  {
    static const char* const names[4] = { "R", "G", "B", "A" };
    Imf::Header header(width, height);
    Imf::FrameBuffer frameBuffer;
    for (int c = 0; c < 4; ++c)
    {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      frameBuffer.insert(names[c],
        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes.data() + c * pixels), sizeof(float),
          sizeof(float) * width));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frameBuffer);
    file.writePixels(height);
  }
  catch (const std::exception& e)
  {
    error = e.what();
    return false;
  }
  return true;
}

} // namespace dovr
