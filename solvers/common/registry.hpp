#pragma once
// A name -> factory registry shared by every plug point (Riccati solvers,
// integrators, controllers). One list of names for --help, sorted; a tested
// round trip name -> object -> name. Built-in entries are added explicitly by
// the owner of the registry (static libraries drop self-registering objects),
// and a user adds their own with add().

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace qsddre {

/// Thrown when a name is not registered; the message lists the valid names.
class UnknownNameError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

template <class Base, class Options>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(const Options&)>;

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  /// Registers a factory under name. Throws std::invalid_argument when the
  /// name is empty or already taken (a silent overwrite would hide a typo).
  void add(std::string name, std::string description, Factory factory) {
    if (name.empty()) throw std::invalid_argument(kind_ + " name must not be empty");
    if (entries_.count(name) != 0) throw std::invalid_argument(kind_ + " '" + name + "' is already registered");
    entries_.emplace(std::move(name), Entry{std::move(description), std::move(factory)});
  }

  [[nodiscard]] bool contains(std::string_view name) const {
    return entries_.find(std::string(name)) != entries_.end();
  }

  /// Creates the object registered under name; throws UnknownNameError
  /// naming the valid choices otherwise.
  [[nodiscard]] std::unique_ptr<Base> create(std::string_view name, const Options& options = {}) const {
    const auto it = entries_.find(std::string(name));
    if (it == entries_.end()) {
      throw UnknownNameError("unknown " + kind_ + " '" + std::string(name) + "'; valid choices: " + joined_names());
    }
    return it->second.factory(options);
  }

  /// Registered names, sorted.
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& [name, entry] : entries_) out.push_back(name);
    return out;
  }

  [[nodiscard]] const std::string& description(std::string_view name) const {
    const auto it = entries_.find(std::string(name));
    if (it == entries_.end())
      throw UnknownNameError("unknown " + kind_ + " '" + std::string(name) + "'; valid choices: " + joined_names());
    return it->second.description;
  }

  /// "a, b, c" — for error messages and --help.
  [[nodiscard]] std::string joined_names(std::string_view separator = ", ") const {
    std::string out;
    for (const auto& [name, entry] : entries_) {
      if (!out.empty()) out += separator;
      out += name;
    }
    return out;
  }

  [[nodiscard]] const std::string& kind() const { return kind_; }

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };
  std::string kind_;
  std::map<std::string, Entry, std::less<>> entries_;
};

}  // namespace qsddre
