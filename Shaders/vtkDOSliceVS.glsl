//VTK::System::Dec

// One view-aligned slice, drawn as a quad over the volume's screen rectangle.
// On a plane of constant eye depth, texture and eye positions are affine in the
// quad's (u, v), so the rasteriser interpolates them exactly.

in vec4 ndCoordIn;
in vec2 texCoordIn;

uniform vec3 textureOrigin;
uniform vec3 textureU;
uniform vec3 textureV;
uniform vec3 eyeOrigin;
uniform vec3 eyeU;
uniform vec3 eyeV;

out vec3 texturePosition;
out vec3 eyePosition;

void main()
{
  gl_Position = ndCoordIn;
  texturePosition = textureOrigin + texCoordIn.x * textureU + texCoordIn.y * textureV;
  eyePosition = eyeOrigin + texCoordIn.x * eyeU + texCoordIn.y * eyeV;
}
