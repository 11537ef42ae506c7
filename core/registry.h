// Swappable parts by name: one registry per kind of part (policies, goal
// strategies, reasoner backends, room classifiers). A part's own file defines
// a registration function; one line in its folder's CMakeLists
// (`zsn_part`, cmake/zsn_module.cmake) names the file and the function, and
// the build writes the explicit list of those calls, which fills the kind's
// registry the first time it is used (no static-initialisation order, nothing
// the linker could drop). A test adds a fake with Add from its own file.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/error.h"

namespace zsn::api {

// Entries with a `name`, kept in name order (listings do not depend on the
// order the parts registered in).
template <typename Entry>
class NamedRegistry {
 public:
  // `kind` names the part in errors: "reasoner", "room classifier".
  explicit NamedRegistry(std::string kind) : kind_(std::move(kind)) {}
  // A second entry of one name is an error naming it.
  void Add(Entry entry) {
    const std::string name = entry.name;
    if (name.empty()) throw Error("a " + kind_ + " needs a name");
    if (!entries_.emplace(name, std::move(entry)).second) throw Error("a second " + kind_ + " named \"" + name + "\"");
  }
  // Removes an entry (a test's fake, after the test).
  void Remove(const std::string& name) { entries_.erase(name); }
  const Entry* Find(const std::string& name) const {
    auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }
  // An unknown name is an error naming it and the known ones.
  const Entry& Get(const std::string& name) const {
    if (const Entry* e = Find(name)) return *e;
    throw Error("unknown " + kind_ + " \"" + name + "\" (known: " + KnownNames() + ")");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, e] : entries_) out.push_back(name);
    return out;
  }
  std::vector<const Entry*> entries() const {
    std::vector<const Entry*> out;
    for (const auto& [name, e] : entries_) out.push_back(&e);
    return out;
  }
  // "a, b, c".
  std::string KnownNames() const {
    std::string out;
    for (const auto& [name, e] : entries_) out += (out.empty() ? "" : ", ") + name;
    return out;
  }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::map<std::string, Entry> entries_;
};

}  // namespace zsn::api
