#pragma once
/// \file
/// The exception every mesh reader and network builder throws for a file it cannot use.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace ressort::meshes {

/// A mesh file that cannot be turned into a network. what() is one line of the form
/// `<file name>[:<line>]: <what is wrong> (<how to fix it>)`, e.g.
/// `malformed.obj:19: face index 12 is out of range, the file has 8 vertices (...)`.
/// Nothing is written when it is thrown (README.md, "Conventions" 6, second tier).
class MeshError : public std::runtime_error {
 public:
  /// A MeshError whose what() is `message` (one line, in the form above).
  using std::runtime_error::runtime_error;
};

/// A pin rule that cannot be applied (an index out of range, an empty box, an unknown group):
/// the file is fine, the rule is not, so a scene names the rule (`/mesh/pins/indices/3`).
class PinError : public MeshError {
 public:
  /// A PinError about element `index` of the `rule` list ("indices", "boxes", "nearest" or
  /// "groups" of PinOptions); what() is `message`.
  PinError(const std::string& message, std::string rule, std::size_t index)
      : MeshError(message), rule_(std::move(rule)), index_(index) {}
  /// The PinOptions list of the rule: "indices", "boxes", "nearest" or "groups".
  const std::string& rule() const { return rule_; }
  /// The rule's position in its list, from 0.
  std::size_t index() const { return index_; }

 private:
  std::string rule_;
  std::size_t index_;
};

}  // namespace ressort::meshes
