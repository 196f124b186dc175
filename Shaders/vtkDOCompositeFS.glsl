//VTK::System::Dec
//VTK::Output::Dec

// Puts the volume's premultiplied eye buffer over what the renderer already
// drew; the caller blends with (ONE, ONE_MINUS_SRC_ALPHA). The quad covers the
// volume's screen rectangle, which sits at rectangle.xy (size rectangle.zw) in
// the eye buffer's texture coordinates.

in vec2 texCoord;

uniform sampler2D eyeBuffer;
uniform vec4 rectangle;

void main()
{
  gl_FragData[0] = texture(eyeBuffer, rectangle.xy + texCoord * rectangle.zw);
}
