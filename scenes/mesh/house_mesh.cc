#include "scenes/mesh/house_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "scenes/mesh/furniture_models.h"
#include "scenes/topdown/topdown.h"
#include "core/error.h"
#include "core/log.h"

namespace zsn::scenes {
namespace {

using Eigen::Vector3f;

Vector3f CategoryColour(api::ObjectCategory c) {
  // A fixed pleasant palette by category id.
  static const float palette[][3] = {
      {0.55f, 0.36f, 0.22f}, {0.62f, 0.45f, 0.30f}, {0.80f, 0.30f, 0.30f}, {0.70f, 0.60f, 0.45f},
      {0.85f, 0.55f, 0.35f}, {0.35f, 0.40f, 0.65f}, {0.75f, 0.70f, 0.85f}, {0.50f, 0.35f, 0.25f},
      {0.25f, 0.60f, 0.30f}, {0.90f, 0.90f, 0.92f}, {0.95f, 0.95f, 0.95f}, {0.45f, 0.30f, 0.20f},
      {0.40f, 0.65f, 0.80f}, {0.10f, 0.10f, 0.12f}, {0.80f, 0.85f, 0.90f}, {0.92f, 0.92f, 0.95f},
      {0.55f, 0.55f, 0.58f}, {0.45f, 0.25f, 0.20f}, {0.30f, 0.30f, 0.35f}, {0.60f, 0.40f, 0.30f},
      {0.70f, 0.30f, 0.50f}};
  const int n = sizeof(palette) / sizeof(palette[0]);
  const float* p = palette[static_cast<int>(c) % n];
  return {p[0], p[1], p[2]};
}

Vector3f RoomFloorColour(api::RoomType t) {
  const cv::Scalar bgr = RoomColour(t);
  // Muted towards a wooden floor tone so rooms differ but stay plausible.
  return 0.5f * Vector3f(static_cast<float>(bgr[2]), static_cast<float>(bgr[1]), static_cast<float>(bgr[0])) / 255.0f +
         0.5f * Vector3f(0.62f, 0.50f, 0.38f);
}

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

bool InTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return Cross(a, b, p) >= -1e-12 && Cross(b, c, p) >= -1e-12 && Cross(c, a, p) >= -1e-12;
}

void AppendHorizontal(MeshPart& part, const Polygon& poly, float z, bool up) {
  const uint32_t base = static_cast<uint32_t>(part.vertices.size());
  for (const Vec2& p : poly) {
    part.vertices.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), z);
    part.normals.emplace_back(0.0f, 0.0f, up ? 1.0f : -1.0f);
  }
  std::vector<uint32_t> tri = TriangulatePolygon(poly);
  const bool ccw = SignedArea(poly) > 0;
  for (size_t i = 0; i < tri.size(); i += 3) {
    uint32_t a = tri[i], b = tri[i + 1], c = tri[i + 2];
    if (ccw != up) std::swap(b, c);
    part.indices.insert(part.indices.end(), {base + a, base + b, base + c});
  }
}

// The thickness of the wall an opening was drawn into (`fallback` when it names none).
double OpeningDepth(const Layout& layout, const Opening& o, double fallback) {
  if (o.wall >= 0 && o.wall < static_cast<int>(layout.walls.size())) return layout.walls[o.wall].thickness;
  return fallback;
}

// Where an opening passes through a wall: an opening is a passage through the
// building, as deep as the wall it was drawn into; every wall whose solid band
// that passage crosses (parallel to it, the bands overlapping across their
// thickness, the spans overlapping along it) is cut, not only the one the
// opening names. Two rooms whose edges differ in length leave overlapping wall
// pieces behind (RPLAN); a door cut into one of them alone stays shut.
// Returns false when the opening misses the wall; else its interval along the
// wall (from w.a, clipped to the wall and its solid end extensions) and the
// offset of the wall's centre line from the opening's (along the wall's left normal).
bool OpeningThroughWall(const Layout& layout, const Opening& o, const Wall& w, double& t0, double& t1, double& offset) {
  const double len = (w.b - w.a).norm();
  if (len < 1e-6 || o.width() < 1e-6) return false;
  const Vec2 d = (w.b - w.a) / len;
  const Vec2 n(-d.y(), d.x());
  if (std::abs((o.b - o.a).normalized().dot(d)) < 0.99) return false;
  const Vec2 m = 0.5 * (o.a + o.b);
  offset = -(m - w.a).dot(n);
  const double reach = 0.5 * (w.thickness + OpeningDepth(layout, o, w.thickness));
  if (o.wall != w.id && std::abs(offset) >= reach - 0.01) return false;
  if (o.wall == w.id && std::abs(offset) > 0.5 * w.thickness + 0.02) return false;
  t0 = (o.a - w.a).dot(d);
  t1 = (o.b - w.a).dot(d);
  if (t0 > t1) std::swap(t0, t1);
  t0 = std::max(-0.5 * w.thickness, t0);
  t1 = std::min(len + 0.5 * w.thickness, t1);
  return t1 - t0 > 0.05;
}

// The openings on a wall as intervals along it, with their vertical extent.
struct Cut {
  double t0, t1, z0, z1;
};

std::vector<Cut> CutsOnWall(const Layout& layout, const Wall& w) {
  std::vector<Cut> cuts;
  double t0 = 0, t1 = 0, offset = 0;
  for (const Opening& o : layout.doors) {
    if (OpeningThroughWall(layout, o, w, t0, t1, offset)) cuts.push_back({t0, t1, 0.0, std::min(o.height, layout.wall_height)});
  }
  for (const Opening& o : layout.windows) {
    if (OpeningThroughWall(layout, o, w, t0, t1, offset)) {
      cuts.push_back({t0, t1, o.sill, std::min(o.sill + o.height, layout.wall_height)});
    }
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.t0 < b.t0; });
  return cuts;
}

// The floor under a doorway reaches across every wall the door passes through:
// the extent, along the door's left normal, from its centre line.
std::pair<double, double> SillExtent(const Layout& layout, const Opening& door) {
  const double depth = OpeningDepth(layout, door, 0.12);
  double lo = -0.5 * depth, hi = 0.5 * depth;
  const Vec2 dir = (door.b - door.a) / door.width();
  for (const Wall& w : layout.walls) {
    double t0 = 0, t1 = 0, offset = 0;
    if (w.id == door.wall || !OpeningThroughWall(layout, door, w, t0, t1, offset)) continue;
    // offset is along the wall's normal; turn it to the door's.
    const double sign = (w.b - w.a).normalized().dot(dir) > 0 ? 1.0 : -1.0;
    lo = std::min(lo, sign * offset - 0.5 * w.thickness);
    hi = std::max(hi, sign * offset + 0.5 * w.thickness);
  }
  return {lo - 0.03, hi + 0.03};
}

}  // namespace

std::string_view MeshKindName(MeshKind kind) {
  switch (kind) {
    case MeshKind::kFloor: return "floor";
    case MeshKind::kCeiling: return "ceiling";
    case MeshKind::kWall: return "wall";
    case MeshKind::kObject: return "object";
  }
  return "wall";
}

size_t HouseMesh::triangles() const {
  size_t n = 0;
  for (const MeshPart& p : parts) n += p.triangles();
  return n;
}

size_t HouseMesh::vertices() const {
  size_t n = 0;
  for (const MeshPart& p : parts) n += p.vertices.size();
  return n;
}

std::vector<uint32_t> TriangulatePolygon(const Polygon& input) {
  std::vector<uint32_t> out;
  const size_t n = input.size();
  if (n < 3) return out;
  std::vector<uint32_t> idx(n);
  for (size_t i = 0; i < n; ++i) idx[i] = static_cast<uint32_t>(i);
  if (SignedArea(input) < 0) std::reverse(idx.begin(), idx.end());
  size_t guard = 0;
  while (idx.size() > 3 && guard++ < 4 * n * n) {
    bool clipped = false;
    for (size_t i = 0; i < idx.size(); ++i) {
      const uint32_t ia = idx[(i + idx.size() - 1) % idx.size()], ib = idx[i], ic = idx[(i + 1) % idx.size()];
      const Vec2 &a = input[ia], &b = input[ib], &c = input[ic];
      if (Cross(a, b, c) <= 1e-12) continue;  // reflex or degenerate
      bool empty = true;
      for (uint32_t j : idx) {
        if (j == ia || j == ib || j == ic) continue;
        if (InTriangle(input[j], a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.insert(out.end(), {ia, ib, ic});
      idx.erase(idx.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) {
      // Collinear leftovers: drop the flattest vertex.
      size_t best = 0;
      double best_area = 1e18;
      for (size_t i = 0; i < idx.size(); ++i) {
        const double a = std::abs(Cross(input[idx[(i + idx.size() - 1) % idx.size()]], input[idx[i]], input[idx[(i + 1) % idx.size()]]));
        if (a < best_area) {
          best_area = a;
          best = i;
        }
      }
      idx.erase(idx.begin() + static_cast<long>(best));
    }
  }
  if (idx.size() == 3 && Cross(input[idx[0]], input[idx[1]], input[idx[2]]) > 1e-12) {
    out.insert(out.end(), {idx[0], idx[1], idx[2]});
  }
  return out;
}

void AppendBox(MeshPart& part, const Vector3f& centre, const Vector3f& half, float yaw) {
  const float c = std::cos(yaw), s = std::sin(yaw);
  auto world = [&](float x, float y, float z) {
    return Vector3f(centre.x() + c * x - s * y, centre.y() + s * x + c * y, centre.z() + z);
  };
  auto rot = [&](const Vector3f& n) { return Vector3f(c * n.x() - s * n.y(), s * n.x() + c * n.y(), n.z()); };
  // Each face: normal and its four corners counter-clockwise seen from outside.
  const float hx = half.x(), hy = half.y(), hz = half.z();
  const struct {
    Vector3f n;
    float v[4][3];
  } faces[6] = {
      {{1, 0, 0}, {{hx, -hy, -hz}, {hx, hy, -hz}, {hx, hy, hz}, {hx, -hy, hz}}},
      {{-1, 0, 0}, {{-hx, hy, -hz}, {-hx, -hy, -hz}, {-hx, -hy, hz}, {-hx, hy, hz}}},
      {{0, 1, 0}, {{hx, hy, -hz}, {-hx, hy, -hz}, {-hx, hy, hz}, {hx, hy, hz}}},
      {{0, -1, 0}, {{-hx, -hy, -hz}, {hx, -hy, -hz}, {hx, -hy, hz}, {-hx, -hy, hz}}},
      {{0, 0, 1}, {{-hx, -hy, hz}, {hx, -hy, hz}, {hx, hy, hz}, {-hx, hy, hz}}},
      {{0, 0, -1}, {{-hx, hy, -hz}, {hx, hy, -hz}, {hx, -hy, -hz}, {-hx, -hy, -hz}}},
  };
  for (const auto& f : faces) {
    const uint32_t base = static_cast<uint32_t>(part.vertices.size());
    for (const auto& v : f.v) {
      part.vertices.push_back(world(v[0], v[1], v[2]));
      part.normals.push_back(rot(f.n));
    }
    part.indices.insert(part.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
}

namespace {

// A floor part per room (and a ceiling with options.ceilings), and the floor
// under each doorway (room polygons stop at the wall faces).
void AddFloors(const Layout& layout, const HouseMeshOptions& options, float h, HouseMesh& mesh) {
  for (const Room& r : layout.rooms) {
    MeshPart floor;
    floor.name = "floor_" + std::to_string(r.id);
    floor.kind = MeshKind::kFloor;
    floor.room = r.id;
    floor.colour = RoomFloorColour(r.type);
    AppendHorizontal(floor, r.polygon, 0.0f, true);
    mesh.parts.push_back(std::move(floor));
    if (options.ceilings) {
      MeshPart ceiling;
      ceiling.name = "ceiling_" + std::to_string(r.id);
      ceiling.kind = MeshKind::kCeiling;
      ceiling.room = r.id;
      ceiling.colour = Vector3f(0.93f, 0.93f, 0.92f);
      AppendHorizontal(ceiling, r.polygon, h, false);
      mesh.parts.push_back(std::move(ceiling));
    }
  }
  // Floor under each doorway (room polygons stop at the wall faces).
  for (const Opening& d : layout.doors) {
    if (d.width() < 1e-6) continue;
    const Vec2 dir = (d.b - d.a) / d.width();
    const Vec2 n(-dir.y(), dir.x());
    const auto [lo, hi] = SillExtent(layout, d);
    MeshPart sill;
    sill.name = "floor_door_" + std::to_string(d.id);
    sill.kind = MeshKind::kFloor;
    sill.room = d.rooms.empty() ? -1 : d.rooms.front();
    sill.colour = Vector3f(0.62f, 0.50f, 0.38f);
    AppendHorizontal(sill, {d.a + lo * n, d.b + lo * n, d.b + hi * n, d.a + hi * n}, 0.0f, true);
    mesh.parts.push_back(std::move(sill));
  }
}

// A wall part per wall: boxes around its openings' cuts.
void AddWalls(const Layout& layout, float h, HouseMesh& mesh) {
  for (const Wall& w : layout.walls) {
    MeshPart part;
    part.name = "wall_" + std::to_string(w.id);
    part.kind = MeshKind::kWall;
    part.colour = w.exterior ? Vector3f(0.86f, 0.84f, 0.80f) : Vector3f(0.90f, 0.89f, 0.86f);
    const double len = (w.b - w.a).norm();
    if (len < 1e-6) continue;
    const Vec2 d = (w.b - w.a) / len;
    const float yaw = static_cast<float>(std::atan2(d.y(), d.x()));
    const float half_t = static_cast<float>(0.5 * w.thickness);
    // Extend solid ends by half the thickness so corners close.
    auto piece = [&](double t0, double t1, double z0, double z1) {
      if (t1 - t0 < 1e-4 || z1 - z0 < 1e-4) return;
      const Vec2 m = w.a + 0.5 * (t0 + t1) * d;
      AppendBox(part, Vector3f(static_cast<float>(m.x()), static_cast<float>(m.y()), static_cast<float>(0.5 * (z0 + z1))),
                Vector3f(static_cast<float>(0.5 * (t1 - t0)), half_t, static_cast<float>(0.5 * (z1 - z0))), yaw);
    };
    double cursor = -0.5 * w.thickness;
    for (const Cut& c : CutsOnWall(layout, w)) {
      if (c.t0 < cursor) {  // overlapping openings: keep the wall between them out
        cursor = std::max(cursor, c.t1);
        continue;
      }
      piece(cursor, c.t0, 0.0, h);
      piece(c.t0, c.t1, 0.0, c.z0);
      piece(c.t0, c.t1, c.z1, h);
      cursor = c.t1;
    }
    piece(cursor, len + 0.5 * w.thickness, 0.0, h);
    if (!part.indices.empty()) mesh.parts.push_back(std::move(part));
  }
}

// The front door (and any door to the outside) is closed: a leaf in its opening.
void AddDoorLeaves(const Layout& layout, HouseMesh& mesh) {
  for (const Opening& d : layout.doors) {
    if (!d.exterior || d.width() < 1e-6) continue;
    MeshPart leaf;
    leaf.name = "door_" + std::to_string(d.id);
    leaf.kind = MeshKind::kWall;
    leaf.colour = Vector3f(0.45f, 0.30f, 0.20f);
    const Vec2 m = 0.5 * (d.a + d.b);
    const Vec2 dir = (d.b - d.a) / d.width();
    const float height = static_cast<float>(std::min(d.height, layout.wall_height));
    AppendBox(leaf, Vector3f(static_cast<float>(m.x()), static_cast<float>(m.y()), 0.5f * height),
              Vector3f(static_cast<float>(0.5 * d.width()), 0.025f, 0.5f * height),
              static_cast<float>(std::atan2(dir.y(), dir.x())));
    mesh.parts.push_back(std::move(leaf));
  }
}

// The triangle budget: what the structure and the boxes leave goes to the
// modelled pieces, water-filled (a model smaller than its share keeps all of
// its triangles and frees the rest for the others): triangles per instance id.
std::map<int, size_t> TriangleShares(const Layout& layout, const HouseMeshOptions& options, const HouseMesh& mesh) {
  std::map<int, size_t> share;  // instance id -> triangles
  std::vector<std::pair<size_t, int>> wants;  // (model triangles, instance id)
  size_t boxes = 0;
  for (const ObjectInstance& o : layout.objects) {
    const FurnitureModel* m = (options.models && o.mesh.rfind("sh3f:", 0) == 0) ? options.models->Find(o.mesh) : nullptr;
    size_t n = 0;
    if (m) {
      try {
        n = options.models->Triangles(*m);
      } catch (const Error&) {
        n = 0;  // reported when drawn
      }
    }
    if (n > 0) wants.push_back({n, o.id});
    else boxes += 12;
  }
  std::sort(wants.begin(), wants.end());
  const size_t used = mesh.triangles() + boxes;
  size_t left = options.triangle_budget > used ? options.triangle_budget - used : 0;
  for (size_t i = 0; i < wants.size(); ++i) {
    const size_t fair = std::max<size_t>(12, left / (wants.size() - i));
    const size_t give = std::min(wants[i].first, fair);
    share[wants[i].second] = give;
    left = left > give ? left - give : 0;
  }
  return share;
}

// The objects: their models' pieces (within their triangle shares), or a box.
void AddObjects(const Layout& layout, const HouseMeshOptions& options, std::map<int, size_t>& share, HouseMesh& mesh) {
  for (const ObjectInstance& o : layout.objects) {
    const std::string name = "object_" + std::to_string(o.id);
    const FurnitureModel* model =
        (options.models && o.mesh.rfind("sh3f:", 0) == 0) ? options.models->Find(o.mesh) : nullptr;
    if (options.models && o.mesh.rfind("sh3f:", 0) == 0 && !model) {
      Log("scenes")->warn("{}: object {} names an unknown model {}; drawn as a box", layout.name, o.id, o.mesh);
    }
    std::vector<MeshPart> pieces;
    if (model) {
      try {
        pieces = options.models->Geometry(*model, o.size, share.count(o.id) ? share[o.id] : 12);
      } catch (const Error& e) {
        Log("scenes")->warn("{}: object {}: {}; drawn as a box", layout.name, o.id, e.what());
        pieces.clear();
      }
      const float c = std::cos(static_cast<float>(o.yaw)), sn = std::sin(static_cast<float>(o.yaw));
      const Vector3f t = o.position.cast<float>();
      for (MeshPart& piece : pieces) {
        for (auto& v : piece.vertices) v = Vector3f(c * v.x() - sn * v.y() + t.x(), sn * v.x() + c * v.y() + t.y(), v.z() + t.z());
        for (auto& n : piece.normals) n = Vector3f(c * n.x() - sn * n.y(), sn * n.x() + c * n.y(), n.z());
      }
    }
    if (pieces.empty()) {
      MeshPart part;
      part.colour = CategoryColour(o.category);
      const Vector3f half = (0.5 * o.size).cast<float>();
      AppendBox(part, Vector3f(static_cast<float>(o.position.x()), static_cast<float>(o.position.y()),
                               static_cast<float>(o.position.z() + 0.5 * o.size.z())),
                half, static_cast<float>(o.yaw));
      pieces.push_back(std::move(part));
    }
    for (size_t k = 0; k < pieces.size(); ++k) {
      MeshPart& part = pieces[k];
      part.name = k == 0 ? name : name + "_" + std::to_string(k);
      part.kind = MeshKind::kObject;
      part.room = o.room;
      part.instance_id = o.id;
      mesh.parts.push_back(std::move(part));
    }
  }
}

}  // namespace

HouseMesh BuildHouseMesh(const Layout& layout, const HouseMeshOptions& options) {
  HouseMesh mesh;
  const float h = static_cast<float>(layout.wall_height);
  AddFloors(layout, options, h, mesh);
  AddWalls(layout, h, mesh);
  AddDoorLeaves(layout, mesh);
  std::map<int, size_t> share = TriangleShares(layout, options, mesh);
  AddObjects(layout, options, share, mesh);
  return mesh;
}

}  // namespace zsn::scenes
