// A list of named kinds that a program may extend when it starts: the world layouts
// (envs/layouts.h), the controllers (nets/controllers/controller_registry.h), the memory kinds
// (nets/memory/actor_memory.h) and the algorithms (nets/agent/algorithm.h). The library's own entries come
// first, in the order they are given; an entry registered later (by a registration object in its
// own file) goes after them. An Entry has a std::string `name`.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sdnav::base {

template <class Entry>
class Registry {
 public:
  // `kind` names an entry in messages: "layout", "controller".
  Registry(std::vector<Entry> builtin, std::string kind) : kind_(std::move(kind)) {
    for (Entry& e : builtin) add(std::move(e));
  }

  // Throws naming the entry when its name is empty or taken.
  void add(Entry entry) {
    if (entry.name.empty()) throw std::invalid_argument("a " + kind_ + " needs a name");
    if (find(entry.name)) throw std::invalid_argument(kind_ + " '" + entry.name + "' is registered twice");
    entries_.push_back(std::move(entry));
  }
  // The entry of `name`, or nullptr.
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }
  // "grid, walls": for messages that list what is known.
  std::string choices() const {
    std::string text;
    for (const Entry& e : entries_) text += (text.empty() ? "" : ", ") + e.name;
    return text;
  }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
};

// The program's one registry of `Entry`, made on its first use from `builtin()`, so that a
// registration object in another file's static initialisation finds the library's entries already
// there, whatever order the program initialises its files in.
template <class Entry>
Registry<Entry>& program_registry(std::vector<Entry> (*builtin)(), std::string_view kind) {
  static Registry<Entry> entries(builtin(), std::string(kind));
  return entries;
}

}  // namespace sdnav::base
