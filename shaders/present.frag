#version 330 core
// Shows the traced image as it is.
//
// sRGB is handled once, by the module's encoder: gnomon::FrameOutput::color is already
// sRGB-encoded RGBA8. So the texture is GL_RGBA8 (not GL_SRGB8_ALPHA8: sampling must not
// decode), the default framebuffer is not sRGB and GL_FRAMEBUFFER_SRGB stays off (writing must
// not encode), and the bytes reach the screen, and glReadPixels, unchanged. Dear ImGui's
// colours are made for exactly such a framebuffer, so the UI drawn over it looks as designed.

in vec2 imageUv;
uniform sampler2D image;
out vec4 color;

void main() {
    color = texture(image, imageUv);
}
