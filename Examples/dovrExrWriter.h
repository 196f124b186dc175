/**
 * Minimal OpenEXR output for dovr-render: linear float RGBA, written with
 * OpenEXR's Imf API as FLOAT channels R, G, B, A (ZIP compression).
 */

#ifndef dovrExrWriter_h
#define dovrExrWriter_h

#include <string>

namespace dovr
{

/**
 * Writes a width x height image of 4 floats per pixel, rows ordered bottom to
 * top as VTK stores them (the file gets the usual top-to-bottom order).
 * Returns false and sets `error` on failure.
 */
bool WriteExrRgba(
  const std::string& path, int width, int height, const float* rgba, std::string& error);

} // namespace dovr

#endif
