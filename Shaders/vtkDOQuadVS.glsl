//VTK::System::Dec

// The screen quad of the composite pass: the render window's quad buffer
// gives normalised device coordinates and texture coordinates in [0, 1].

in vec4 ndCoordIn;
in vec2 texCoordIn;

out vec2 texCoord;

void main()
{
  gl_Position = ndCoordIn;
  texCoord = texCoordIn;
}
