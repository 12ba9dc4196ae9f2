#include "tools/rcg_reader.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

namespace ss2d {
namespace rcg {
namespace {

// absl's string_view is not std's in this Abseil build.
absl::string_view Absl(std::string_view s) { return absl::string_view(s.data(), s.size()); }

// A parsed s-expression: an atom (text) or a list (children).
struct Node {
  std::string_view atom;
  std::vector<Node> children;
  bool is_list = false;

  const Node* Child(size_t i) const { return i < children.size() ? &children[i] : nullptr; }
};

class SexpParser {
 public:
  explicit SexpParser(std::string_view text) : text_(text) {}

  absl::StatusOr<Node> Parse() {
    SkipSpace();
    Node n;
    if (!ParseNode(&n, 0))
      return absl::InvalidArgumentError(absl::StrCat("bad s-expression at ", pos_));
    return n;
  }

 private:
  void SkipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
  }
  bool ParseNode(Node* n, int depth) {
    if (depth > 32 || pos_ >= text_.size()) return false;
    if (text_[pos_] == '(') {
      n->is_list = true;
      ++pos_;
      for (;;) {
        SkipSpace();
        if (pos_ >= text_.size()) return false;
        if (text_[pos_] == ')') {
          ++pos_;
          return true;
        }
        n->children.emplace_back();
        if (!ParseNode(&n->children.back(), depth + 1)) return false;
      }
    }
    if (text_[pos_] == ')') return false;
    const size_t start = pos_;
    if (text_[pos_] == '"') {
      ++pos_;
      while (pos_ < text_.size() && text_[pos_] != '"') ++pos_;
      if (pos_ >= text_.size()) return false;
      ++pos_;
    } else {
      while (pos_ < text_.size() && text_[pos_] != ' ' && text_[pos_] != '(' &&
             text_[pos_] != ')' && text_[pos_] != '\t' && text_[pos_] != '\n' &&
             text_[pos_] != '\r') {
        ++pos_;
      }
    }
    n->atom = text_.substr(start, pos_ - start);
    return true;
  }

  std::string_view text_;
  size_t pos_ = 0;
};

bool Num(const Node* n, double* v) {
  if (n == nullptr || n->is_list) return false;
  return absl::SimpleAtod(Absl(n->atom), v);
}
bool Int(const Node* n, int* v) {
  if (n == nullptr || n->is_list) return false;
  return absl::SimpleAtoi(Absl(n->atom), v);
}
bool Hex(const Node* n, unsigned* v) {
  if (n == nullptr || n->is_list) return false;
  const std::string s(n->atom);
  char* end = nullptr;
  const unsigned long x = std::strtoul(s.c_str(), &end, 0);
  if (end == s.c_str() || *end != '\0') return false;
  *v = static_cast<unsigned>(x);
  return true;
}

absl::Status ParsePlayer(const Node& n, Player* p) {
  const Node* id = n.Child(0);
  if (id == nullptr || !id->is_list || id->children.size() != 2) {
    return absl::InvalidArgumentError("player without (side unum)");
  }
  const std::string_view side = id->children[0].atom;
  if (side != "l" && side != "r") return absl::InvalidArgumentError("bad player side");
  p->side = side[0];
  if (!Int(&id->children[1], &p->unum)) return absl::InvalidArgumentError("bad unum");
  double v[6];
  if (!Int(n.Child(1), &p->type) || !Hex(n.Child(2), &p->state)) {
    return absl::InvalidArgumentError("bad player type/state");
  }
  for (size_t i = 0; i < 6; ++i) {
    if (!Num(n.Child(3 + i), &v[i])) return absl::InvalidArgumentError("bad player numbers");
  }
  p->x = v[0];
  p->y = v[1];
  p->vx = v[2];
  p->vy = v[3];
  p->body = v[4];
  p->neck = v[5];
  for (size_t i = 9; i < n.children.size(); ++i) {
    const Node& c = n.children[i];
    if (!c.is_list || c.children.empty()) continue;
    const std::string_view tag = c.children[0].atom;
    if (tag == "s") {
      Num(c.Child(1), &p->stamina);
      Num(c.Child(2), &p->effort);
      Num(c.Child(3), &p->recovery);
      Num(c.Child(4), &p->capacity);
    } else if (tag == "c") {
      Int(c.Child(1), &p->kick_count);
      Int(c.Child(2), &p->dash_count);
      Int(c.Child(3), &p->turn_count);
      Int(c.Child(4), &p->catch_count);
      Int(c.Child(5), &p->move_count);
      Int(c.Child(9), &p->tackle_count);
    }
  }
  return absl::OkStatus();
}

}  // namespace

const Player* Show::Find(char side, int unum) const {
  for (const Player& p : players) {
    if (p.side == side && p.unum == unum) return &p;
  }
  return nullptr;
}

absl::StatusOr<Show> ParseShowLine(std::string_view line) {
  absl::StatusOr<Node> root = SexpParser(line).Parse();
  if (!root.ok()) return root.status();
  const Node& n = *root;
  if (!n.is_list || n.children.size() < 3 || n.children[0].atom != "show") {
    return absl::InvalidArgumentError("not a show line");
  }
  Show show;
  if (!Int(n.Child(1), &show.cycle)) return absl::InvalidArgumentError("bad show cycle");
  for (size_t i = 2; i < n.children.size(); ++i) {
    const Node& c = n.children[i];
    if (!c.is_list || c.children.empty() || !c.children[0].is_list) continue;
    const Node& head = c.children[0];
    if (head.children.size() == 1 && head.children[0].atom == "b") {
      double v[4];
      for (size_t k = 0; k < 4; ++k) {
        if (!Num(c.Child(1 + k), &v[k])) return absl::InvalidArgumentError("bad ball");
      }
      show.ball = {v[0], v[1], v[2], v[3]};
    } else if (head.children.size() == 2) {
      Player p;
      if (absl::Status s = ParsePlayer(c, &p); !s.ok()) return s;
      show.players.push_back(p);
    }
  }
  return show;
}

std::map<std::string, double> ParseParamLine(std::string_view line) {
  std::map<std::string, double> out;
  absl::StatusOr<Node> root = SexpParser(line).Parse();
  if (!root.ok()) return out;
  for (const Node& c : root->children) {
    if (!c.is_list || c.children.size() != 2) continue;
    double v = 0.0;
    if (Num(&c.children[1], &v)) out[std::string(c.children[0].atom)] = v;
  }
  return out;
}

int Log::LastShowAt(int cycle) const {
  auto it = index_.find(cycle);
  return it == index_.end() ? -1 : it->second.first;
}

int Log::ShowCount(int cycle) const {
  auto it = index_.find(cycle);
  return it == index_.end() ? 0 : it->second.second;
}

void Log::BuildIndex() {
  index_.clear();
  for (size_t i = 0; i < shows.size(); ++i) {
    auto& e = index_[shows[i].cycle];
    e.first = static_cast<int>(i);
    ++e.second;
  }
}

absl::StatusOr<Log> ParseRcg(std::string_view text) {
  Log log;
  std::string mode = "before_kick_off";
  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    if (line_no == 1 && line.substr(0, 3) == "ULG") {
      int v = 0;
      if (absl::SimpleAtoi(Absl(line.substr(3)), &v)) log.version = v;
      continue;
    }
    if (line.substr(0, 6) == "(show ") {
      absl::StatusOr<Show> show = ParseShowLine(line);
      if (!show.ok()) {
        return absl::InvalidArgumentError(
            absl::StrCat("line ", line_no, ": ", show.status().message()));
      }
      show->play_mode = mode;
      log.shows.push_back(std::move(*show));
    } else if (line.substr(0, 10) == "(playmode ") {
      absl::StatusOr<Node> n = SexpParser(line).Parse();
      int cycle = 0;
      if (n.ok() && n->children.size() >= 3 && Int(n->Child(1), &cycle)) {
        mode = std::string(n->children[2].atom);
        log.play_modes.push_back({cycle, mode});
      }
    } else if (line.substr(0, 6) == "(team ") {
      absl::StatusOr<Node> n = SexpParser(line).Parse();
      if (n.ok() && n->children.size() >= 6) {
        log.left_team = std::string(n->children[2].atom);
        log.right_team = std::string(n->children[3].atom);
        Int(n->Child(4), &log.left_score);
        Int(n->Child(5), &log.right_score);
      }
    } else if (line.substr(0, 14) == "(server_param ") {
      log.server_params = ParseParamLine(line);
    } else if (line.substr(0, 13) == "(player_type ") {
      std::map<std::string, double> t = ParseParamLine(line);
      auto id = t.find("id");
      if (id != t.end() && id->second >= 0 && id->second < 1000) {
        const size_t i = static_cast<size_t>(id->second);
        if (log.player_types.size() <= i) log.player_types.resize(i + 1);
        log.player_types[i] = std::move(t);
      }
    }
  }
  log.BuildIndex();
  return log;
}

absl::StatusOr<Log> ReadRcgFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.size() >= 3 && text.compare(0, 3, "ULG") != 0) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": not a text .rcg (no ULG header)"));
  }
  return ParseRcg(text);
}

}  // namespace rcg
}  // namespace ss2d
