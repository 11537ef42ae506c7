#include "sim/render/renderer.h"

#include "sim/render/camera.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"

namespace zsn::sim {
namespace {

const char* kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 2) in vec4 colour;
layout(location = 3) in uint instance;
uniform mat4 view_projection;
out vec3 v_colour;
flat out uint v_instance;
void main() {
  gl_Position = view_projection * vec4(position, 1.0);
  v_colour = colour.rgb;
  v_instance = instance;
}
)";

const char* kFragmentShader = R"(#version 450 core
in vec3 v_colour;
flat in uint v_instance;
layout(location = 0) out vec4 out_colour;
layout(location = 1) out uint out_instance;
void main() {
  out_colour = vec4(v_colour, 1.0);
  out_instance = v_instance;
}
)";

GLuint Compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(std::string("renderer: shader does not compile: ") + log);
  }
  return s;
}

// 20 bytes a vertex: position, the lit colour as normalised bytes, the
// instance id. Vertex work dominates on llvmpipe at small images, so the
// lighting (a sky light from above and a fixed sun, two-sided) is baked into
// the colours once at upload.
struct Vertex {
  float position[3];
  uint8_t colour[4];
  uint32_t instance;
};

Eigen::Vector3f Lit(const Eigen::Vector3f& colour, const Eigen::Vector3f& normal) {
  const Eigen::Vector3f n = normal.normalized();
  static const Eigen::Vector3f sun = Eigen::Vector3f(0.35f, 0.55f, 0.75f).normalized();
  const float sky = 0.5f + 0.5f * std::abs(n.z());
  const float light = 0.45f + 0.30f * sky + 0.30f * std::abs(n.dot(sun));
  return (colour * light).cwiseMin(Eigen::Vector3f::Ones());
}

// One part's run of the index buffer and the bounding box of its vertices.
struct Chunk {
  GLsizei first = 0;  // in indices
  GLsizei count = 0;
  Eigen::Vector3f lo, hi;
};

// True if no point of the box can be inside the clip volume: all eight
// corners lie outside one of its six planes. Conservative (a box outside the
// frustum but across no single plane is drawn).
bool OutsideFrustum(const Eigen::Matrix4f& vp, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  int outside[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector4f p(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z(), 1.0f);
    const Eigen::Vector4f c = vp * p;
    outside[0] += c.x() < -c.w();
    outside[1] += c.x() > c.w();
    outside[2] += c.y() < -c.w();
    outside[3] += c.y() > c.w();
    outside[4] += c.z() < -c.w();
    outside[5] += c.z() > c.w();
  }
  for (int n : outside) {
    if (n == 8) return true;
  }
  return false;
}

}  // namespace

struct Renderer::Impl {
  RendererConfig config;
  OSMesaContext context = nullptr;
  std::vector<uint8_t> dummy;  // OSMesa wants a buffer even when we draw to an FBO
  GLuint program = 0, vao = 0, vbo = 0, ibo = 0, fbo = 0, colour_rb = 0, instance_rb = 0, depth_rb = 0;
  GLint view_projection_loc = -1;
  GLsizei index_count = 0;
  size_t triangles = 0;
  size_t drawn_triangles = 0;
  std::vector<Chunk> chunks;            // in index order
  std::vector<GLsizei> draw_counts;     // per visible run, reused
  std::vector<const void*> draw_starts;
  std::vector<float> depth_buffer;
  std::vector<uint8_t> rgba_buffer;

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(context, dummy.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw Error("renderer: OSMesaMakeCurrent failed");
    }
  }

  ~Impl() {
    if (!context) return;
    if (OSMesaMakeCurrent(context, dummy.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      glDeleteFramebuffers(1, &fbo);
      const GLuint rbs[3] = {colour_rb, instance_rb, depth_rb};
      glDeleteRenderbuffers(3, rbs);
      glDeleteBuffers(1, &vbo);
      glDeleteBuffers(1, &ibo);
      glDeleteVertexArrays(1, &vao);
      glDeleteProgram(program);
    }
    OSMesaDestroyContext(context);
  }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;
const RendererConfig& Renderer::config() const { return impl_->config; }
size_t Renderer::triangles() const { return impl_->triangles; }
size_t Renderer::drawn_triangles() const { return impl_->drawn_triangles; }

std::unique_ptr<Renderer> Renderer::Make(const scenes::HouseMesh& mesh, const RendererConfig& config) {
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  const api::SensorSpec& s = config.sensor;
  if (s.width <= 0 || s.height <= 0 || s.width > 8192 || s.height > 8192) {
    throw Error("renderer: image size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " is out of range");
  }
  if (config.rasterizer_threads >= 0) {
    ::setenv("LP_NUM_THREADS", std::to_string(config.rasterizer_threads).c_str(), /*overwrite=*/0);
  }
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  impl->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl->context) throw Error("renderer: OSMesa could not create a GL 4.5 core context");
  impl->dummy.assign(4, 0);
  impl->MakeCurrent();

  // Program.
  const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
  impl->program = glCreateProgram();
  glAttachShader(impl->program, vs);
  glAttachShader(impl->program, fs);
  glLinkProgram(impl->program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(impl->program, GL_LINK_STATUS, &linked);
  if (!linked) throw Error("renderer: shader program does not link");
  impl->view_projection_loc = glGetUniformLocation(impl->program, "view_projection");

  // All parts in one vertex and one index buffer: one draw call per frame.
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  for (const scenes::MeshPart& part : mesh.parts) {
    if (!config.ceilings && part.kind == scenes::MeshKind::kCeiling) continue;
    const uint32_t base = static_cast<uint32_t>(vertices.size());
    if (!part.indices.empty()) {
      Chunk c;
      c.first = static_cast<GLsizei>(indices.size());
      c.count = static_cast<GLsizei>(part.indices.size());
      c.lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
      c.hi = -c.lo;
      for (uint32_t i : part.indices) {
        c.lo = c.lo.cwiseMin(part.vertices[i]);
        c.hi = c.hi.cwiseMax(part.vertices[i]);
      }
      impl->chunks.push_back(c);
    }
    for (size_t i = 0; i < part.vertices.size(); ++i) {
      Vertex v;
      const Eigen::Vector3f lit = Lit(part.colour, part.normals[i]);
      for (int k = 0; k < 3; ++k) {
        v.position[k] = part.vertices[i][k];
        v.colour[k] = static_cast<uint8_t>(std::lround(std::max(0.0f, lit[k]) * 255.0f));
      }
      v.colour[3] = 255;
      v.instance = part.kind == scenes::MeshKind::kObject ? static_cast<uint32_t>(part.instance_id) : 0u;
      vertices.push_back(v);
    }
    for (uint32_t i : part.indices) indices.push_back(base + i);
  }
  impl->index_count = static_cast<GLsizei>(indices.size());
  impl->triangles = indices.size() / 3;
  glGenVertexArrays(1, &impl->vao);
  glBindVertexArray(impl->vao);
  glGenBuffers(1, &impl->vbo);
  glBindBuffer(GL_ARRAY_BUFFER, impl->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &impl->ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, impl->ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, colour)));
  glEnableVertexAttribArray(3);
  glVertexAttribIPointer(3, 1, GL_UNSIGNED_INT, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, instance)));

  // Off-screen targets: colour, instance id, depth.
  glGenFramebuffers(1, &impl->fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, impl->fbo);
  auto storage = [&](GLuint* rb, GLenum format, GLenum attachment) {
    glGenRenderbuffers(1, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, *rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, s.width, s.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, *rb);
  };
  storage(&impl->colour_rb, GL_RGBA8, GL_COLOR_ATTACHMENT0);
  storage(&impl->instance_rb, GL_R32UI, GL_COLOR_ATTACHMENT1);
  storage(&impl->depth_rb, GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
  const GLenum draw_buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, draw_buffers);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw Error("renderer: the off-screen framebuffer is incomplete");
  }
  glViewport(0, 0, s.width, s.height);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // thin parts are seen from both sides
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

void Renderer::Render(const api::Pose& pose, Frame* out) {
  Impl& r = *impl_;
  const api::SensorSpec& s = r.config.sensor;
  r.MakeCurrent();
  const Eigen::Matrix4f vp = ViewProjection(pose, s);

  glBindFramebuffer(GL_FRAMEBUFFER, r.fbo);
  const float sky[4] = {0.75f, 0.8f, 0.85f, 1.0f};
  const GLuint zero[4] = {0, 0, 0, 0};
  const float far_depth = 1.0f;
  glClearBufferfv(GL_COLOR, 0, sky);
  glClearBufferuiv(GL_COLOR, 1, zero);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  glUseProgram(r.program);
  glUniformMatrix4fv(r.view_projection_loc, 1, GL_FALSE, vp.data());
  glBindVertexArray(r.vao);
  if (!r.config.cull) {
    glDrawElements(GL_TRIANGLES, r.index_count, GL_UNSIGNED_INT, nullptr);
    r.drawn_triangles = r.triangles;
  } else {
    // The visible parts in their order in the buffer (so equal depths resolve
    // as in one draw of everything), neighbouring ones as one run.
    r.draw_counts.clear();
    r.draw_starts.clear();
    GLsizei next = -1;  // the index after the last run
    size_t drawn = 0;
    for (const Chunk& c : r.chunks) {
      if (OutsideFrustum(vp, c.lo, c.hi)) continue;
      drawn += static_cast<size_t>(c.count);
      if (c.first == next) {
        r.draw_counts.back() += c.count;
      } else {
        r.draw_counts.push_back(c.count);
        r.draw_starts.push_back(reinterpret_cast<const void*>(static_cast<uintptr_t>(c.first) * sizeof(uint32_t)));
      }
      next = c.first + c.count;
    }
    if (!r.draw_counts.empty()) {
      glMultiDrawElements(GL_TRIANGLES, r.draw_counts.data(), GL_UNSIGNED_INT, r.draw_starts.data(),
                          static_cast<GLsizei>(r.draw_counts.size()));
    }
    r.drawn_triangles = drawn / 3;
  }

  const int w = s.width, h = s.height;
  const size_t n = static_cast<size_t>(w) * h;
  if (r.config.rgb) {
    out->rgb.width = w;
    out->rgb.height = h;
    out->rgb.channels = 3;
    out->rgb.data.resize(n * 3);
    // RGBA is the target's own format (llvmpipe's fast path); drop alpha here.
    r.rgba_buffer.resize(n * 4);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, r.rgba_buffer.data());
    const uint8_t* src = r.rgba_buffer.data();
    uint8_t* dst = out->rgb.data.data();
    for (size_t i = 0; i < n; ++i) {
      dst[3 * i] = src[4 * i];
      dst[3 * i + 1] = src[4 * i + 1];
      dst[3 * i + 2] = src[4 * i + 2];
    }
  }
  if (r.config.instance) {
    out->instance.width = w;
    out->instance.height = h;
    out->instance.channels = 1;
    out->instance.data.resize(n);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, out->instance.data.data());
  }
  if (r.config.depth) {
    r.depth_buffer.resize(n);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, r.depth_buffer.data());
    out->depth.width = w;
    out->depth.height = h;
    out->depth.channels = 1;
    out->depth.data.resize(n);
    const float lo = static_cast<float>(s.min_depth), hi = static_cast<float>(s.max_depth);
    const float a = static_cast<float>(kNearPlane * kFarPlane), b = static_cast<float>(kFarPlane - kNearPlane),
                c = static_cast<float>(kFarPlane);
    for (int y = 0; y < h; ++y) {
      const float* src = r.depth_buffer.data() + static_cast<size_t>(y) * w;
      float* dst = out->depth.data.data() + static_cast<size_t>(y) * w;
      for (int x = 0; x < w; ++x) {
        const float d = src[x];
        const float z = d >= 1.0f ? hi : a / (c - d * b);  // window depth to metres along the axis
        dst[x] = std::min(hi, std::max(lo, z));
      }
    }
  }
  out->pose = pose;
}

std::string GlVersion() {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  OSMesaContext previous = OSMesaGetCurrentContext();
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context) return "unavailable (no OSMesa GL 4.5 core context)";
  std::vector<uint8_t> pixel(4, 0);
  std::string out = "unavailable (OSMesaMakeCurrent failed)";
  if (OSMesaMakeCurrent(context, pixel.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    out = std::string(version ? version : "?") + "; " + (renderer ? renderer : "?");
  }
  OSMesaDestroyContext(context);
  (void)previous;  // a renderer makes its own context current before each use
  return out;
}

}  // namespace zsn::sim
