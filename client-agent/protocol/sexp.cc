#include "client-agent/protocol/sexp.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>

namespace ss2d::agent {
namespace {

bool IsWhitespace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool EndsAtom(char c) { return IsWhitespace(c) || c == '(' || c == ')' || c == '"' || c == '\0'; }

absl::Status ErrorAt(std::string_view what, size_t offset) {
  std::string message(what);
  message += " at offset ";
  message += std::to_string(offset);
  return absl::InvalidArgumentError(message);
}

}  // namespace

bool ParseFiniteDouble(std::string_view text, double* value) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = first + text.size();
  double parsed = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, parsed);
  if (ec != std::errc() || ptr != last || !std::isfinite(parsed)) return false;
  *value = parsed;
  return true;
}

bool ParseInt(std::string_view text, int* value) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = first + text.size();
  int parsed = 0;
  const auto [ptr, ec] = std::from_chars(first, last, parsed);
  if (ec != std::errc() || ptr != last) return false;
  *value = parsed;
  return true;
}

// ---------------------------------------------------------------------------
// SexpNode

SexpNode::Kind SexpNode::kind() const { return tree_->nodes_[index_].kind; }

std::string_view SexpNode::text() const {
  const SexpTree::Node& node = tree_->nodes_[index_];
  switch (node.kind) {
    case Kind::kAtom:
      return tree_->text_.substr(node.begin, node.end - node.begin);
    case Kind::kString:
      return tree_->text_.substr(node.begin + 1, node.end - node.begin - 2);
    case Kind::kList:
      break;
  }
  return {};
}

std::string_view SexpNode::source() const {
  const SexpTree::Node& node = tree_->nodes_[index_];
  return tree_->text_.substr(node.begin, node.end - node.begin);
}

size_t SexpNode::begin() const { return tree_->nodes_[index_].begin; }
size_t SexpNode::end() const { return tree_->nodes_[index_].end; }

size_t SexpNode::size() const {
  const SexpTree::Node& node = tree_->nodes_[index_];
  return node.kind == Kind::kList ? node.count : 0;
}

SexpNode SexpNode::operator[](size_t i) const {
  const SexpTree::Node& node = tree_->nodes_[index_];
  return SexpNode(tree_, tree_->children_[node.first + i]);
}

absl::StatusOr<double> SexpNode::AsDouble() const {
  double value = 0.0;
  if (!is_atom() || !ParseFiniteDouble(text(), &value)) return Error("expected a number");
  return value;
}

absl::StatusOr<int> SexpNode::AsInt() const {
  int value = 0;
  if (!is_atom() || !ParseInt(text(), &value)) return Error("expected an integer");
  return value;
}

absl::Status SexpNode::Error(std::string_view what) const { return ErrorAt(what, begin()); }

// ---------------------------------------------------------------------------
// SexpTree

absl::StatusOr<SexpTree> SexpTree::Parse(std::string_view text, const SexpLimits& limits) {
  if (text.size() > limits.max_input_bytes || text.size() >= std::numeric_limits<uint32_t>::max()) {
    return ErrorAt("input of " + std::to_string(text.size()) + " bytes is too large", 0);
  }
  // The server NUL-terminates its datagrams; only NULs and whitespace may
  // follow the first NUL.
  const size_t nul = text.find('\0');
  if (nul != std::string_view::npos) {
    for (size_t i = nul; i < text.size(); ++i) {
      if (text[i] != '\0' && !IsWhitespace(text[i])) return ErrorAt("data after NUL", i);
    }
    text = text.substr(0, nul);
  }

  SexpTree tree;
  tree.text_ = text;
  tree.nodes_.reserve(text.size() / 4 + 2);
  tree.children_.reserve(text.size() / 4 + 2);
  tree.nodes_.push_back(Node{SexpNode::Kind::kList, 0, static_cast<uint32_t>(text.size()), 0, 0});

  std::vector<uint32_t> open_lists;   // node indices of the lists not yet closed
  std::vector<size_t> first_pending;  // per open list: its first entry in `pending`
  std::vector<uint32_t> pending;      // children collected for the open lists

  auto add_node = [&](SexpNode::Kind kind, size_t begin, size_t end) -> absl::StatusOr<uint32_t> {
    if (tree.nodes_.size() > limits.max_nodes) return ErrorAt("too many nodes", begin);
    const auto index = static_cast<uint32_t>(tree.nodes_.size());
    tree.nodes_.push_back(
        Node{kind, static_cast<uint32_t>(begin), static_cast<uint32_t>(end), 0, 0});
    pending.push_back(index);
    return index;
  };
  auto close_list = [&](Node& node, size_t first) {
    node.first = static_cast<uint32_t>(tree.children_.size());
    node.count = static_cast<uint32_t>(pending.size() - first);
    tree.children_.insert(tree.children_.end(), pending.begin() + static_cast<ptrdiff_t>(first),
                          pending.end());
    pending.resize(first);
  };

  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (IsWhitespace(c)) {
      ++i;
    } else if (c == '(') {
      if (open_lists.size() >= limits.max_depth) return ErrorAt("nesting too deep", i);
      absl::StatusOr<uint32_t> index = add_node(SexpNode::Kind::kList, i, i + 1);
      if (!index.ok()) return index.status();
      open_lists.push_back(*index);
      first_pending.push_back(pending.size());
      ++i;
    } else if (c == ')') {
      if (open_lists.empty()) return ErrorAt("unbalanced ')'", i);
      Node& node = tree.nodes_[open_lists.back()];
      node.end = static_cast<uint32_t>(i + 1);
      close_list(node, first_pending.back());
      open_lists.pop_back();
      first_pending.pop_back();
      ++i;
    } else if (c == '"') {
      const size_t close = text.find('"', i + 1);
      if (close == std::string_view::npos) return ErrorAt("unterminated string", i);
      absl::StatusOr<uint32_t> index = add_node(SexpNode::Kind::kString, i, close + 1);
      if (!index.ok()) return index.status();
      i = close + 1;
    } else {
      size_t end = i + 1;
      while (end < text.size() && !EndsAtom(text[end])) ++end;
      absl::StatusOr<uint32_t> index = add_node(SexpNode::Kind::kAtom, i, end);
      if (!index.ok()) return index.status();
      i = end;
    }
  }
  if (!open_lists.empty()) {
    return ErrorAt("unclosed '('", tree.nodes_[open_lists.back()].begin);
  }
  if (pending.empty()) return ErrorAt("no expression", 0);
  close_list(tree.nodes_[0], 0);
  return tree;
}

}  // namespace ss2d::agent
