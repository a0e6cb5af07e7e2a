#pragma once
// A name -> factory registry shared by every plug point (Riccati solvers,
// integrators, controllers). One list of names for --help, sorted; a tested
// round trip name -> object -> name. Built-in entries are added explicitly by
// the owner of the registry (static libraries drop self-registering objects),
// and a user adds their own with add() (in a plugin: solvers/common/plugin.hpp).
//
// Each registry is one process-wide object returned by a non-inline accessor
// defined in one .cpp (riccati_solver_registry(), integrator_registry(),
// controller_registry()) through registry_instance() below; executables
// export that accessor, so a plugin loaded with dlopen adds to the same object.

#include <algorithm>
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
    if (it == entries_.end()) throw UnknownNameError(unknown_name_message(name));
    return it->second.factory(options);
  }

  /// unknown <kind> "name" (did you mean "nearest"?); valid choices: a, b, c
  /// (the suggestion when a registered name is within a third of its length in
  /// edit distance, at least 2 edits).
  [[nodiscard]] std::string unknown_name_message(std::string_view name) const {
    std::string message = "unknown " + kind_ + " \"" + std::string(name) + "\"";
    if (const std::string nearest = nearest_name(name); !nearest.empty())
      message += " (did you mean \"" + nearest + "\"?)";
    return message + "; valid choices: " + joined_names();
  }

  /// The registered name closest to name in edit distance, if close enough
  /// (see unknown_name_message); empty otherwise.
  [[nodiscard]] std::string nearest_name(std::string_view name) const {
    std::string best;
    if (name.empty()) return best;
    std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (const auto& [candidate, entry] : entries_) {
      const std::size_t d = edit_distance(name, candidate);
      if (d < best_distance) best_distance = d, best = candidate;
    }
    return best;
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
    if (it == entries_.end()) throw UnknownNameError(unknown_name_message(name));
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
  /// Levenshtein distance (insertions, deletions, substitutions).
  static std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
        diagonal = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      }
    }
    return row[b.size()];
  }

  struct Entry {
    std::string description;
    Factory factory;
  };
  std::string kind_;
  std::map<std::string, Entry, std::less<>> entries_;
};

/// The one instance of registry type R, built on first use with kind and the
/// built-ins add_builtins adds. Call it from the registry's accessor, defined
/// in one .cpp, never from a header.
template <class R>
R& registry_instance(const char* kind, void (*add_builtins)(R&)) {
  static R registry = [&] {
    R r(kind);
    add_builtins(r);
    return r;
  }();
  return registry;
}

}  // namespace qsddre
