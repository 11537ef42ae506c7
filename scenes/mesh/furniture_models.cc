#include "scenes/mesh/furniture_models.h"

#include <zip.h>

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/rng.h"
#include "core/error.h"
#include "core/log.h"

namespace zsn::scenes {
namespace {

namespace fs = std::filesystem;

// One open zip archive.
class Zip {
 public:
  explicit Zip(const std::string& path) : path_(path) {
    int err = 0;
    zip_ = zip_open(path.c_str(), ZIP_RDONLY, &err);
    if (!zip_) throw IoError(path + ": cannot open as a zip archive (libzip error " + std::to_string(err) + ")");
  }
  ~Zip() {
    if (zip_) zip_close(zip_);
  }
  Zip(const Zip&) = delete;
  Zip& operator=(const Zip&) = delete;

  bool Has(const std::string& name) const { return zip_name_locate(zip_, name.c_str(), 0) >= 0; }
  std::string Read(const std::string& name) const {
    zip_stat_t st;
    if (zip_stat(zip_, name.c_str(), 0, &st) != 0) throw IoError(path_ + ": no entry '" + name + "'");
    zip_file_t* f = zip_fopen(zip_, name.c_str(), 0);
    if (!f) throw IoError(path_ + ": cannot open entry '" + name + "'");
    std::string data(st.size, '\0');
    const zip_int64_t n = zip_fread(f, data.data(), st.size);
    zip_fclose(f);
    if (n < 0 || static_cast<zip_uint64_t>(n) != st.size) throw IoError(path_ + ": short read of '" + name + "'");
    return data;
  }

 private:
  std::string path_;
  zip_t* zip_ = nullptr;
};

std::string Normalise(std::string p) {
  std::replace(p.begin(), p.end(), '\\', '/');
  while (p.rfind("./", 0) == 0) p = p.substr(2);
  while (!p.empty() && p[0] == '/') p = p.substr(1);
  // Collapse "a/../b" and "a/./b".
  std::vector<std::string> parts;
  std::stringstream ss(p);
  std::string item;
  while (std::getline(ss, item, '/')) {
    if (item.empty() || item == ".") continue;
    if (item == ".." && !parts.empty()) parts.pop_back();
    else parts.push_back(item);
  }
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? "/" : "") + parts[i];
  return out;
}

// Lets assimp open the OBJ and its MTL inside the zip.
class ZipIOSystem : public Assimp::IOSystem {
 public:
  explicit ZipIOSystem(const Zip& zip) : zip_(zip) {}
  bool Exists(const char* file) const override { return zip_.Has(Normalise(file)); }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::string(mode).find('w') != std::string::npos) return nullptr;
    const std::string name = Normalise(file);
    if (!zip_.Has(name)) return nullptr;
    buffers_.push_back(std::make_unique<std::string>(zip_.Read(name)));
    const std::string& b = *buffers_.back();
    return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(b.data()), b.size(), false);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  const Zip& zip_;
  std::vector<std::unique_ptr<std::string>> buffers_;
};

// Which catalogue names stand for each asset: any of `words` in the lower-case
// name, none of `not_words`.
struct Rule {
  const char* asset;
  std::vector<std::string> words;
  std::vector<std::string> not_words;
};

const std::vector<Rule>& Rules() {
  static const std::vector<Rule> rules = {
      {"Bed", {"bed"}, {"bedside", "sofa", "bunk", "crib", "child", "baby", "flower", "dog", "cat"}},
      {"Sofa", {"sofa", "couch", "settee"}, {"bed", "table", "cushion"}},
      {"ArmChair", {"armchair", "arm chair"}, {}},
      {"Chair", {"chair"}, {"arm", "high", "wheel", "baby", "child", "deck", "garden", "rocking", "lounge"}},
      {"DiningTable", {"dining table", "kitchen table", "table"}, {"coffee", "bedside", "night", "low", "side", "bar", "ping", "tennis", "billiard", "pool", "garden", "picnic", "dressing", "desk", "lamp", "tv", "changing"}},
      {"Desk", {"desk", "office table", "writing table"}, {"lamp", "chair", "organizer"}},
      {"CoffeeTable", {"coffee table", "low table", "coffee"}, {"machine", "cup", "maker"}},
      {"SideTable", {"bedside", "night table", "nightstand", "side table", "end table"}, {"lamp"}},
      {"Dresser", {"dresser", "chest of drawers", "drawer", "commode"}, {"desk"}},
      {"TVStand", {"tv stand", "tv unit", "tv cabinet", "tv table", "media"}, {}},
      {"Television", {"tv", "television", "flat screen", "plasma"}, {"stand", "unit", "cabinet", "table", "remote"}},
      {"HousePlant", {"plant", "ficus", "palm", "cactus", "bonsai"}, {"pot holder"}},
      {"Toilet", {"toilet", "wc", "lavatory"}, {"paper", "brush", "roll"}},
      {"Vanity", {"washbasin", "wash basin", "vanity", "bathroom sink", "sink"}, {"kitchen"}},
      {"KitchenSink", {"kitchen sink", "sink"}, {"bathroom", "wash"}},
      {"Bathtub", {"bathtub", "bath tub", "bath", "tub"}, {"mat", "towel", "robe", "room"}},
      {"ShowerCabin", {"shower"}, {"curtain", "gel", "head"}},
      {"CounterTop", {"counter", "worktop", "kitchen cabinet", "kitchen unit", "kitchen"}, {"stool", "chair", "table", "sink", "clock", "lamp", "scale", "roll", "knife", "tool"}},
      {"Fridge", {"fridge", "refrigerator", "freezer"}, {"magnet"}},
      {"Stove", {"cooker", "stove", "oven", "hob", "range"}, {"hood", "microwave", "glove"}},
      {"WashingMachine", {"washing machine", "washer", "dryer", "laundry machine"}, {"dish"}},
      {"FloorLamp", {"floor lamp", "standing lamp", "lamp"}, {"desk", "table", "pendant", "ceiling", "wall", "street", "little", "bedside"}},
      {"ShelvingUnit", {"bookcase", "bookshelf", "shelf", "shelves", "shelving"}, {"wall shelf"}},
      {"Painting", {"painting", "picture", "frame", "poster"}, {"photo frame stand"}},
      {"Mirror", {"mirror"}, {"cabinet"}},
      {"GarbageCan", {"trash", "garbage", "waste", "bin"}, {"cabinet"}},
      {"Stool", {"stool", "ottoman", "pouf"}, {"bar table"}},
      {"Fireplace", {"fireplace", "chimney", "stove fire"}, {}},
      {"Bench", {"bench"}, {"work", "garden", "park"}},
      {"Wardrobe", {"wardrobe", "armoire", "closet"}, {}},
      {"LaundryHamper", {"laundry basket", "hamper", "basket"}, {"ball", "fruit"}},
      {"Towel", {"towel"}, {}},
      {"Cabinet", {"cabinet", "cupboard", "sideboard", "buffet"}, {"kitchen", "tv", "bathroom mirror", "medicine", "filing"}},
  };
  return rules;
}

bool Contains(const std::string& hay, const std::string& needle) {
  // Whole-word match at the start of a word.
  size_t pos = 0;
  while ((pos = hay.find(needle, pos)) != std::string::npos) {
    const bool start = pos == 0 || !std::isalpha(static_cast<unsigned char>(hay[pos - 1]));
    if (start) return true;
    ++pos;
  }
  return false;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::map<std::string, std::string> ParseProperties(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line, logical;
  auto flush = [&](std::string l) {
    const size_t start = l.find_first_not_of(" \t");
    if (start == std::string::npos) return;
    l = l.substr(start);
    if (l[0] == '#' || l[0] == '!') return;
    size_t eq = l.find_first_of("=:");
    if (eq == std::string::npos) return;
    std::string key = l.substr(0, eq), raw = l.substr(eq + 1);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    std::string value;
    for (size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '\\' && i + 1 < raw.size()) {
        const char c = raw[++i];
        if (c == 'u' && i + 4 < raw.size()) {
          const unsigned code = static_cast<unsigned>(std::stoul(raw.substr(i + 1, 4), nullptr, 16));
          i += 4;
          // UTF-8 encode.
          if (code < 0x80) value += static_cast<char>(code);
          else if (code < 0x800) {
            value += static_cast<char>(0xC0 | (code >> 6));
            value += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            value += static_cast<char>(0xE0 | (code >> 12));
            value += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            value += static_cast<char>(0x80 | (code & 0x3F));
          }
        } else if (c == 'n') value += '\n';
        else if (c == 't') value += '\t';
        else value += c;
      } else {
        value += raw[i];
      }
    }
    const size_t vs = value.find_first_not_of(" \t");
    out[key] = vs == std::string::npos ? "" : value.substr(vs);
  };
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!logical.empty()) line.erase(0, std::min(line.size(), line.find_first_not_of(" \t")));  // continuation
    size_t backslashes = 0;
    for (size_t i = line.size(); i > 0 && line[i - 1] == '\\'; --i) ++backslashes;
    if (backslashes % 2 == 1) {
      logical += line.substr(0, line.size() - 1);
      continue;
    }
    logical += line;
    flush(logical);
    logical.clear();
  }
  if (!logical.empty()) flush(logical);
  return out;
}

std::shared_ptr<FurnitureCatalog> FurnitureCatalog::Load(const std::string& dir) {
  auto catalog = std::shared_ptr<FurnitureCatalog>(new FurnitureCatalog());
  catalog->dir_ = dir;
  if (!fs::is_directory(dir)) {
    Log("scenes")->warn("{}: no Sweet Home 3D furniture libraries (install sweethome3d-furniture); furniture stays boxes", dir);
    return catalog;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".sh3f") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const Zip zip(file.string());
    if (!zip.Has("PluginFurnitureCatalog.properties")) continue;
    const auto props = ParseProperties(zip.Read("PluginFurnitureCatalog.properties"));
    for (int i = 1;; ++i) {
      const std::string n = "#" + std::to_string(i);
      auto get = [&](const std::string& key) {
        auto it = props.find(key + n);
        return it == props.end() ? std::string() : it->second;
      };
      if (!props.count("id" + n)) break;
      if (get("doorOrWindow") == "true") continue;
      FurnitureModel m;
      m.library = file.filename().string();
      m.id = get("id");
      m.name = get("name");
      m.category = get("category");
      m.model = Normalise(get("model"));
      try {
        m.size_cm = Vec3(std::stod(get("width")), std::stod(get("depth")), std::stod(get("height")));
      } catch (const std::exception&) {
        continue;  // no usable size
      }
      const std::string rot = get("modelRotation");
      if (!rot.empty()) {
        std::istringstream rs(rot);
        Eigen::Matrix3d r;
        for (int k = 0; k < 9; ++k) rs >> r(k / 3, k % 3);
        if (rs) m.rotation = r;
      }
      if (m.model.empty() || !zip.Has(m.model)) continue;
      catalog->models_.push_back(std::move(m));
    }
  }
  Log("scenes")->debug("{}: {} furniture models", dir, catalog->models_.size());
  return catalog;
}

std::vector<const FurnitureModel*> FurnitureCatalog::Matches(const std::string& asset) const {
  std::vector<const FurnitureModel*> out;
  for (const Rule& rule : Rules()) {
    if (asset != rule.asset) continue;
    for (const FurnitureModel& m : models_) {
      const std::string name = Lower(m.name);
      const bool yes = std::any_of(rule.words.begin(), rule.words.end(), [&](const std::string& w) { return Contains(name, w); });
      const bool no = std::any_of(rule.not_words.begin(), rule.not_words.end(), [&](const std::string& w) { return Contains(name, w); });
      if (yes && !no && m.category != "Exterior" && m.category != "Vehicles" && m.category != "Characters") out.push_back(&m);
    }
  }
  return out;
}

const FurnitureModel* FurnitureCatalog::Find(const std::string& reference) const {
  for (const FurnitureModel& m : models_) {
    if (m.Reference() == reference) return &m;
  }
  return nullptr;
}

struct FurnitureCatalog::Raw {
  struct Part {
    Eigen::Vector3f colour;
    std::vector<Eigen::Vector3f> vertices;  // normalised: unit box [-0.5,0.5]^2 x [0,1]
    std::vector<Eigen::Vector3f> normals;
    std::vector<uint32_t> indices;
  };
  std::vector<Part> parts;
  size_t triangles = 0;
  Vec3 extent = Vec3::Zero();
};

const FurnitureCatalog::Raw& FurnitureCatalog::Load(const FurnitureModel& model) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = cache_.find(model.Reference());
  if (it != cache_.end()) return *it->second;
  const std::string where = dir_ + "/" + model.library + ": " + model.model;
  const Zip zip(dir_ + "/" + model.library);
  Assimp::Importer importer;
  importer.SetIOHandler(new ZipIOSystem(zip));  // the importer owns it
  const aiScene* scene = importer.ReadFile(model.model, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                            aiProcess_GenNormals | aiProcess_PreTransformVertices);
  if (!scene) throw FormatError(where + ": assimp could not read it: " + importer.GetErrorString());
  auto raw = std::make_shared<Raw>();
  // Into the piece frame: SH3D models are y-up with the front towards +z; ours
  // is z-up with the front towards +y, so (x, y, z) -> (-x, z, y), a rotation.
  const Eigen::Matrix3f rot = model.rotation.cast<float>();
  auto to_local = [&](const aiVector3D& v) {
    const Eigen::Vector3f p = rot * Eigen::Vector3f(v.x, v.y, v.z);
    return Eigen::Vector3f(-p.x(), p.z(), p.y());
  };
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    Raw::Part part;
    aiColor4D c(0.7f, 0.7f, 0.7f, 1.0f);
    scene->mMaterials[m->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c);
    part.colour = Eigen::Vector3f(c.r, c.g, c.b);
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      part.vertices.push_back(to_local(m->mVertices[v]));
      part.normals.push_back(m->mNormals ? to_local(m->mNormals[v]).normalized() : Eigen::Vector3f(0, 0, 1));
      lo = lo.cwiseMin(part.vertices.back());
      hi = hi.cwiseMax(part.vertices.back());
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      if (m->mFaces[f].mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) part.indices.push_back(m->mFaces[f].mIndices[k]);
    }
    if (part.indices.empty()) continue;
    raw->triangles += part.indices.size() / 3;
    raw->parts.push_back(std::move(part));
  }
  if (raw->parts.empty()) throw FormatError(where + ": no triangles");
  // Normalise to the unit box: centred in x and y, bottom at 0.
  const Eigen::Vector3f ext = (hi - lo).cwiseMax(Eigen::Vector3f::Constant(1e-6f));
  raw->extent = ext.cast<double>();
  const Eigen::Vector3f centre(0.5f * (lo.x() + hi.x()), 0.5f * (lo.y() + hi.y()), lo.z());
  for (Raw::Part& part : raw->parts) {
    for (auto& v : part.vertices) v = (v - centre).cwiseQuotient(ext);
  }
  cache_[model.Reference()] = raw;
  return *raw;
}

std::vector<MeshPart> FurnitureCatalog::Geometry(const FurnitureModel& model, const Vec3& size, size_t max_triangles) const {
  const Raw& raw = Load(model);
  const Eigen::Vector3f s = size.cast<float>();
  std::vector<MeshPart> out;
  const double keep = raw.triangles > max_triangles ? static_cast<double>(max_triangles) / raw.triangles : 1.0;
  for (const Raw::Part& rp : raw.parts) {
    MeshPart part;
    part.kind = MeshKind::kObject;
    part.colour = rp.colour;
    for (size_t i = 0; i < rp.vertices.size(); ++i) {
      part.vertices.push_back(rp.vertices[i].cwiseProduct(s));
      // Normals under a non-uniform scale: inverse-transpose.
      part.normals.push_back(rp.normals[i].cwiseQuotient(s).normalized());
    }
    part.indices = rp.indices;
    if (keep < 1.0) {
      const size_t target = std::max<size_t>(3, static_cast<size_t>(keep * rp.indices.size()) / 3 * 3);
      std::vector<uint32_t> simplified(part.indices.size());
      size_t n = meshopt_simplify(simplified.data(), part.indices.data(), part.indices.size(),
                                  part.vertices[0].data(), part.vertices.size(), sizeof(Eigen::Vector3f), target, 0.05f);
      if (n > target * 3 / 2) {
        // Borders and seams can stop the topology-preserving pass: finish sloppily.
        n = meshopt_simplifySloppy(simplified.data(), part.indices.data(), part.indices.size(), part.vertices[0].data(),
                                   part.vertices.size(), sizeof(Eigen::Vector3f), target, 1.0f);
      }
      simplified.resize(n);
      part.indices = std::move(simplified);
    }
    if (!part.indices.empty()) out.push_back(std::move(part));
  }
  return out;
}

size_t FurnitureCatalog::Triangles(const FurnitureModel& model) const { return Load(model).triangles; }

Vec3 FurnitureCatalog::NativeExtent(const FurnitureModel& model) const { return Load(model).extent; }

void AssignModels(Layout& layout, const FurnitureCatalog& catalog, uint64_t seed) {
  for (ObjectInstance& o : layout.objects) {
    const auto matches = catalog.Matches(o.asset);
    if (matches.empty()) continue;
    Rng rng(seed ^ (0x9e3779b97f4a7c15ULL * static_cast<uint64_t>(o.id)));
    o.mesh = matches[static_cast<size_t>(rng.Int(0, static_cast<int>(matches.size()) - 1))]->Reference();
  }
}

}  // namespace zsn::scenes
