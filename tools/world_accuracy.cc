#include "tools/world_accuracy.h"

#include <dirent.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace ss2d {
namespace accuracy {
namespace {

// absl's string_view is not std's in this Abseil build.
absl::string_view Absl(std::string_view s) { return absl::string_view(s.data(), s.size()); }

// A minimal JSON value: enough for the trace lines (objects, arrays,
// numbers, strings, true/false/null).
struct Json {
  enum Kind { kNull, kNumber, kString, kArray, kObject, kBool } kind = kNull;
  double number = 0.0;
  std::string text;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;

  const Json* Get(std::string_view key) const {
    for (const auto& m : members) {
      if (m.first == key) return &m.second;
    }
    return nullptr;
  }
};

class JsonParser {
 public:
  explicit JsonParser(std::string_view s) : s_(s) {}
  bool Parse(Json* out) {
    if (!Value(out, 0)) return false;
    Space();
    return i_ == s_.size();
  }

 private:
  void Space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r'))
      ++i_;
  }
  bool String(std::string* out) {
    if (i_ >= s_.size() || s_[i_] != '"') return false;
    ++i_;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\' && i_ + 1 < s_.size()) ++i_;
      out->push_back(s_[i_++]);
    }
    if (i_ >= s_.size()) return false;
    ++i_;
    return true;
  }
  bool Value(Json* v, int depth) {
    if (depth > 16) return false;
    Space();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{') {
      v->kind = Json::kObject;
      ++i_;
      Space();
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
      for (;;) {
        Space();
        std::string key;
        if (!String(&key)) return false;
        Space();
        if (i_ >= s_.size() || s_[i_] != ':') return false;
        ++i_;
        v->members.emplace_back(std::move(key), Json());
        if (!Value(&v->members.back().second, depth + 1)) return false;
        Space();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
        return false;
      }
    }
    if (c == '[') {
      v->kind = Json::kArray;
      ++i_;
      Space();
      if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
      for (;;) {
        v->items.emplace_back();
        if (!Value(&v->items.back(), depth + 1)) return false;
        Space();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < s_.size() && s_[i_] == ']') return ++i_, true;
        return false;
      }
    }
    if (c == '"') {
      v->kind = Json::kString;
      return String(&v->text);
    }
    for (std::string_view word : {"true", "false", "null"}) {
      if (s_.substr(i_, word.size()) == word) {
        v->kind = word == "null" ? Json::kNull : Json::kBool;
        v->number = word == "true" ? 1.0 : 0.0;
        i_ += word.size();
        return true;
      }
    }
    const size_t start = i_;
    while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' ||
                              s_[i_] == '+' || s_[i_] == '.' || s_[i_] == 'e' || s_[i_] == 'E'))
      ++i_;
    v->kind = Json::kNumber;
    return absl::SimpleAtod(Absl(s_.substr(start, i_ - start)), &v->number);
  }

  std::string_view s_;
  size_t i_ = 0;
};

bool Number(const Json* obj, std::string_view key, double* out) {
  const Json* v = obj == nullptr ? nullptr : obj->Get(key);
  if (v == nullptr || v->kind != Json::kNumber) return false;
  *out = v->number;
  return true;
}
bool Integer(const Json* obj, std::string_view key, int* out) {
  double d = 0.0;
  if (!Number(obj, key, &d)) return false;
  *out = static_cast<int>(std::lround(d));
  return true;
}
bool SideOf(const Json* obj, char* out) {
  const Json* v = obj == nullptr ? nullptr : obj->Get("side");
  if (v == nullptr || v->kind != Json::kString || (v->text != "l" && v->text != "r")) return false;
  *out = v->text[0];
  return true;
}

double Dist(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

void StatJson(const char* name, const Stat& s, std::string* out) {
  absl::StrAppendFormat(out,
                        "\"%s\":{\"n\":%d,\"p50\":%.3f,\"p95\":%.3f,\"mean\":%.3f,\"max\":%.3f}",
                        name, s.n, s.p50, s.p95, s.mean, s.max);
}
void StatText(const std::string& name, const Stat& s, std::string* out) {
  absl::StrAppendFormat(out, "  %-26s n=%-7d p50=%7.3f  p95=%7.3f  mean=%7.3f  max=%7.3f\n", name,
                        s.n, s.p50, s.p95, s.mean, s.max);
}
double Share(size_t a, size_t b) {
  return b == 0 ? 0.0 : 100.0 * static_cast<double>(a) / static_cast<double>(b);
}

}  // namespace

absl::StatusOr<TraceLine> ParseTraceLine(std::string_view line) {
  Json root;
  if (!JsonParser(line).Parse(&root) || root.kind != Json::kObject) {
    return absl::InvalidArgumentError("trace line is not a JSON object");
  }
  TraceLine t;
  const Json* self = root.Get("self");
  const Json* ball = root.Get("ball");
  const Json* players = root.Get("players");
  if (!Integer(&root, "cycle", &t.cycle) || !SideOf(&root, &t.side) ||
      !Integer(&root, "unum", &t.unum) || !Number(self, "x", &t.self_x) ||
      !Number(self, "y", &t.self_y) || !Number(ball, "x", &t.ball_x) ||
      !Number(ball, "y", &t.ball_y) || !Number(ball, "vx", &t.ball_vx) ||
      !Number(ball, "vy", &t.ball_vy) || !Integer(ball, "pos_count", &t.ball_pos_count) ||
      players == nullptr || players->kind != Json::kArray) {
    return absl::InvalidArgumentError("trace line lacks cycle/side/unum/self/ball/players");
  }
  for (const Json& p : players->items) {
    TracePlayer tp;
    if (!SideOf(&p, &tp.side) || !Integer(&p, "unum", &tp.unum) || !Number(&p, "x", &tp.x) ||
        !Number(&p, "y", &tp.y) || !Integer(&p, "pos_count", &tp.pos_count)) {
      return absl::InvalidArgumentError("bad player in trace line");
    }
    t.players.push_back(tp);
  }
  return t;
}

double Percentile(std::vector<double>* values, double q) {
  if (values->empty()) return 0.0;
  std::sort(values->begin(), values->end());
  const double rank = std::clamp(q, 0.0, 100.0) / 100.0 * static_cast<double>(values->size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, values->size() - 1);
  const double f = rank - static_cast<double>(lo);
  return (*values)[lo] + f * ((*values)[hi] - (*values)[lo]);
}

Stat Summarize(std::vector<double> values) {
  Stat s;
  s.n = values.size();
  if (values.empty()) return s;
  s.p50 = Percentile(&values, 50.0);
  s.p95 = Percentile(&values, 95.0);
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.max = values.back();
  return s;
}

int Bucket(int pos_count) {
  if (pos_count <= 0) return 0;
  if (pos_count <= 2) return 1;
  if (pos_count <= 5) return 2;
  if (pos_count <= 10) return 3;
  return 4;
}

const char* BucketName(int bucket) {
  static const char* kNames[kBuckets] = {"0", "1-2", "3-5", "6-10", ">10"};
  return bucket >= 0 && bucket < kBuckets ? kNames[bucket] : "?";
}

int DistBand(double dist) {
  static constexpr double kUpper[kDistBands - 1] = {5.0, 10.0, 20.0, 30.0, 40.0};
  for (int b = 0; b < kDistBands - 1; ++b) {
    if (dist < kUpper[b]) return b;
  }
  return kDistBands - 1;
}

const char* DistBandName(int band) {
  static const char* kNames[kDistBands] = {"0-5", "5-10", "10-20", "20-30", "30-40", ">=40"};
  return band >= 0 && band < kDistBands ? kNames[band] : "?";
}

void CountIdentity(const std::vector<TracePlayer>& estimated, const rcg::Show& truth,
                   char self_side, int self_unum, double max_dist, IdentityCount* count) {
  for (const TracePlayer& e : estimated) {
    const rcg::Player* best = nullptr;
    double best_d = 1e18;
    for (const rcg::Player& p : truth.players) {
      if (!p.on_field() || (p.side == self_side && p.unum == self_unum)) continue;
      const double d = Dist(e.x, e.y, p.x, p.y);
      if (d < best_d) {
        best_d = d;
        best = &p;
      }
    }
    if (best == nullptr) continue;
    ++count->tracked;
    if (best_d > max_dist) continue;
    const bool side_ok = best->side == e.side;
    if (side_ok) ++count->side_right;
    if (e.unum != 0) {
      ++count->with_unum;
      if (side_ok && best->unum == e.unum) ++count->unum_right;
    }
    if (side_ok && (e.unum == 0 || best->unum == e.unum)) ++count->right;
  }
}

void Accumulator::Add(const TraceLine& line) {
  ++counts_.lines;
  const int index = log_->LastShowAt(line.cycle);
  if (index < 0) {
    ++counts_.skipped_no_show;
    return;
  }
  if (log_->ShowCount(line.cycle) > 1) {
    ++counts_.skipped_stoppage;
    return;
  }
  const rcg::Show& show = log_->shows[static_cast<size_t>(index)];
  const rcg::Player* me = show.Find(line.side, line.unum);
  if (me == nullptr) {
    ++counts_.skipped_no_show;
    return;
  }
  ++counts_.lines_scored;
  const double self_err = Dist(line.self_x, line.self_y, me->x, me->y);
  self_.push_back(self_err);
  self_errors_.push_back(
      {self_err, static_cast<double>(line.cycle), static_cast<double>(line.unum)});
  const double ball_err = Dist(line.ball_x, line.ball_y, show.ball.x, show.ball.y);
  ball_all_.push_back(ball_err);
  const double vel_err = Dist(line.ball_vx, line.ball_vy, show.ball.vx, show.ball.vy);
  ball_vel_all_.push_back(vel_err);
  if (Dist(show.ball.vx, show.ball.vy, 0.0, 0.0) >= 1.0) ball_vel_fast_.push_back(vel_err);
  if (line.ball_pos_count == 0) {
    ball_vel_seen_.push_back(vel_err);
    ball_seen_.push_back(ball_err);
    const double true_dist = Dist(show.ball.x, show.ball.y, me->x, me->y);
    ball_seen_dist_[static_cast<size_t>(DistBand(true_dist))].push_back(ball_err);
    ball_seen_rel_.push_back(Dist(line.ball_x - line.self_x, line.ball_y - line.self_y,
                                  show.ball.x - me->x, show.ball.y - me->y));
  }
  for (const TracePlayer& p : line.players) {
    if (p.unum == 0) continue;  // position error needs the identity
    const rcg::Player* t = show.Find(p.side, p.unum);
    if (t == nullptr) continue;
    auto& bucket = (p.side == line.side ? mates_ : opps_)[static_cast<size_t>(Bucket(p.pos_count))];
    bucket.push_back(Dist(p.x, p.y, t->x, t->y));
  }
  CountIdentity(line.players, show, line.side, line.unum, 5.0, &counts_.identity);
}

Report Accumulator::Finish() const {
  Report r = counts_;
  r.self = Summarize(self_);
  r.ball_seen = Summarize(ball_seen_);
  r.ball_all = Summarize(ball_all_);
  r.ball_seen_rel = Summarize(ball_seen_rel_);
  r.ball_vel_seen = Summarize(ball_vel_seen_);
  r.ball_vel_all = Summarize(ball_vel_all_);
  r.ball_vel_fast = Summarize(ball_vel_fast_);
  for (size_t b = 0; b < kDistBands; ++b) r.ball_seen_by_dist[b] = Summarize(ball_seen_dist_[b]);
  for (size_t b = 0; b < kBuckets; ++b) {
    r.teammates[b] = Summarize(mates_[b]);
    r.opponents[b] = Summarize(opps_[b]);
  }
  std::vector<std::array<double, 3>> worst = self_errors_;
  const size_t k = std::min<size_t>(10, worst.size());
  std::partial_sort(worst.begin(), worst.begin() + static_cast<long>(k), worst.end(),
                    [](const auto& a, const auto& b) { return a[0] > b[0]; });
  worst.resize(k);
  r.worst_self = worst;
  return r;
}

absl::Status AddTraceDir(const std::string& dir, Accumulator* acc) {
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) return absl::NotFoundError(absl::StrCat("cannot open directory ", dir));
  std::vector<std::string> files;
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() > 6 && name.compare(name.size() - 6, 6, ".jsonl") == 0) files.push_back(name);
  }
  closedir(d);
  std::sort(files.begin(), files.end());
  if (files.empty()) return absl::NotFoundError(absl::StrCat("no *.jsonl in ", dir));
  for (const std::string& f : files) {
    std::ifstream in(dir + "/" + f);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty()) continue;
      absl::StatusOr<TraceLine> t = ParseTraceLine(line);
      if (!t.ok()) {
        return absl::InvalidArgumentError(absl::StrCat(f, ":", n, ": ", t.status().message()));
      }
      acc->Add(*t);
    }
  }
  return absl::OkStatus();
}

std::string ReportText(const Report& r) {
  std::string out;
  absl::StrAppendFormat(&out, "trace lines %d, scored %d (skipped: %d stoppage, %d without show)\n",
                        r.lines, r.lines_scored, r.skipped_stoppage, r.skipped_no_show);
  out += "position error [m]:\n";
  StatText("self", r.self, &out);
  StatText("ball seen (pos_count 0)", r.ball_seen, &out);
  StatText("ball all", r.ball_all, &out);
  for (int b = 0; b < kDistBands; ++b) {
    StatText(absl::StrCat("ball seen, ", DistBandName(b), " m"),
             r.ball_seen_by_dist[static_cast<size_t>(b)], &out);
  }
  StatText("ball seen, rel. to self", r.ball_seen_rel, &out);
  out += "ball velocity error [m/cycle]:\n";
  StatText("ball seen (pos_count 0)", r.ball_vel_seen, &out);
  StatText("ball all", r.ball_vel_all, &out);
  StatText("ball all, true speed >= 1", r.ball_vel_fast, &out);
  out += "position error [m]:\n";
  for (int b = 0; b < kBuckets; ++b) {
    StatText(absl::StrCat("teammates pos_count ", BucketName(b)),
             r.teammates[static_cast<size_t>(b)], &out);
  }
  for (int b = 0; b < kBuckets; ++b) {
    StatText(absl::StrCat("opponents pos_count ", BucketName(b)),
             r.opponents[static_cast<size_t>(b)], &out);
  }
  const IdentityCount& id = r.identity;
  absl::StrAppendFormat(&out,
                        "identity: %d tracked; right %.1f%% (side right %.1f%%; unum known %.1f%%, "
                        "of which right %.1f%%)\n",
                        id.tracked, Share(id.right, id.tracked), Share(id.side_right, id.tracked),
                        Share(id.with_unum, id.tracked), Share(id.unum_right, id.with_unum));
  out += "worst self errors (err cycle unum):";
  for (const auto& w : r.worst_self)
    absl::StrAppendFormat(&out, " (%.2f %d %d)", w[0], static_cast<int>(w[1]),
                          static_cast<int>(w[2]));
  out += "\n";
  return out;
}

std::string ReportJson(const Report& r) {
  std::string out = "{";
  absl::StrAppendFormat(&out, "\"lines\":%d,\"lines_scored\":%d,", r.lines, r.lines_scored);
  const std::pair<const char*, const Stat*> headline[] = {
      {"self", &r.self},
      {"ball_seen", &r.ball_seen},
      {"ball_all", &r.ball_all},
      {"ball_seen_rel", &r.ball_seen_rel},
      {"ball_vel_seen", &r.ball_vel_seen},
      {"ball_vel_all", &r.ball_vel_all},
      {"ball_vel_fast", &r.ball_vel_fast},
  };
  for (size_t i = 0; i < std::size(headline); ++i) {
    if (i > 0) out += ",";
    StatJson(headline[i].first, *headline[i].second, &out);
  }
  out += ",\"ball_seen_by_dist\":{";
  for (int b = 0; b < kDistBands; ++b) {
    if (b > 0) out += ",";
    StatJson(DistBandName(b), r.ball_seen_by_dist[static_cast<size_t>(b)], &out);
  }
  out += "}";
  for (const char* who : {"teammates", "opponents"}) {
    absl::StrAppendFormat(&out, ",\"%s\":{", who);
    const auto& stats = std::string_view(who) == "teammates" ? r.teammates : r.opponents;
    for (int b = 0; b < kBuckets; ++b) {
      if (b > 0) out += ",";
      StatJson(BucketName(b), stats[static_cast<size_t>(b)], &out);
    }
    out += "}";
  }
  const IdentityCount& id = r.identity;
  absl::StrAppendFormat(&out,
                        ",\"identity\":{\"tracked\":%d,\"right\":%d,\"side_right\":%d,"
                        "\"with_unum\":%d,\"unum_right\":%d,\"right_share\":%.4f}}",
                        id.tracked, id.right, id.side_right, id.with_unum, id.unum_right,
                        Share(id.right, id.tracked) / 100.0);
  return out;
}

}  // namespace accuracy
}  // namespace ss2d
