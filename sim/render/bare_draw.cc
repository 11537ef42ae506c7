#include "sim/render/bare_draw.h"

#include "sim/render/camera.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/error.h"

namespace zsn::sim {

struct BareDraw::Impl {
  api::SensorSpec sensor;
  OSMesaContext context = nullptr;
  std::vector<uint8_t> dummy = std::vector<uint8_t>(4);
  std::vector<uint8_t> rgba;
  std::vector<float> depth;
  GLuint program = 0, vao = 0, vbo = 0, ibo = 0, fbo = 0, rb[2] = {0, 0};
  GLint mvp = -1;
  GLsizei count = 0;
  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }
};

BareDraw::BareDraw(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BareDraw::~BareDraw() = default;
size_t BareDraw::triangles() const { return static_cast<size_t>(impl_->count / 3); }

std::unique_ptr<BareDraw> BareDraw::Make(const scenes::HouseMesh& mesh, const api::SensorSpec& sensor) {
  auto b = std::make_unique<Impl>();
  b->sensor = sensor;
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  ::setenv("LP_NUM_THREADS", "0", 0);  // as the renderer's default, for a like-for-like limit
  b->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!b->context || !OSMesaMakeCurrent(b->context, b->dummy.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw Error("bare draw: no GL 4.5 core context");
  }
  const char* vs_src = "#version 450 core\nlayout(location=0) in vec3 p; uniform mat4 mvp;\n"
                       "void main(){ gl_Position = mvp * vec4(p, 1.0); }\n";
  const char* fs_src = "#version 450 core\nout vec4 c; void main(){ c = vec4(0.5, 0.5, 0.5, 1.0); }\n";
  const GLuint vs = glCreateShader(GL_VERTEX_SHADER), fs = glCreateShader(GL_FRAGMENT_SHADER);
  glShaderSource(vs, 1, &vs_src, nullptr);
  glShaderSource(fs, 1, &fs_src, nullptr);
  glCompileShader(vs);
  glCompileShader(fs);
  b->program = glCreateProgram();
  glAttachShader(b->program, vs);
  glAttachShader(b->program, fs);
  glLinkProgram(b->program);
  b->mvp = glGetUniformLocation(b->program, "mvp");
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  for (const scenes::MeshPart& part : mesh.parts) {
    const uint32_t base = static_cast<uint32_t>(positions.size() / 3);
    for (const auto& v : part.vertices) positions.insert(positions.end(), {v.x(), v.y(), v.z()});
    for (uint32_t i : part.indices) indices.push_back(base + i);
  }
  b->count = static_cast<GLsizei>(indices.size());
  glGenVertexArrays(1, &b->vao);
  glBindVertexArray(b->vao);
  glGenBuffers(1, &b->vbo);
  glBindBuffer(GL_ARRAY_BUFFER, b->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &b->ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b->ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glGenFramebuffers(1, &b->fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, b->fbo);
  glGenRenderbuffers(2, b->rb);
  glBindRenderbuffer(GL_RENDERBUFFER, b->rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, sensor.width, sensor.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, b->rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, b->rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, sensor.width, sensor.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, b->rb[1]);
  glViewport(0, 0, sensor.width, sensor.height);
  glEnable(GL_DEPTH_TEST);
  b->rgba.resize(static_cast<size_t>(sensor.width) * sensor.height * 4);
  b->depth.resize(static_cast<size_t>(sensor.width) * sensor.height);
  return std::unique_ptr<BareDraw>(new BareDraw(std::move(b)));
}

void BareDraw::Draw(const api::Pose& pose) {
  Impl& b = *impl_;
  OSMesaMakeCurrent(b.context, b.dummy.data(), GL_UNSIGNED_BYTE, 1, 1);
  const api::SensorSpec& s = b.sensor;
  const Eigen::Matrix4f mvp = ViewProjection(pose, s);
  glBindFramebuffer(GL_FRAMEBUFFER, b.fbo);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(b.program);
  glUniformMatrix4fv(b.mvp, 1, GL_FALSE, mvp.data());
  glBindVertexArray(b.vao);
  glDrawElements(GL_TRIANGLES, b.count, GL_UNSIGNED_INT, nullptr);
  glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, b.rgba.data());
  glReadPixels(0, 0, s.width, s.height, GL_DEPTH_COMPONENT, GL_FLOAT, b.depth.data());
}

}  // namespace zsn::sim
