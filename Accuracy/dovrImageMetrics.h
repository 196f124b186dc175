/**
 * @file dovrImageMetrics.h
 * @brief Linear float RGBA images and the error metrics that compare them.
 *
 * Images are what vtkDirectionalOcclusionVolumeMapper::GetFloatImage() gives
 * and the reference renderer makes: premultiplied RGB and alpha, 4 floats per
 * pixel, rows bottom to top. Metrics compare the RGB channels (the image
 * composited over black) with a peak value of 1.
 */

#ifndef dovrImageMetrics_h
#define dovrImageMetrics_h

#include <string>
#include <vector>

class vtkImageData;

namespace dovr
{
struct ImageRGBA
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Pixels; // 4 * Width * Height

  bool Empty() const { return this->Width <= 0 || this->Height <= 0; }
  float* At(int x, int y) { return &this->Pixels[4 * (static_cast<size_t>(y) * this->Width + x)]; }
  const float* At(int x, int y) const
  {
    return &this->Pixels[4 * (static_cast<size_t>(y) * this->Width + x)];
  }
};

/// A 4-component float vtkImageData (e.g. the mapper's FloatImage) as an ImageRGBA.
ImageRGBA FromVTK(vtkImageData* image);

struct ErrorMetrics
{
  double RMSE = 0.0;   // root mean square over RGB of all pixels
  double MaxAbs = 0.0; // largest absolute RGB difference
  double PSNR = 0.0;   // 10 log10(1 / MSE), dB; +infinity for equal images
  double SSIM = 1.0;   // mean SSIM of the luminance (Rec. 709), 11x11 Gaussian, sigma 1.5
};

/// Metrics of `test` against `reference` (same size; otherwise all NaN).
ErrorMetrics Compare(const ImageRGBA& test, const ImageRGBA& reference);

/// Linear float EXR (FLOAT channels R, G, B, A). Return false on failure.
bool WriteEXR(const ImageRGBA& image, const std::string& path);
bool ReadEXR(const std::string& path, ImageRGBA& image);

/// 8-bit PNG of the RGB channels over `background` (clamped, no gamma, like VTK's window).
bool WritePNG(const ImageRGBA& image, const std::string& path, const double background[3]);

/**
 * PNG of |test - reference| (largest RGB difference per pixel), scaled so that
 * `fullScale` maps to white, on a black-to-red-to-yellow-to-white ramp.
 */
bool WriteErrorMap(
  const ImageRGBA& test, const ImageRGBA& reference, const std::string& path, double fullScale);
}

#endif
