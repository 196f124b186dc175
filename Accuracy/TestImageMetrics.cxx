// Known-answer tests of dovrImageMetrics: metrics, EXR and PNG files.
#include "dovrImageMetrics.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <system_error>

#include <unistd.h> // mkdtemp

namespace
{
int Failures = 0;

void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::printf("ERROR: %s\n", what);
    ++Failures;
  }
}

void CheckNear(double value, double expected, double tolerance, const char* what)
{
  const bool ok = std::fabs(value - expected) <= tolerance;
  std::printf("  %-44s %.17g (expected %.17g +- %g)\n", what, value, expected, tolerance);
  if (!ok)
  {
    std::printf("ERROR: %s: %.17g, expected %.17g +- %g\n", what, value, expected, tolerance);
    ++Failures;
  }
}

void CheckRange(double value, double low, double high, const char* what)
{
  const bool ok = value > low && value < high;
  std::printf("  %-44s %.17g (expected in (%g, %g))\n", what, value, low, high);
  if (!ok)
  {
    std::printf("ERROR: %s: %.17g, expected in (%g, %g)\n", what, value, low, high);
    ++Failures;
  }
}

// Uniform in [0, 1) from the top 24 bits of a std::mt19937 draw: exact in a
// float and, unlike std::uniform_real_distribution, the same on every library.
float Uniform(std::mt19937& rng)
{
  return static_cast<float>(rng() >> 8) * (1.0f / 16777216.0f);
}

dovr::ImageRGBA MakeImage(int width, int height)
{
  dovr::ImageRGBA image;
  image.Width = width;
  image.Height = height;
  image.Pixels.assign(4 * static_cast<size_t>(width) * height, 0.0f);
  return image;
}

dovr::ImageRGBA RandomImage(int width, int height, std::mt19937& rng, float scale = 1.0f)
{
  dovr::ImageRGBA image = MakeImage(width, height);
  for (float& v : image.Pixels)
  {
    v = scale * Uniform(rng);
  }
  return image;
}

dovr::ImageRGBA ConstantImage(int width, int height, float value)
{
  dovr::ImageRGBA image = MakeImage(width, height);
  for (size_t i = 0; i < image.Pixels.size(); ++i)
  {
    image.Pixels[i] = (i % 4 == 3) ? 1.0f : value;
  }
  return image;
}

double Luminance(float v)
{
  return 0.2126 * static_cast<double>(v) + 0.7152 * static_cast<double>(v) +
    0.0722 * static_cast<double>(v);
}

void TestIdentical()
{
  std::printf("identical images\n");
  std::mt19937 rng(1);
  const dovr::ImageRGBA a = RandomImage(40, 30, rng);
  const dovr::ErrorMetrics m = dovr::Compare(a, a);
  CheckNear(m.RMSE, 0.0, 0.0, "RMSE");
  CheckNear(m.MaxAbs, 0.0, 0.0, "MaxAbs");
  std::printf("  %-44s %g\n", "PSNR", m.PSNR);
  Check(std::isinf(m.PSNR) && m.PSNR > 0, "PSNR of identical images is not +infinity");
  CheckNear(m.SSIM, 1.0, 1e-12, "SSIM");

  // Smaller than the SSIM window: the whole image is one window.
  const dovr::ImageRGBA small = RandomImage(8, 5, rng);
  CheckNear(dovr::Compare(small, small).SSIM, 1.0, 1e-12, "SSIM (8x5, one window)");
}

/**
 * test = reference + 0.1 on RGB. No float difference is exactly 0.1, so each
 * test value is whichever of the two floats around reference + 0.1 keeps the
 * running sum of (difference^2 - 0.01) closest to zero: the mean square is then
 * 0.01 up to (largest single deviation) / (number of values), about 1e-13 here,
 * which is what lets RMSE and PSNR be checked to 1e-9.
 */
void TestConstantOffset()
{
  std::printf("constant offset 0.1 on RGB\n");
  std::mt19937 rng(2);
  const double d = 0.1;
  const dovr::ImageRGBA ref = RandomImage(128, 128, rng, 0.9f);
  dovr::ImageRGBA test = ref;
  double drift = 0.0;
  for (size_t i = 0; i < test.Pixels.size(); ++i)
  {
    if (i % 4 == 3)
    {
      continue; // alpha stays equal
    }
    const double r = ref.Pixels[i];
    const float nearest = static_cast<float>(r + d);
    const float low =
      static_cast<double>(nearest) <= r + d ? nearest : std::nextafter(nearest, -1.0f);
    const float high = std::nextafter(low, 2.0f);
    const double eLow = (low - r) * (low - r) - d * d;
    const double eHigh = (high - r) * (high - r) - d * d;
    const bool useLow = std::fabs(drift + eLow) <= std::fabs(drift + eHigh);
    test.Pixels[i] = useLow ? low : high;
    drift += useLow ? eLow : eHigh;
  }
  const dovr::ErrorMetrics m = dovr::Compare(test, ref);
  CheckNear(m.RMSE, 0.1, 1e-9, "RMSE");
  CheckNear(m.MaxAbs, 0.1, 1e-7, "MaxAbs (float resolution)");
  CheckNear(m.PSNR, 20.0, 1e-9, "PSNR");
  CheckRange(m.SSIM, 0.9, 1.0, "SSIM");
}

void TestOnePixel()
{
  std::printf("one pixel off by 0.5 in R (16x16)\n");
  std::mt19937 rng(3);
  const dovr::ImageRGBA ref = RandomImage(16, 16, rng);
  dovr::ImageRGBA test = ref;
  // Uniform() gives multiples of 2^-24 in [0, 1), so r +- 0.5 is exact either way.
  const float r = ref.At(5, 9)[0];
  test.At(5, 9)[0] = r < 0.5f ? r + 0.5f : r - 0.5f;
  const dovr::ErrorMetrics m = dovr::Compare(test, ref);
  CheckNear(m.RMSE, std::sqrt(0.25 / (16 * 16 * 3)), 1e-15, "RMSE = sqrt(0.25 / 768)");
  CheckNear(m.MaxAbs, 0.5, 0.0, "MaxAbs");
  CheckNear(m.PSNR, 10.0 * std::log10(768.0 / 0.25), 1e-12, "PSNR");
  CheckNear(m.SSIM, dovr::Compare(ref, test).SSIM, 1e-12, "SSIM symmetric");
  CheckRange(m.SSIM, 0.5, 1.0, "SSIM");

  // An exact 0.5 difference for the known closed form.
  dovr::ImageRGBA exactRef = ConstantImage(16, 16, 0.25f);
  dovr::ImageRGBA exactTest = exactRef;
  exactTest.At(5, 9)[0] = 0.75f;
  const dovr::ErrorMetrics e = dovr::Compare(exactTest, exactRef);
  CheckNear(e.RMSE, std::sqrt(0.25 / (16 * 16 * 3)), 1e-15, "RMSE (constant image)");
  CheckNear(e.MaxAbs, 0.5, 0.0, "MaxAbs (constant image)");
}

void TestSSIM()
{
  std::printf("SSIM\n");
  std::mt19937 rng(4);
  const dovr::ImageRGBA a = RandomImage(64, 48, rng);

  dovr::ImageRGBA negative = a;
  for (size_t i = 0; i < negative.Pixels.size(); ++i)
  {
    if (i % 4 != 3)
    {
      negative.Pixels[i] = 1.0f - a.Pixels[i]; // exact for multiples of 2^-24
    }
  }
  const double ssimNegative = dovr::Compare(negative, a).SSIM;
  std::printf("  %-44s %.17g (expected < 0.2)\n", "SSIM vs negative", ssimNegative);
  Check(ssimNegative < 0.2, "SSIM of an image and its negative is not below 0.2");

  dovr::ImageRGBA noisy = a;
  for (size_t i = 0; i < noisy.Pixels.size(); ++i)
  {
    if (i % 4 != 3)
    {
      noisy.Pixels[i] += 0.1f * (Uniform(rng) - 0.5f); // uniform noise, +-0.05
    }
  }
  const double ssimNoisy = dovr::Compare(noisy, a).SSIM;
  CheckRange(ssimNoisy, 0.5, 0.999, "SSIM vs noisy copy");
  CheckNear(dovr::Compare(a, noisy).SSIM, ssimNoisy, 1e-12, "SSIM symmetric (noisy)");
  CheckNear(dovr::Compare(a, negative).SSIM, ssimNegative, 1e-12, "SSIM symmetric (negative)");

  // Constant images: the contrast-structure term is (0 + C2) / (0 + C2) = 1.
  const double c1 = 0.01 * 0.01;
  const float v1 = 0.3f;
  const float v2 = 0.55f;
  const double mu1 = Luminance(v1);
  const double mu2 = Luminance(v2);
  const double expected = (2.0 * mu1 * mu2 + c1) / (mu1 * mu1 + mu2 * mu2 + c1);
  CheckNear(dovr::Compare(ConstantImage(32, 24, v1), ConstantImage(32, 24, v2)).SSIM, expected,
    1e-12, "SSIM of constants 0.3, 0.55");
  CheckNear(dovr::Compare(ConstantImage(7, 20, v1), ConstantImage(7, 20, v2)).SSIM, expected, 1e-12,
    "SSIM of constants (7x20, one window)");
  // One 11x11 window (exactly one position), test = constant plus one bright
  // centre pixel, reference constant: with the centre weight wc of the
  // normalised Gaussian, mu = c + wc delta, var = wc (1 - wc) delta^2, cov = 0.
  // Pins the window (sigma 1.5) and both constants.
  {
    double gSum = 0.0;
    for (int k = -5; k <= 5; ++k)
    {
      gSum += std::exp(-(k * k) / (2.0 * 1.5 * 1.5));
    }
    const double wc = 1.0 / (gSum * gSum);
    dovr::ImageRGBA spot = ConstantImage(11, 11, 0.25f);
    for (int c = 0; c < 3; ++c)
    {
      spot.At(5, 5)[c] = 0.75f;
    }
    const double base = Luminance(0.25f);
    const double delta = Luminance(0.75f) - base;
    const double muX = base + wc * delta;
    const double varX = wc * (1.0 - wc) * delta * delta;
    const double c2 = 0.03 * 0.03;
    const double spotSSIM =
      (2.0 * muX * base + c1) / (muX * muX + base * base + c1) * c2 / (varX + c2);
    CheckNear(dovr::Compare(spot, ConstantImage(11, 11, 0.25f)).SSIM, spotSSIM, 1e-12,
      "SSIM of one bright pixel (11x11)");
  }
  const double mu0 = 0.0;
  CheckNear(dovr::Compare(ConstantImage(16, 16, 0.0f), ConstantImage(16, 16, v2)).SSIM,
    (2.0 * mu0 * mu2 + c1) / (mu0 * mu0 + mu2 * mu2 + c1), 1e-12, "SSIM of constants 0, 0.55");
}

void TestAlphaIgnored()
{
  std::printf("alpha is ignored\n");
  std::mt19937 rng(5);
  const dovr::ImageRGBA a = RandomImage(20, 20, rng);
  dovr::ImageRGBA b = a;
  for (size_t i = 3; i < b.Pixels.size(); i += 4)
  {
    b.Pixels[i] = Uniform(rng);
  }
  const dovr::ErrorMetrics m = dovr::Compare(b, a);
  CheckNear(m.RMSE, 0.0, 0.0, "RMSE");
  CheckNear(m.MaxAbs, 0.0, 0.0, "MaxAbs");
  Check(std::isinf(m.PSNR) && m.PSNR > 0, "PSNR with only alpha different is not +infinity");
  CheckNear(m.SSIM, 1.0, 1e-12, "SSIM");
}

void TestSizeMismatch()
{
  std::printf("size mismatch\n");
  std::mt19937 rng(6);
  const dovr::ErrorMetrics m = dovr::Compare(RandomImage(16, 16, rng), RandomImage(16, 15, rng));
  std::printf("  RMSE %g MaxAbs %g PSNR %g SSIM %g\n", m.RMSE, m.MaxAbs, m.PSNR, m.SSIM);
  Check(std::isnan(m.RMSE) && std::isnan(m.MaxAbs) && std::isnan(m.PSNR) && std::isnan(m.SSIM),
    "size mismatch does not give NaN in all fields");
}

void TestFromVTK()
{
  std::printf("FromVTK\n");
  vtkNew<vtkFloatArray> floats;
  floats->SetNumberOfComponents(4);
  floats->SetNumberOfTuples(3 * 2);
  for (vtkIdType i = 0; i < 4 * 3 * 2; ++i)
  {
    floats->SetValue(i, 0.125f * static_cast<float>(i));
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 2, 1);
  image->GetPointData()->SetScalars(floats);
  dovr::ImageRGBA converted = dovr::FromVTK(image);
  Check(converted.Width == 3 && converted.Height == 2, "FromVTK: wrong size");
  Check(converted.Pixels.size() == 24 && converted.At(2, 1)[3] == 0.125f * 23,
    "FromVTK: wrong pixel values");

  vtkNew<vtkUnsignedCharArray> bytes;
  bytes->SetNumberOfComponents(4);
  bytes->SetNumberOfTuples(3 * 2);
  for (vtkIdType i = 0; i < 4 * 3 * 2; ++i)
  {
    bytes->SetValue(i, static_cast<unsigned char>(i));
  }
  image->GetPointData()->SetScalars(bytes);
  converted = dovr::FromVTK(image);
  Check(converted.Width == 3 && converted.Height == 2 && converted.At(1, 1)[2] == 18.0f,
    "FromVTK: unsigned char image not converted");

  vtkNew<vtkFloatArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(3 * 2);
  rgb->FillValue(0.0f);
  image->GetPointData()->SetScalars(rgb);
  Check(dovr::FromVTK(image).Empty(), "FromVTK of a 3-component image is not empty");
  Check(dovr::FromVTK(nullptr).Empty(), "FromVTK of nullptr is not empty");
}

bool SameBits(const dovr::ImageRGBA& a, const dovr::ImageRGBA& b)
{
  return a.Width == b.Width && a.Height == b.Height && a.Pixels.size() == b.Pixels.size() &&
    std::memcmp(a.Pixels.data(), b.Pixels.data(), a.Pixels.size() * sizeof(float)) == 0;
}

void TestEXR(const std::filesystem::path& dir)
{
  std::printf("EXR\n");
  std::mt19937 rng(7);
  // Not square, values outside [0, 1] and special values, to catch stride,
  // orientation and conversion slips.
  dovr::ImageRGBA image = RandomImage(37, 23, rng);
  for (float& v : image.Pixels)
  {
    v = 4.0f * v - 1.5f;
  }
  image.At(0, 0)[0] = std::numeric_limits<float>::denorm_min();
  image.At(0, 0)[1] = std::numeric_limits<float>::max();
  image.At(0, 0)[2] = -0.0f;
  image.At(36, 22)[0] = std::numeric_limits<float>::infinity();
  image.At(36, 22)[1] = -std::numeric_limits<float>::infinity();
  image.At(36, 22)[3] = 1e-30f;

  const std::string path = (dir / "roundtrip.exr").string();
  Check(dovr::WriteEXR(image, path), "WriteEXR failed");
  Check(!std::filesystem::exists(path + ".part"), "WriteEXR left its .part file");
  dovr::ImageRGBA back;
  Check(dovr::ReadEXR(path, back), "ReadEXR of the written file failed");
  const bool same = SameBits(image, back);
  std::printf("  round trip 37x23: %s\n", same ? "bit-exact" : "DIFFERENT");
  Check(same, "EXR round trip is not bit-exact");

  dovr::ImageRGBA untouched = ConstantImage(2, 2, 0.5f);
  Check(!dovr::ReadEXR((dir / "missing.exr").string(), untouched),
    "ReadEXR of a missing file returned true");
  const std::string garbage = (dir / "garbage.exr").string();
  {
    std::ofstream out(garbage, std::ios::binary);
    std::mt19937 bytes(8);
    for (int i = 0; i < 4096; ++i)
    {
      out.put(static_cast<char>(bytes() & 0xff));
    }
  }
  Check(!dovr::ReadEXR(garbage, untouched), "ReadEXR of a garbage file returned true");
  // A real EXR cut short.
  const std::string truncated = (dir / "truncated.exr").string();
  std::filesystem::copy_file(path, truncated);
  std::filesystem::resize_file(truncated, std::filesystem::file_size(path) / 2);
  Check(!dovr::ReadEXR(truncated, untouched), "ReadEXR of a truncated file returned true");
  Check(SameBits(untouched, ConstantImage(2, 2, 0.5f)), "failed ReadEXR changed its output");

  Check(!dovr::WriteEXR(dovr::ImageRGBA(), (dir / "empty.exr").string()),
    "WriteEXR of an empty image returned true");
}

// Reads an 8-bit RGB PNG; returns the pixel at (x, y) (y from the bottom).
bool ReadPNGPixel(const std::string& path, int x, int y, int width, int height, int rgb[3])
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    return false;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != width || dims[1] != height || image->GetNumberOfScalarComponents() < 3 ||
    image->GetScalarType() != VTK_UNSIGNED_CHAR)
  {
    return false;
  }
  const unsigned char* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = p[c];
  }
  return true;
}

void CheckPixel(const std::string& path, int x, int y, int width, int height, int r, int g, int b,
  const char* what)
{
  int rgb[3] = { -1, -1, -1 };
  const bool read = ReadPNGPixel(path, x, y, width, height, rgb);
  std::printf(
    "  %-44s (%d, %d, %d) (expected (%d, %d, %d))\n", what, rgb[0], rgb[1], rgb[2], r, g, b);
  if (!read || rgb[0] != r || rgb[1] != g || rgb[2] != b)
  {
    std::printf("ERROR: %s: (%d, %d, %d), expected (%d, %d, %d)%s\n", what, rgb[0], rgb[1], rgb[2],
      r, g, b, read ? "" : " (file not read)");
    ++Failures;
  }
}

void TestPNG(const std::filesystem::path& dir)
{
  std::printf("PNG\n");
  const int w = 5;
  const int h = 3;
  dovr::ImageRGBA image = MakeImage(w, h); // transparent black
  float* red = image.At(0, 0);             // bottom left: opaque red
  red[0] = 1.0f;
  red[3] = 1.0f;
  float* half = image.At(4, 2); // top right: half-transparent, premultiplied
  half[0] = 0.25f;
  half[3] = 0.5f;
  float* hot = image.At(2, 1); // out of range both ways
  hot[0] = 2.0f;
  hot[1] = -1.0f;
  hot[2] = 0.5f;
  hot[3] = 1.0f;

  const double black[3] = { 0.0, 0.0, 0.0 };
  const std::string path = (dir / "image.png").string();
  Check(dovr::WritePNG(image, path, black), "WritePNG failed");
  Check(!std::filesystem::exists(path + ".part"), "WritePNG left its .part file");
  CheckPixel(path, 0, 0, w, h, 255, 0, 0, "opaque red over black");
  CheckPixel(path, 4, 2, w, h, 64, 0, 0, "(0.25, 0, 0, 0.5) over black");
  CheckPixel(path, 2, 1, w, h, 255, 0, 128, "(2, -1, 0.5, 1) clamped");
  CheckPixel(path, 1, 0, w, h, 0, 0, 0, "transparent over black");

  const double blue[3] = { 0.0, 0.0, 0.4 };
  Check(dovr::WritePNG(image, path, blue), "WritePNG (overwrite) failed");
  CheckPixel(path, 4, 2, w, h, 64, 0, 51, "(0.25, 0, 0, 0.5) over (0, 0, 0.4)");
  CheckPixel(path, 1, 0, w, h, 0, 0, 102, "transparent over (0, 0, 0.4)");
  CheckPixel(path, 0, 0, w, h, 255, 0, 0, "opaque red over (0, 0, 0.4)");

  // A folder that does not exist: false, and nothing left behind.
  const std::string nowhere = (dir / "no-such-folder" / "image.png").string();
  Check(!dovr::WritePNG(image, nowhere, black), "WritePNG into a missing folder returned true");
}

void TestErrorMap(const std::filesystem::path& dir)
{
  std::printf("error map\n");
  const int w = 4;
  const int h = 2;
  const dovr::ImageRGBA ref = ConstantImage(w, h, 0.25f);
  dovr::ImageRGBA test = ref;
  test.At(1, 0)[1] = 0.75f;               // error 0.5 = fullScale in G -> white
  test.At(2, 0)[2] = 2.0f;                // above full scale -> white
  test.At(3, 0)[0] = 0.25f + 0.5f / 3.0f; // a third of full scale -> red
  test.At(0, 1)[3] = 0.0f;                // alpha only -> black
  test.At(1, 1)[0] = 0.375f;              // quarter of full scale -> (191, 0, 0)
  const std::string path = (dir / "error.png").string();
  Check(dovr::WriteErrorMap(test, ref, path, 0.5), "WriteErrorMap failed");
  Check(!std::filesystem::exists(path + ".part"), "WriteErrorMap left its .part file");
  CheckPixel(path, 0, 0, w, h, 0, 0, 0, "zero error");
  CheckPixel(path, 1, 0, w, h, 255, 255, 255, "error = fullScale");
  CheckPixel(path, 2, 0, w, h, 255, 255, 255, "error > fullScale");
  CheckPixel(path, 3, 0, w, h, 255, 0, 0, "error = fullScale / 3");
  CheckPixel(path, 0, 1, w, h, 0, 0, 0, "alpha-only difference");
  CheckPixel(path, 1, 1, w, h, 191, 0, 0, "error = fullScale / 4");

  const std::string mismatch = (dir / "mismatch.png").string();
  Check(!dovr::WriteErrorMap(ConstantImage(4, 3, 0.0f), ref, mismatch, 0.5),
    "WriteErrorMap of different sizes returned true");
  Check(!std::filesystem::exists(mismatch), "WriteErrorMap of different sizes wrote a file");
}
}

int TestImageMetrics()
{
  TestIdentical();
  TestConstantOffset();
  TestOnePixel();
  TestSSIM();
  TestAlphaIgnored();
  TestSizeMismatch();
  TestFromVTK();

  std::error_code ec;
  std::string pattern =
    (std::filesystem::temp_directory_path(ec) / "dovrImageMetrics-XXXXXX").string();
  if (ec || !mkdtemp(pattern.data()))
  {
    std::printf("ERROR: cannot make a temporary folder from %s\n", pattern.c_str());
    return 1;
  }
  const std::filesystem::path dir(pattern);
  TestEXR(dir);
  TestPNG(dir);
  TestErrorMap(dir);
  std::filesystem::remove_all(dir, ec);

  if (Failures > 0)
  {
    std::printf("%d check(s) failed\n", Failures);
    return 1;
  }
  std::printf("all checks passed\n");
  return 0;
}
