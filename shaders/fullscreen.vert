#version 330 core
// One triangle that covers the whole viewport, made from gl_VertexID alone (no vertex buffer):
// corners (-1,-1), (3,-1), (-1,3); the part outside the viewport is clipped away.

out vec2 imageUv;

void main() {
    vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    vec2 uv = 0.5 * corner + 0.5;
    // The uploaded image has row 0 at the top (gnomon::FrameOutput) and glTexSubImage2D puts
    // the first row at t = 0, the bottom of GL's texture space: flip t.
    imageUv = vec2(uv.x, 1.0 - uv.y);
    gl_Position = vec4(corner, 0.0, 1.0);
}
