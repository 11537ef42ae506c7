#include "scenes/layout/layout_json.h"

#include <initializer_list>
#include <set>

#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::scenes {
namespace {

using nlohmann::json;

json PointJson(const Vec2& p) { return json::array({p.x(), p.y()}); }
json PointJson(const Vec3& p) { return json::array({p.x(), p.y(), p.z()}); }

// A cursor into the document that knows its path, for error messages.
class Reader {
 public:
  Reader(const json& node, std::string where, std::string path)
      : node_(node), where_(std::move(where)), path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw FormatError(where_ + ": " + (path_.empty() ? "<root>" : path_) + ": " + what);
  }

  // Every key must be one of `allowed`.
  void Keys(std::initializer_list<const char*> allowed) const {
    if (!node_.is_object()) Fail("expected an object");
    std::set<std::string> ok(allowed.begin(), allowed.end());
    for (const auto& item : node_.items()) {
      if (!ok.count(item.key())) Fail("unknown key '" + item.key() + "'");
    }
  }

  Reader At(const char* key) const {
    if (!node_.is_object() || !node_.contains(key)) Fail(std::string("missing key '") + key + "'");
    return Reader(node_.at(key), where_, Join(key));
  }
  bool Has(const char* key) const { return node_.is_object() && node_.contains(key); }

  Reader At(size_t i) const {
    return Reader(node_.at(i), where_, path_ + "[" + std::to_string(i) + "]");
  }
  size_t Size() const {
    if (!node_.is_array()) Fail("expected an array");
    return node_.size();
  }

  double Number() const {
    if (!node_.is_number()) Fail("expected a number");
    return node_.get<double>();
  }
  int Int() const {
    if (!node_.is_number_integer()) Fail("expected an integer");
    return node_.get<int>();
  }
  bool Bool() const {
    if (!node_.is_boolean()) Fail("expected true or false");
    return node_.get<bool>();
  }
  std::string String() const {
    if (!node_.is_string()) Fail("expected a string");
    return node_.get<std::string>();
  }
  Vec2 Point2() const {
    if (!node_.is_array() || node_.size() != 2) Fail("expected [x, y]");
    return Vec2(At(size_t{0}).Number(), At(size_t{1}).Number());
  }
  Vec3 Point3() const {
    if (!node_.is_array() || node_.size() != 3) Fail("expected [x, y, z]");
    return Vec3(At(size_t{0}).Number(), At(size_t{1}).Number(), At(size_t{2}).Number());
  }
  std::vector<int> Ints() const {
    std::vector<int> out;
    for (size_t i = 0; i < Size(); ++i) out.push_back(At(i).Int());
    return out;
  }

 private:
  std::string Join(const char* key) const {
    return path_.empty() ? std::string(key) : path_ + "." + key;
  }
  const json& node_;
  std::string where_;
  std::string path_;
};

json OpeningJson(const Opening& o, bool window) {
  json j = {{"id", o.id}, {"a", PointJson(o.a)}, {"b", PointJson(o.b)}, {"wall", o.wall},
            {"rooms", o.rooms}, {"exterior", o.exterior}, {"height", o.height}};
  if (window) j["sill"] = o.sill;
  return j;
}

Opening ReadOpening(const Reader& r, bool window) {
  if (window) {
    r.Keys({"id", "a", "b", "wall", "rooms", "exterior", "height", "sill"});
  } else {
    r.Keys({"id", "a", "b", "wall", "rooms", "exterior", "height"});
  }
  Opening o;
  o.id = r.At("id").Int();
  o.a = r.At("a").Point2();
  o.b = r.At("b").Point2();
  o.wall = r.At("wall").Int();
  o.rooms = r.At("rooms").Ints();
  o.exterior = r.At("exterior").Bool();
  o.height = r.At("height").Number();
  if (window) o.sill = r.At("sill").Number();
  return o;
}

Placement ReadPlacement(const Reader& r) {
  const std::string name = r.String();
  if (const auto p = PlacementFromName(name)) return *p;
  r.Fail("unknown placement '" + name + "' (wanted wall, corner, middle, on_wall or on_top)");
}

}  // namespace

json LayoutToJson(const Layout& layout) {
  json rooms = json::array();
  for (const Room& r : layout.rooms) {
    json poly = json::array();
    for (const Vec2& p : r.polygon) poly.push_back(PointJson(p));
    rooms.push_back({{"id", r.id},
                     {"type", std::string(api::RoomTypeName(r.type))},
                     {"source_label", r.source_label},
                     {"polygon", poly}});
  }
  json walls = json::array();
  for (const Wall& w : layout.walls) {
    walls.push_back({{"id", w.id}, {"a", PointJson(w.a)}, {"b", PointJson(w.b)},
                     {"thickness", w.thickness}, {"exterior", w.exterior}});
  }
  json doors = json::array();
  for (const Opening& o : layout.doors) doors.push_back(OpeningJson(o, false));
  json windows = json::array();
  for (const Opening& o : layout.windows) windows.push_back(OpeningJson(o, true));
  json objects = json::array();
  for (const ObjectInstance& o : layout.objects) {
    objects.push_back({{"id", o.id},
                       {"category", std::string(api::ObjectCategoryName(o.category))},
                       {"asset", o.asset},
                       {"room", o.room},
                       {"position", PointJson(o.position)},
                       {"yaw", o.yaw},
                       {"size", PointJson(o.size)},
                       {"placement", std::string(PlacementName(o.placement))},
                       {"mesh", o.mesh}});
  }
  return {{"format", kLayoutFormat},    {"version", kLayoutVersion},
          {"name", layout.name},        {"source", layout.source},
          {"source_id", layout.source_id}, {"wall_height", layout.wall_height},
          {"rooms", rooms},             {"walls", walls},
          {"doors", doors},             {"windows", windows},
          {"exterior_door", layout.exterior_door}, {"objects", objects}};
}

Layout LayoutFromJson(const json& root, const std::string& where) {
  Reader r(root, where, "");
  r.Keys({"format", "version", "name", "source", "source_id", "wall_height", "rooms", "walls",
          "doors", "windows", "exterior_door", "objects"});
  if (r.At("format").String() != kLayoutFormat) {
    r.At("format").Fail(std::string("expected \"") + kLayoutFormat + "\"");
  }
  if (r.At("version").Int() != kLayoutVersion) {
    r.At("version").Fail("unsupported version (this build reads " +
                         std::to_string(kLayoutVersion) + ")");
  }
  Layout layout;
  layout.name = r.At("name").String();
  layout.source = r.At("source").String();
  layout.source_id = r.At("source_id").String();
  layout.wall_height = r.At("wall_height").Number();
  layout.exterior_door = r.At("exterior_door").Int();

  const Reader rooms = r.At("rooms");
  for (size_t i = 0; i < rooms.Size(); ++i) {
    const Reader e = rooms.At(i);
    e.Keys({"id", "type", "source_label", "polygon"});
    Room room;
    room.id = e.At("id").Int();
    const std::string type = e.At("type").String();
    const auto t = api::RoomTypeFromName(type);
    if (!t || api::RoomTypeName(*t) != type) e.At("type").Fail("unknown room type '" + type + "'");
    room.type = *t;
    room.source_label = e.At("source_label").String();
    const Reader poly = e.At("polygon");
    for (size_t k = 0; k < poly.Size(); ++k) room.polygon.push_back(poly.At(k).Point2());
    if (room.polygon.size() < 3) poly.Fail("a polygon needs at least 3 points");
    layout.rooms.push_back(std::move(room));
  }
  const Reader walls = r.At("walls");
  for (size_t i = 0; i < walls.Size(); ++i) {
    const Reader e = walls.At(i);
    e.Keys({"id", "a", "b", "thickness", "exterior"});
    Wall w;
    w.id = e.At("id").Int();
    w.a = e.At("a").Point2();
    w.b = e.At("b").Point2();
    w.thickness = e.At("thickness").Number();
    if (w.thickness <= 0.0) e.At("thickness").Fail("expected a positive thickness");
    w.exterior = e.At("exterior").Bool();
    layout.walls.push_back(w);
  }
  const Reader doors = r.At("doors");
  for (size_t i = 0; i < doors.Size(); ++i) layout.doors.push_back(ReadOpening(doors.At(i), false));
  const Reader windows = r.At("windows");
  for (size_t i = 0; i < windows.Size(); ++i) {
    layout.windows.push_back(ReadOpening(windows.At(i), true));
  }
  if (layout.exterior_door < -1 || layout.exterior_door >= static_cast<int>(layout.doors.size())) {
    r.At("exterior_door").Fail("expected -1 or an index into doors");
  }
  const Reader objects = r.At("objects");
  std::set<int> ids;
  for (size_t i = 0; i < objects.Size(); ++i) {
    const Reader e = objects.At(i);
    e.Keys({"id", "category", "asset", "room", "position", "yaw", "size", "placement", "mesh"});
    ObjectInstance o;
    o.id = e.At("id").Int();
    if (o.id <= 0) e.At("id").Fail("expected an instance id > 0 (0 is the background)");
    if (!ids.insert(o.id).second) e.At("id").Fail("duplicate instance id " + std::to_string(o.id));
    const std::string cat = e.At("category").String();
    const auto c = api::ObjectCategoryFromName(cat);
    if (!c) e.At("category").Fail("unknown object category '" + cat + "'");
    o.category = *c;
    o.asset = e.At("asset").String();
    o.room = e.At("room").Int();
    o.position = e.At("position").Point3();
    o.yaw = e.At("yaw").Number();
    o.size = e.At("size").Point3();
    if ((o.size.array() <= 0.0).any()) e.At("size").Fail("expected positive sizes");
    o.placement = ReadPlacement(e.At("placement"));
    o.mesh = e.At("mesh").String();
    layout.objects.push_back(std::move(o));
  }
  return layout;
}

std::string LayoutToString(const Layout& layout) { return LayoutToJson(layout).dump(1) + "\n"; }

Layout ReadLayoutFile(const std::string& path) { return ParseLayout(ReadFile(path), path); }

Layout ParseLayout(const std::string& text, const std::string& where) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw FormatError(where + ": not valid JSON: " + e.what());
  }
  return LayoutFromJson(root, where);
}

void WriteLayoutFile(const std::string& path, const Layout& layout) {
  WriteFileAtomic(path, LayoutToString(layout));
}

}  // namespace zsn::scenes
