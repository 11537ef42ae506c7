// Furniture models from the Sweet Home 3D libraries Debian installs
// (`sweethome3d-furniture`: `.sh3f` zip files of OBJ/MTL models with a catalogue
// giving each model's name, room category and size), matched to zsonbench's
// furniture assets by their English names, read with assimp straight from the
// zip (libzip), fitted to a piece's size and simplified with meshoptimizer to a
// triangle budget. A piece with no matching model stays a box of its size.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "scenes/layout/layout.h"
#include "scenes/mesh/house_mesh.h"

namespace zsn::scenes {

inline constexpr const char* kSweetHome3dDir = "/usr/share/sweethome3d/furniture";

struct FurnitureModel {
  std::string library;   // file name of the .sh3f, e.g. "Scopia.sh3f"
  std::string id;        // catalogue id, e.g. "Scopia#bathroom3"
  std::string name;      // English name, e.g. "Washbasin"
  std::string category;  // catalogue category, e.g. "Bathroom"
  std::string model;     // path of the OBJ inside the zip
  Vec3 size_cm = Vec3::Zero();  // width, depth, height
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // modelRotation
  std::string Reference() const { return "sh3f:" + library + ":" + id; }
};

class FurnitureCatalog {
 public:
  // Reads every .sh3f catalogue in `dir`; a missing folder gives an empty
  // catalogue (every piece then stays a box) and a warning.
  static std::shared_ptr<FurnitureCatalog> Load(const std::string& dir = kSweetHome3dDir);

  const std::vector<FurnitureModel>& models() const { return models_; }
  // Models whose names fit a zsonbench asset ("Bed", "DiningTable", ...), sorted.
  std::vector<const FurnitureModel*> Matches(const std::string& asset) const;
  const FurnitureModel* Find(const std::string& reference) const;

  // The model's geometry in a piece's local frame (width along x, front facing
  // +y, bottom at z = 0, centred), scaled to `size`, at most `max_triangles`.
  // One part per material, coloured by its diffuse colour. Throws IoError or
  // FormatError naming the library and model when it cannot be read.
  std::vector<MeshPart> Geometry(const FurnitureModel& model, const Vec3& size, size_t max_triangles) const;
  // Triangles of the model as stored (before simplification).
  size_t Triangles(const FurnitureModel& model) const;
  // The model's extent in the piece frame before it is fitted (metres as stored).
  Vec3 NativeExtent(const FurnitureModel& model) const;

 private:
  struct Raw;  // a model's triangles, read once
  const Raw& Load(const FurnitureModel& model) const;
  std::string dir_;
  std::vector<FurnitureModel> models_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::shared_ptr<Raw>> cache_;
};

// Chooses a model for every piece whose asset has matches (seeded, per
// instance id) and writes its reference into ObjectInstance::mesh.
void AssignModels(Layout& layout, const FurnitureCatalog& catalog, uint64_t seed);

// Parses a Java .properties text (the catalogue's format): key=value lines,
// \uXXXX escapes, '#' and '!' comments, backslash line continuations.
std::map<std::string, std::string> ParseProperties(const std::string& text);

}  // namespace zsn::scenes
