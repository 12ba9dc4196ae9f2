#include "service/serving/decision_trace.h"

#include <cerrno>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace ss2d::serving {
namespace {

// A JSON string literal (quotes included).
std::string Quoted(absl::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          absl::StrAppendFormat(&out, "\\u%04x", static_cast<unsigned char>(c));
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

}  // namespace

std::string TraceLine(const TraceRecord& r) {
  std::string line = absl::StrFormat(
      "{\"t\":%.6f,\"session\":%s,\"match\":%s,\"team\":%s,\"unum\":%d,\"strategy\":%s,"
      "\"cycle\":%d,\"seq\":%d",
      absl::ToDoubleSeconds(r.received - absl::UnixEpoch()), Quoted(r.session_id),
      Quoted(r.match_id), Quoted(r.team), r.unum, Quoted(r.strategy), r.cycle, r.sequence);
  for (int i = 0; i < kLatencyStageCount; ++i) {
    absl::StrAppend(&line, ",\"", StageName(StageAt(i)), "_us\":", r.profile.values[i]);
  }
  absl::StrAppend(&line, ",\"nodes\":", r.profile[Stage::kNodes],
                  ",\"depth\":", r.profile[Stage::kDepth],
                  ",\"search_us\":", r.profile[Stage::kSearch], "}\n");
  return line;
}

absl::StatusOr<std::unique_ptr<DecisionTraceWriter>> DecisionTraceWriter::Open(
    const std::string& path, Options options) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    return absl::UnavailableError(
        absl::StrCat("cannot open the decision trace ", path, ": ", std::strerror(errno)));
  }
  return std::unique_ptr<DecisionTraceWriter>(new DecisionTraceWriter(file, options));
}

DecisionTraceWriter::DecisionTraceWriter(std::FILE* file, Options options)
    : options_(options), file_(file) {
  thread_ = std::thread([this] { Loop(); });
}

DecisionTraceWriter::~DecisionTraceWriter() { Close(); }

void DecisionTraceWriter::Write(const TraceRecord& record) {
  std::string line = TraceLine(record);
  absl::MutexLock lock(&mu_);
  if (closing_ || pending_.size() >= options_.max_pending_lines) {
    ++dropped_;
    return;
  }
  pending_.push_back(std::move(line));
}

void DecisionTraceWriter::Loop() {
  std::vector<std::string> batch;
  while (true) {
    bool last = false;
    {
      absl::MutexLock lock(&mu_);
      mu_.AwaitWithTimeout(absl::Condition(&closing_), options_.flush_period);
      batch.swap(pending_);
      last = closing_;
    }
    for (const std::string& line : batch) std::fwrite(line.data(), 1, line.size(), file_);
    batch.clear();
    std::fflush(file_);
    if (last) return;
  }
}

void DecisionTraceWriter::Close() {
  {
    absl::MutexLock lock(&mu_);
    if (closed_) return;
    closed_ = true;
    closing_ = true;
  }
  thread_.join();
  std::fclose(file_);
}

uint64_t DecisionTraceWriter::dropped() const {
  absl::MutexLock lock(&mu_);
  return dropped_;
}

}  // namespace ss2d::serving
