// SexpTree: a bounded, non-recursive reader for rcssserver's S-expressions.
//
// Grammar (whitespace = space, tab, CR, LF; a trailing NUL ends the input):
//   expr   := list | string | atom
//   list   := '(' expr* ')'
//   string := '"' any byte except '"' ... '"'   (may hold spaces and parens)
//   atom   := a run of bytes that are not whitespace, '(', ')', '"' or NUL
// Numbers are atoms; AsDouble/AsInt convert them on demand.
//
// Contract:
//  - Parse never crashes and never reads outside `text`; malformed input
//    gives absl::InvalidArgumentError naming the byte offset.
//  - Input size, nesting depth and node count are capped (SexpLimits), so a
//    hostile datagram costs bounded time and memory. The reader uses an
//    explicit stack, never recursion.
//  - The tree refers into `text` (string_view); `text` must outlive it.
//  - A parsed tree is immutable and safe to read from several threads.
#ifndef SS2D_CLIENT_AGENT_PROTOCOL_SEXP_H_
#define SS2D_CLIENT_AGENT_PROTOCOL_SEXP_H_

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace ss2d::agent {

struct SexpLimits {
  // rcssserver's buffer is 8 KiB; leave room for larger future messages.
  size_t max_input_bytes = 64 * 1024;
  size_t max_depth = 64;
  // Nodes besides the synthetic root.
  size_t max_nodes = 64 * 1024;
};

class SexpTree;

// A cheap handle to one node of a SexpTree (valid while the tree lives).
class SexpNode {
 public:
  enum class Kind : uint8_t { kAtom, kString, kList };

  Kind kind() const;
  bool is_atom() const { return kind() == Kind::kAtom; }
  bool is_string() const { return kind() == Kind::kString; }
  bool is_list() const { return kind() == Kind::kList; }
  // True when this node is the atom `word`.
  bool IsAtom(std::string_view word) const { return is_atom() && text() == word; }

  // Atom: its bytes. String: the bytes between the quotes. List: empty.
  std::string_view text() const;
  // The node's whole source text, e.g. "(f c)" or "\"a)b\"".
  std::string_view source() const;
  // Byte offsets of the node in the parsed text: [begin, end).
  size_t begin() const;
  size_t end() const;

  // Children of a list (0 for atoms and strings).
  size_t size() const;
  // Requires i < size().
  SexpNode operator[](size_t i) const;

  // Numeric value of an atom; an error (with offset) otherwise. AsDouble
  // accepts decimal and exponent forms but rejects inf/nan.
  absl::StatusOr<double> AsDouble() const;
  absl::StatusOr<int> AsInt() const;

  // An InvalidArgumentError "<what> at offset N".
  absl::Status Error(std::string_view what) const;

 private:
  friend class SexpTree;
  SexpNode(const SexpTree* tree, uint32_t index) : tree_(tree), index_(index) {}
  const SexpTree* tree_;
  uint32_t index_;
};

class SexpTree {
 public:
  // Parses every top-level expression of `text`. An input with no
  // expression at all is an error.
  static absl::StatusOr<SexpTree> Parse(std::string_view text, const SexpLimits& limits = {});

  // A synthetic list holding the top-level expressions.
  SexpNode root() const { return SexpNode(this, 0); }
  std::string_view text() const { return text_; }

  SexpTree(SexpTree&&) = default;
  SexpTree& operator=(SexpTree&&) = default;

 private:
  friend class SexpNode;
  struct Node {
    SexpNode::Kind kind;
    uint32_t begin;  // offset of the first byte
    uint32_t end;    // one past the last byte
    uint32_t first;  // list: index into children_
    uint32_t count;  // list: number of children
  };
  SexpTree() = default;

  std::string_view text_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> children_;
};

// Parses a decimal number (no leading '+', no inf/nan) without allocating.
bool ParseFiniteDouble(std::string_view text, double* value);
bool ParseInt(std::string_view text, int* value);

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_PROTOCOL_SEXP_H_
