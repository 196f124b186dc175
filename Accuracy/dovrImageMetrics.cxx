// Error metrics and file I/O of linear float RGBA images (see dovrImageMetrics.h).
#include "dovrImageMetrics.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

namespace dovr
{
namespace
{
/// Moves a fully written `part` file to `path`; removes it on failure.
bool CommitPart(const std::string& part, const std::string& path)
{
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec)
  {
    std::filesystem::remove(part, ec);
    return false;
  }
  return true;
}

// Rec. 709 luminance weights.
constexpr double LumR = 0.2126;
constexpr double LumG = 0.7152;
constexpr double LumB = 0.0722;

// SSIM constants (Wang et al. 2004) for a dynamic range of 1.
constexpr int SSIMWindow = 11;
constexpr double SSIMSigma = 1.5;
constexpr double SSIMC1 = 0.01 * 0.01;
constexpr double SSIMC2 = 0.03 * 0.03;

size_t PixelCount(const ImageRGBA& image)
{
  return static_cast<size_t>(image.Width) * static_cast<size_t>(image.Height);
}

// Non-empty, with as many floats as its size says.
bool IsValid(const ImageRGBA& image)
{
  return !image.Empty() && image.Pixels.size() == 4 * PixelCount(image);
}

bool SameSize(const ImageRGBA& a, const ImageRGBA& b)
{
  return a.Width == b.Width && a.Height == b.Height;
}

double Luminance(const float* p)
{
  return LumR * static_cast<double>(p[0]) + LumG * static_cast<double>(p[1]) +
    LumB * static_cast<double>(p[2]);
}

double SSIMOf(double muX, double muY, double varX, double varY, double covXY)
{
  return ((2.0 * muX * muY + SSIMC1) * (2.0 * covXY + SSIMC2)) /
    ((muX * muX + muY * muY + SSIMC1) * (varX + varY + SSIMC2));
}

/**
 * Mean SSIM of the luminance of two images of the same (valid) size. The
 * luminance is centred on its global mean before the moments are taken, which
 * leaves the variances and covariance unchanged but keeps E[x^2] - E[x]^2 from
 * cancelling digits; the local means get the global mean added back.
 */
double LuminanceSSIM(const ImageRGBA& a, const ImageRGBA& b)
{
  const int w = a.Width;
  const int h = a.Height;
  const size_t n = PixelCount(a);
  std::vector<double> ya(n);
  std::vector<double> yb(n);
  double sumA = 0.0;
  double sumB = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    ya[i] = Luminance(&a.Pixels[4 * i]);
    yb[i] = Luminance(&b.Pixels[4 * i]);
    sumA += ya[i];
    sumB += yb[i];
  }
  const double meanA = sumA / static_cast<double>(n);
  const double meanB = sumB / static_cast<double>(n);
  for (size_t i = 0; i < n; ++i)
  {
    ya[i] -= meanA;
    yb[i] -= meanB;
  }

  if (w < SSIMWindow || h < SSIMWindow)
  {
    // The whole image as one window, uniform weights.
    double mA = 0.0, mB = 0.0, mAA = 0.0, mBB = 0.0, mAB = 0.0;
    for (size_t i = 0; i < n; ++i)
    {
      mA += ya[i];
      mB += yb[i];
      mAA += ya[i] * ya[i];
      mBB += yb[i] * yb[i];
      mAB += ya[i] * yb[i];
    }
    const double inv = 1.0 / static_cast<double>(n);
    mA *= inv;
    mB *= inv;
    mAA *= inv;
    mBB *= inv;
    mAB *= inv;
    return SSIMOf(mA + meanA, mB + meanB, mAA - mA * mA, mBB - mB * mB, mAB - mA * mB);
  }

  // Normalised 1-D Gaussian; the 2-D window is its outer product (also normalised).
  double g[SSIMWindow];
  double gSum = 0.0;
  for (int k = 0; k < SSIMWindow; ++k)
  {
    const double t = k - (SSIMWindow - 1) / 2;
    g[k] = std::exp(-(t * t) / (2.0 * SSIMSigma * SSIMSigma));
    gSum += g[k];
  }
  for (double& v : g)
  {
    v /= gSum;
  }

  // Separable filtering, "valid" positions only. The horizontally filtered
  // moments of the last SSIMWindow rows live in a ring buffer.
  const int outW = w - SSIMWindow + 1;
  const int outH = h - SSIMWindow + 1;
  constexpr int Moments = 5; // x, y, x^2, y^2, x y
  const size_t rowStride = static_cast<size_t>(Moments) * outW;
  std::vector<double> ring(static_cast<size_t>(SSIMWindow) * rowStride);
  auto filterRow = [&](int y)
  {
    double* out = &ring[static_cast<size_t>(y % SSIMWindow) * rowStride];
    const double* ra = &ya[static_cast<size_t>(y) * w];
    const double* rb = &yb[static_cast<size_t>(y) * w];
    for (int x = 0; x < outW; ++x)
    {
      double sA = 0.0, sB = 0.0, sAA = 0.0, sBB = 0.0, sAB = 0.0;
      for (int k = 0; k < SSIMWindow; ++k)
      {
        const double va = ra[x + k];
        const double vb = rb[x + k];
        sA += g[k] * va;
        sB += g[k] * vb;
        sAA += g[k] * va * va;
        sBB += g[k] * vb * vb;
        sAB += g[k] * va * vb;
      }
      double* o = out + static_cast<size_t>(Moments) * x;
      o[0] = sA;
      o[1] = sB;
      o[2] = sAA;
      o[3] = sBB;
      o[4] = sAB;
    }
  };

  for (int y = 0; y < SSIMWindow - 1; ++y)
  {
    filterRow(y);
  }
  double total = 0.0;
  for (int oy = 0; oy < outH; ++oy)
  {
    filterRow(oy + SSIMWindow - 1);
    double rowTotal = 0.0;
    for (int ox = 0; ox < outW; ++ox)
    {
      double m[Moments] = { 0.0, 0.0, 0.0, 0.0, 0.0 };
      for (int k = 0; k < SSIMWindow; ++k)
      {
        const double* src = &ring[static_cast<size_t>((oy + k) % SSIMWindow) * rowStride +
          static_cast<size_t>(Moments) * ox];
        for (int q = 0; q < Moments; ++q)
        {
          m[q] += g[k] * src[q];
        }
      }
      rowTotal += SSIMOf(
        m[0] + meanA, m[1] + meanB, m[2] - m[0] * m[0], m[3] - m[1] * m[1], m[4] - m[0] * m[1]);
    }
    total += rowTotal;
  }
  return total / (static_cast<double>(outW) * static_cast<double>(outH));
}

// Writes an 8-bit RGB vtkImageData (rows bottom to top) to `path` through a
// temporary file that is renamed on success.
bool WriteRGB8(
  int width, int height, const std::vector<unsigned char>& rgb, const std::string& path)
{
  vtkNew<vtkUnsignedCharArray> array;
  array->SetName("RGB");
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  std::copy(rgb.begin(), rgb.end(), array->GetPointer(0));
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(array);

  const std::string part = path + ".part";
  {
    // vtkPNGWriter leaks its libpng structs (and prints an error) when it
    // cannot open the file: find that out first.
    std::ofstream probe(part, std::ios::binary | std::ios::trunc);
    if (!probe)
    {
      return false;
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(part.c_str());
  writer->Write();
  std::error_code ec;
  if (writer->GetErrorCode() != 0)
  {
    std::filesystem::remove(part, ec);
    return false;
  }
  return CommitPart(part, path);
}

unsigned char To8Bit(double v)
{
  if (!(v > 0.0)) // also NaN
  {
    return 0;
  }
  if (v >= 1.0)
  {
    return 255;
  }
  return static_cast<unsigned char>(std::lround(v * 255.0));
}
}

ImageRGBA FromVTK(vtkImageData* image)
{
  ImageRGBA result;
  if (!image)
  {
    return result;
  }
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() != 4 || dims[0] <= 0 || dims[1] <= 0 ||
    dims[2] != 1 ||
    scalars->GetNumberOfTuples() !=
      static_cast<vtkIdType>(dims[0]) * static_cast<vtkIdType>(dims[1]))
  {
    return result;
  }
  result.Width = dims[0];
  result.Height = dims[1];
  const size_t count = 4 * PixelCount(result);
  result.Pixels.resize(count);
  if (vtkFloatArray* floats = vtkFloatArray::FastDownCast(scalars))
  {
    std::memcpy(result.Pixels.data(), floats->GetPointer(0), count * sizeof(float));
  }
  else
  {
    const vtkIdType tuples = scalars->GetNumberOfTuples();
    for (vtkIdType t = 0; t < tuples; ++t)
    {
      for (int c = 0; c < 4; ++c)
      {
        result.Pixels[4 * static_cast<size_t>(t) + c] =
          static_cast<float>(scalars->GetComponent(t, c));
      }
    }
  }
  return result;
}

ErrorMetrics Compare(const ImageRGBA& test, const ImageRGBA& reference)
{
  ErrorMetrics metrics;
  if (!SameSize(test, reference) || !IsValid(test) || !IsValid(reference))
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    metrics.RMSE = metrics.MaxAbs = metrics.PSNR = metrics.SSIM = nan;
    return metrics;
  }

  double sumSquares = 0.0;
  double maxAbs = 0.0;
  bool anyNaN = false;
  for (int y = 0; y < test.Height; ++y)
  {
    double rowSum = 0.0; // summing by rows keeps the rounding error small
    for (int x = 0; x < test.Width; ++x)
    {
      const float* t = test.At(x, y);
      const float* r = reference.At(x, y);
      for (int c = 0; c < 3; ++c)
      {
        const double d = static_cast<double>(t[c]) - static_cast<double>(r[c]);
        rowSum += d * d;
        const double ad = std::fabs(d);
        anyNaN = anyNaN || std::isnan(ad);
        maxAbs = std::max(maxAbs, ad);
      }
    }
    sumSquares += rowSum;
  }
  const double mse = sumSquares / (3.0 * static_cast<double>(PixelCount(test)));
  metrics.RMSE = std::sqrt(mse);
  metrics.MaxAbs = anyNaN ? std::numeric_limits<double>::quiet_NaN() : maxAbs;
  metrics.PSNR =
    mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(1.0 / mse);
  metrics.SSIM = LuminanceSSIM(test, reference);
  return metrics;
}

bool WriteEXR(const ImageRGBA& image, const std::string& path)
{
  if (!IsValid(image))
  {
    return false;
  }
  const int w = image.Width;
  const int h = image.Height;
  // EXR scan lines run top to bottom: flip.
  std::vector<float> flipped(image.Pixels.size());
  const size_t rowFloats = 4 * static_cast<size_t>(w);
  for (int y = 0; y < h; ++y)
  {
    std::memcpy(&flipped[static_cast<size_t>(h - 1 - y) * rowFloats],
      &image.Pixels[static_cast<size_t>(y) * rowFloats], rowFloats * sizeof(float));
  }

  const std::string part = path + ".part";
  std::error_code ec;
  try
  {
    Imf::Header header(w, h);
    const char* names[4] = { "R", "G", "B", "A" };
    Imf::FrameBuffer frameBuffer;
    for (int c = 0; c < 4; ++c)
    {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      frameBuffer.insert(names[c],
        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(flipped.data() + c), 4 * sizeof(float),
          rowFloats * sizeof(float)));
    }
    // The file is complete once the OutputFile is destroyed.
    Imf::OutputFile file(part.c_str(), header);
    file.setFrameBuffer(frameBuffer);
    file.writePixels(h);
  }
  catch (const std::exception&)
  {
    std::filesystem::remove(part, ec);
    return false;
  }
  return CommitPart(part, path);
}

bool ReadEXR(const std::string& path, ImageRGBA& image)
{
  try
  {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dataWindow = file.header().dataWindow();
    const int64_t w64 = static_cast<int64_t>(dataWindow.max.x) - dataWindow.min.x + 1;
    const int64_t h64 = static_cast<int64_t>(dataWindow.max.y) - dataWindow.min.y + 1;
    if (w64 <= 0 || h64 <= 0 || w64 > std::numeric_limits<int>::max() ||
      h64 > std::numeric_limits<int>::max())
    {
      return false;
    }
    const int w = static_cast<int>(w64);
    const int h = static_cast<int>(h64);
    const size_t rowFloats = 4 * static_cast<size_t>(w);
    std::vector<float> topDown(rowFloats * static_cast<size_t>(h));
    const char* names[4] = { "R", "G", "B", "A" };
    const double fill[4] = { 0.0, 0.0, 0.0, 1.0 }; // for channels the file lacks
    Imf::FrameBuffer frameBuffer;
    for (int c = 0; c < 4; ++c)
    {
      frameBuffer.insert(names[c],
        Imf::Slice::Make(Imf::FLOAT, topDown.data() + c, dataWindow, 4 * sizeof(float),
          rowFloats * sizeof(float), 1, 1, fill[c]));
    }
    file.setFrameBuffer(frameBuffer);
    file.readPixels(dataWindow.min.y, dataWindow.max.y);

    ImageRGBA result;
    result.Width = w;
    result.Height = h;
    result.Pixels.resize(topDown.size());
    for (int y = 0; y < h; ++y)
    {
      std::memcpy(&result.Pixels[static_cast<size_t>(h - 1 - y) * rowFloats],
        &topDown[static_cast<size_t>(y) * rowFloats], rowFloats * sizeof(float));
    }
    image = std::move(result);
    return true;
  }
  catch (...) // Iex exceptions derive from std::exception; allocation failures too
  {
    return false;
  }
}

bool WritePNG(const ImageRGBA& image, const std::string& path, const double background[3])
{
  if (!IsValid(image) || !background)
  {
    return false;
  }
  const size_t n = PixelCount(image);
  std::vector<unsigned char> rgb(3 * n);
  for (size_t i = 0; i < n; ++i)
  {
    const float* p = &image.Pixels[4 * i];
    const double transparency = 1.0 - static_cast<double>(p[3]);
    for (int c = 0; c < 3; ++c)
    {
      rgb[3 * i + c] = To8Bit(static_cast<double>(p[c]) + transparency * background[c]);
    }
  }
  return WriteRGB8(image.Width, image.Height, rgb, path);
}

bool WriteErrorMap(
  const ImageRGBA& test, const ImageRGBA& reference, const std::string& path, double fullScale)
{
  if (!SameSize(test, reference) || !IsValid(test) || !IsValid(reference) || !(fullScale > 0.0) ||
    !std::isfinite(fullScale))
  {
    return false;
  }
  const size_t n = PixelCount(test);
  std::vector<unsigned char> rgb(3 * n);
  for (size_t i = 0; i < n; ++i)
  {
    const float* t = &test.Pixels[4 * i];
    const float* r = &reference.Pixels[4 * i];
    double e = 0.0;
    bool isNaN = false;
    for (int c = 0; c < 3; ++c)
    {
      const double d = std::fabs(static_cast<double>(t[c]) - static_cast<double>(r[c]));
      isNaN = isNaN || std::isnan(d);
      e = std::max(e, d);
    }
    // A NaN is as wrong as it gets.
    e = isNaN ? 1.0 : std::min(1.0, e / fullScale);
    // Black -> red -> yellow -> white, linear in thirds.
    const double s = 3.0 * e;
    rgb[3 * i + 0] = To8Bit(s);
    rgb[3 * i + 1] = To8Bit(s - 1.0);
    rgb[3 * i + 2] = To8Bit(s - 2.0);
  }
  return WriteRGB8(test.Width, test.Height, rgb, path);
}
}
