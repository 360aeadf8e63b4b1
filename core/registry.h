// A name -> factory table for one interface (path search, QP backend, ...). Each entry is a
// factory that reads its own type's options from the config section (through a
// ConfigReader, so that unknown keys, ranges and the generated docs/configs.md come for free)
// and returns the configured object. Written as an explicit table by each interface's owner,
// never by static self-registration, which a static library silently drops; user code (an
// out-of-tree library, a test, the Python module) adds entries with an explicit Add() call.
// Unknown names list the available ones: there is no silent default.
//
// Thread safety: Create(), Names() and Contains() may run concurrently; Add() may not run
// concurrently with anything else on the same registry (register types before planning).
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/config/config_reader.h"

namespace trajlab {

template <typename Interface>
class Registry {
 public:
  // Reads the type's own keys from `options` (a reader over the stage's config section;
  // over no section when the type is built with its defaults) and returns the configured
  // instance. Invalid options throw ConfigError (ConfigReader::RequireValid names the key's
  // file and line).
  using Factory = std::function<std::unique_ptr<Interface>(ConfigReader& options)>;

  struct Entry {
    std::string name;         // the config's `type` value
    std::string description;  // one line for --help texts and docs/configs.md
    Factory factory;
  };

  // `kind` names the interface in messages ("path search", "QP backend").
  Registry(std::string kind, std::vector<Entry> entries)
      : kind_(std::move(kind)), entries_(std::move(entries)) {}

  const std::string& kind() const { return kind_; }
  bool Contains(const std::string& name) const { return Find(name) != nullptr; }
  const std::vector<Entry>& entries() const { return entries_; }

  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const Entry& entry : entries_) names.push_back(entry.name);
    return names;
  }

  // "a, b, c": for error messages and --help texts.
  std::string NameList() const {
    std::string out;
    for (const Entry& entry : entries_) out += (out.empty() ? "" : ", ") + entry.name;
    return out;
  }

  // The entry of `name`, or nullptr.
  const Entry* Find(const std::string& name) const {
    for (const Entry& entry : entries_) {
      if (entry.name == name) return &entry;
    }
    return nullptr;
  }

  // The configured instance of type `name`. Throws std::invalid_argument naming the
  // available types when `name` is unknown, ConfigError when its options are invalid.
  std::unique_ptr<Interface> Create(const std::string& name, ConfigReader& options) const {
    const Entry* entry = Find(name);
    if (entry == nullptr) {
      throw std::invalid_argument("unknown " + kind_ + " type '" + name +
                                  "'; available: " + NameList());
    }
    std::unique_ptr<Interface> instance = entry->factory(options);
    if (instance == nullptr) {
      throw std::logic_error("the " + kind_ + " factory of '" + name + "' returned nothing");
    }
    return instance;
  }

  // The instance of type `name` with its default options.
  std::unique_ptr<Interface> Create(const std::string& name) const {
    ConfigReader defaults(nullptr, name);
    return Create(name, defaults);
  }

  // Adds a type (user code: an out-of-tree library, a test binary, a Python class). Throws
  // std::invalid_argument when the name is empty, already taken, or the factory is empty.
  void Add(Entry entry) {
    if (entry.name.empty()) throw std::invalid_argument("a " + kind_ + " type needs a name");
    if (Contains(entry.name)) {
      throw std::invalid_argument(kind_ + " type '" + entry.name + "' is already registered");
    }
    if (!entry.factory) {
      throw std::invalid_argument(kind_ + " type '" + entry.name + "' has no factory");
    }
    entries_.push_back(std::move(entry));
  }

  // Removes a type added with Add() (tests that register throw-away types); false when absent.
  bool Remove(const std::string& name) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->name == name) {
        entries_.erase(it);
        return true;
      }
    }
    return false;
  }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace trajlab
