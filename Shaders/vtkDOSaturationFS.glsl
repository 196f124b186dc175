//VTK::System::Dec
//VTK::Output::Dec

// Early termination of the whole sweep: drawn over the screen rectangle inside
// an occlusion query after an eye pass, it lets through only the pixels whose
// accumulated opacity is still below the termination threshold. None passing
// means every ray has stopped and the remaining slices are skipped.

in vec2 texCoord; // over the screen rectangle

uniform sampler2D eyeBuffer;
uniform vec4 rectangle; // the screen rectangle in eye-buffer pixels: x, y, width, height
uniform float terminationOpacity;

void main()
{
  ivec2 pixel = ivec2(rectangle.xy + texCoord * rectangle.zw);
  if (texelFetch(eyeBuffer, pixel, 0).a >= terminationOpacity)
  {
    discard;
  }
  gl_FragData[0] = vec4(0.0);
}
