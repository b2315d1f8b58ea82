#include "render/gl_renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "render/geometry.hpp"
#include "render/text.hpp"

namespace cohdem::render {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;
uniform vec4 map;  // scale and offset from the coordinates to normalized device coordinates
out vec4 v_color;
void main() {
  gl_Position = vec4(position * map.xy + map.zw, 0.0, 1.0);
  v_color = color;
})";

const char* kFragmentShader = R"(#version 330 core
in vec4 v_color;
out vec4 out_color;
void main() { out_color = v_color; })";

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("render: " + what); }

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    fail(std::string("shader compilation failed: ") + log);
  }
  return s;
}

// One OSMesa core-profile context for the process: creating one costs more than a picture.
struct Context {
  OSMesaContext ctx = nullptr;
  unsigned char dummy[4] = {0, 0, 0, 0};
  GLuint program = 0, vao = 0, vbo = 0;
  GLint map = -1;

  Context() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) fail("cannot create an OSMesa OpenGL 3.3 core context");
    if (!OSMesaMakeCurrent(ctx, dummy, GL_UNSIGNED_BYTE, 1, 1)) fail("cannot make the OSMesa context current");
    program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) fail("shader program does not link");
    map = glGetUniformLocation(program, "map");
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(2 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
  }
  ~Context() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};

Context& context() {
  static Context c;
  return c;
}

// Multisampled framebuffer and its single-sample resolve target, freed on scope exit.
struct Framebuffers {
  GLuint msaa = 0, resolved = 0, msaa_color = 0, resolved_color = 0;
  Framebuffers(int w, int h, int samples) {
    glGenRenderbuffers(1, &msaa_color);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    glGenFramebuffers(1, &msaa);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      fail("multisampled framebuffer incomplete");
    glGenRenderbuffers(1, &resolved_color);
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &resolved);
    glBindFramebuffer(GL_FRAMEBUFFER, resolved);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_color);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("framebuffer incomplete");
  }
  ~Framebuffers() {
    glDeleteFramebuffers(1, &msaa);
    glDeleteFramebuffers(1, &resolved);
    glDeleteRenderbuffers(1, &msaa_color);
    glDeleteRenderbuffers(1, &resolved_color);
  }
};

void draw(const Context& c, const std::vector<Vertex>& v, const float map[4]) {
  if (v.empty()) return;
  glUniform4fv(c.map, 1, map);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(v.size()));
}

}  // namespace

Image render_picture(const Picture& p, const RenderOptions& options) {
  const int w = p.width, h = p.height;
  if (w <= 0 || h <= 0) fail("image size " + std::to_string(w) + " x " + std::to_string(h) + " is not positive");
  Context& c = context();
  GLint max_size = 0, max_samples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (w > max_size || h > max_size)
    fail("image size " + std::to_string(w) + " x " + std::to_string(h) + " above the maximum " +
         std::to_string(max_size));
  const int samples = std::max(1, std::min(options.samples, int(max_samples)));
  Framebuffers fb(w, h, samples);

  glBindFramebuffer(GL_FRAMEBUFFER, fb.msaa);
  glUseProgram(c.program);
  glBindVertexArray(c.vao);
  glBindBuffer(GL_ARRAY_BUFFER, c.vbo);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glViewport(0, 0, w, h);
  glClearColor(p.background.r, p.background.g, p.background.b, p.background.a);
  glClear(GL_COLOR_BUFFER_BIT);

  // World geometry, clipped to the viewport (GL counts rows from the bottom).
  const int vx = p.viewport[0], vy = h - p.viewport[1] - p.viewport[3], vw = p.viewport[2], vh = p.viewport[3];
  const double ww = p.world[2] - p.world[0], wh = p.world[3] - p.world[1];
  TriangleList world(ww / vw, p.world[0], p.world[1]);
  for (const Disk& d : p.disks) world.disk(d);
  for (const Segment& s : p.segments) world.segment(s);
  glViewport(vx, vy, vw, vh);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vx, vy, vw, vh);
  const float world_map[4] = {float(2 / ww), float(2 / wh), -1.0f, -1.0f};
  draw(c, world.vertices(), world_map);
  glDisable(GL_SCISSOR_TEST);

  // Overlay in pixels from the top-left.
  TriangleList overlay(1.0, 0.0, 0.0);
  for (const Segment& s : p.overlay) overlay.segment(s);
  glViewport(0, 0, w, h);
  const float pixel_map[4] = {2.0f / w, -2.0f / h, -1.0f, 1.0f};
  draw(c, overlay.vertices(), pixel_map);

  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.msaa);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb.resolved);
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.resolved);
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.resize(std::size_t(w) * h * 4);
  std::vector<std::uint8_t> rows(image.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  glFinish();
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) fail("OpenGL error " + std::to_string(error));
  for (int y = 0; y < h; ++y)
    std::copy_n(&rows[std::size_t(h - 1 - y) * w * 4], std::size_t(w) * 4, &image.rgba[std::size_t(y) * w * 4]);
  for (const Label& l : p.labels) draw_text(image, l);
  return image;
}

}  // namespace cohdem::render
