// Headless rendering on the CPU: OSMesa (Mesa llvmpipe) with a GL 4.5 core
// context. One draw writes RGB (the parts' colours under simple lighting), an
// integer instance-id image and depth; depth is read back as metres along the
// optical axis, clamped to [min_depth, max_depth] as Habitat's depth sensor does.
//
// One Renderer per worker thread (each owns its context); contexts in parallel
// threads work. OSMesa and GL stay inside this module (pimpl).
#pragma once

#include <memory>

#include "scenes/mesh/house_mesh.h"
#include "sim/api/types.h"

namespace zsn::sim {

struct RendererConfig {
  api::SensorSpec sensor;
  bool rgb = true;        // read back colour
  bool depth = true;      // read back depth
  bool instance = true;   // read back instance ids
  bool ceilings = true;   // draw ceiling parts
  // Leave out of the draw the parts whose bounding box lies wholly outside the
  // view frustum (they could give no fragment). The images are the same with
  // it off (a test checks byte for byte); vertex work dominates on llvmpipe at
  // small images and a view sees about a fifth of a house.
  bool cull = true;
  // llvmpipe's rasterizer threads (LP_NUM_THREADS), process-wide and read when
  // the first context is made; an LP_NUM_THREADS already in the environment
  // wins. 0 rasterizes in the calling thread: per worker that is about twice as
  // fast for small frames on 2 cores (docs/performance.md), and workers scale.
  // -1 leaves llvmpipe's default (one per core).
  int rasterizer_threads = 0;
  bool operator==(const RendererConfig& o) const {
    return sensor == o.sensor && rgb == o.rgb && depth == o.depth && instance == o.instance && ceilings == o.ceilings &&
           cull == o.cull && rasterizer_threads == o.rasterizer_threads;
  }
};

// What the renderer draws at a pose: the robot's images (RGB, depth) and the
// simulator's own instance-id image (ground truth: for the detector and the
// harness's judging of detections, never handed to an agent).
struct Frame {
  api::Image<uint8_t> rgb;        // 3 channels
  api::Image<float> depth;        // the depth contract of api::Observation
  api::Image<uint32_t> instance;  // instance id per pixel (0 = structure or nothing)
  api::Pose pose;                 // the camera's
};

class Renderer {
 public:
  // Uploads the mesh. Throws zsn::Error if no GL 4.5 context can be made.
  static std::unique_ptr<Renderer> Make(const scenes::HouseMesh& mesh, const RendererConfig& config);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the view of a camera at `pose` (camera_height above the floor,
  // looking level along yaw) into the frame's images.
  void Render(const api::Pose& pose, Frame* out);

  const RendererConfig& config() const;
  size_t triangles() const;
  // Triangles handed to the last Render's draw (all of them without culling).
  size_t drawn_triangles() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The OpenGL implementation OSMesa gives (GL_VERSION and GL_RENDERER of a
// 1 x 1 context, e.g. "4.5 (Core Profile) Mesa 22.3.6; llvmpipe ..."), or why
// none could be made; for run.json. The calling thread's current context is kept.
std::string GlVersion();

}  // namespace zsn::sim
