/**
 * @file vtkDOTextures.h
 * @brief Texture set-up shared by the mapper's pieces: clamp-to-edge
 * wrapping, one filter for both directions, parameters sent once.
 */

#ifndef vtkDOTextures_h
#define vtkDOTextures_h

class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkTextureObject;

namespace vtkDOTextures
{
/// Context, clamp-to-edge wrapping and linear or nearest filtering (not sent yet).
void SetSampling(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, bool linear);

/// Bind the texture for a moment to send the sampling parameters.
void SendParameters(vtkTextureObject* texture);

/// Replace the texture by a 3D one of `components` channels from `data` (vtkType).
bool Create3D(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, const int dims[3],
  int components, int vtkType, void* data, bool linear);

/// Replace the texture by a width x rows float table of `components` channels.
bool CreateTable(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, int width,
  int components, float* data, int rows = 1);

/// Allocate an empty float 2D texture (a render target).
bool Allocate2D(vtkTextureObject* texture, vtkOpenGLRenderWindow* context, int width, int height,
  int components, bool linear);

/// Draw into colour attachments 0 .. count - 1 of the bound framebuffer.
/// vtkOpenGLState re-reads only the first draw buffer when a framebuffer is
/// bound, so its cache of the others can be stale: this sets another list
/// first, which forces the wanted one through.
void DrawBuffers(vtkOpenGLState* state, int count);
}

#endif
