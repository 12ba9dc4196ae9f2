#include "service/serving/session_recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "absl/strings/str_cat.h"
#include "google/protobuf/io/coded_stream.h"

#ifndef SS2D_VERSION
#define SS2D_VERSION "unknown"
#endif

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;

int64_t Micros(std::chrono::steady_clock::duration d) {
  return std::chrono::duration_cast<std::chrono::microseconds>(d).count();
}

pb::RecordingHeader HeaderFor(const std::string& session_id, const pb::Hello& hello) {
  pb::RecordingHeader header;
  header.set_format_version(kRecordingFormatVersion);
  header.set_brain_version(SS2D_VERSION);
  header.set_session_id(session_id);
  header.set_match_id(hello.match_id());
  header.set_team_name(hello.team_name());
  header.set_unum(hello.unum());
  header.set_started_unix_us(absl::ToUnixMicros(absl::Now()));
  return header;
}

}  // namespace

std::string SanitizedFileName(absl::string_view name) {
  std::string out(name);
  for (char& c : out) {
    const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    if (!keep) c = '_';
  }
  if (out.empty() || out[0] == '.') out.insert(out.begin(), '_');
  return out;
}

void AppendDelimited(const google::protobuf::MessageLite& message, std::string* out) {
  const size_t size = message.ByteSizeLong();
  uint8_t prefix[10];
  uint8_t* end = google::protobuf::io::CodedOutputStream::WriteVarint32ToArray(
      static_cast<uint32_t>(size), prefix);
  out->append(reinterpret_cast<const char*>(prefix), static_cast<size_t>(end - prefix));
  const size_t at = out->size();
  out->resize(at + size);
  message.SerializeWithCachedSizesToArray(reinterpret_cast<uint8_t*>(&(*out)[at]));
}

absl::StatusOr<std::unique_ptr<SessionRecorder>> SessionRecorder::Open(
    const std::string& dir, const std::string& session_id, const pb::Hello& hello,
    Options options) {
  const std::string base = absl::StrCat(
      dir, "/",
      SanitizedFileName(absl::StrCat(hello.match_id(), "_", hello.team_name(), "_", hello.unum())));
  for (int attempt = 1; attempt <= 1000; ++attempt) {
    const std::string path = attempt == 1 ? absl::StrCat(base, kRecordingSuffix)
                                          : absl::StrCat(base, "-", attempt, kRecordingSuffix);
    // O_EXCL: a recording is never overwritten (a restarted brain, a second
    // session of the same player).
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST) continue;
    if (fd < 0) {
      return absl::UnavailableError(
          absl::StrCat("cannot create the recording ", path, ": ", std::strerror(errno)));
    }
    std::FILE* file = ::fdopen(fd, "wb");
    if (file == nullptr) {
      ::close(fd);
      return absl::UnavailableError(absl::StrCat("cannot open ", path, ": ", std::strerror(errno)));
    }
    std::unique_ptr<SessionRecorder> recorder(new SessionRecorder(file, path, options));
    pb::RecordEntry header;
    *header.mutable_header() = HeaderFor(session_id, hello);
    recorder->Append(header, recorder->started_);
    recorder->RecordHello(hello, recorder->started_);
    return recorder;
  }
  return absl::ResourceExhaustedError(absl::StrCat("1000 recordings named ", base, "* exist"));
}

absl::StatusOr<std::unique_ptr<SessionRecorder>> SessionRecorder::OpenFile(
    const std::string& path, const std::string& session_id, const pb::Hello& hello,
    Options options) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    return absl::UnavailableError(
        absl::StrCat("cannot create the recording ", path, ": ", std::strerror(errno)));
  }
  std::unique_ptr<SessionRecorder> recorder(new SessionRecorder(file, path, options));
  pb::RecordEntry header;
  *header.mutable_header() = HeaderFor(session_id, hello);
  recorder->Append(header, recorder->started_);
  recorder->RecordHello(hello, recorder->started_);
  return recorder;
}

SessionRecorder::SessionRecorder(std::FILE* file, std::string path, Options options)
    : options_(options),
      file_(file),
      path_(std::move(path)),
      started_(SteadyClock::now()),
      last_write_(started_) {
  buffer_.reserve(options_.buffer_bytes + 4096);
  buffer_.append(kRecordingMagic.data(), kRecordingMagic.size());
}

SessionRecorder::~SessionRecorder() { Close().IgnoreError(); }

void SessionRecorder::RecordHello(const pb::Hello& hello, SteadyClock::time_point arrival) {
  if (file_ == nullptr) return;
  pb::RecordEntry entry;
  *entry.mutable_hello() = hello;
  Append(entry, arrival);
}

void SessionRecorder::RecordDecision(const pb::DecisionRequest& request,
                                     SteadyClock::time_point arrival, const pb::Decision& decision,
                                     const std::string& strategy) {
  if (file_ == nullptr) return;
  pb::RecordEntry entry;
  pb::RecordedDecision* recorded = entry.mutable_decision();
  *recorded->mutable_request() = request;
  *recorded->mutable_decision() = decision;
  recorded->set_strategy(strategy);
  Append(entry, arrival);
  ++decisions_;
}

void SessionRecorder::Append(pb::RecordEntry& entry, SteadyClock::time_point arrival) {
  entry.set_arrival_us(Micros(arrival - started_));
  AppendDelimited(entry, &buffer_);
  const SteadyClock::time_point now = SteadyClock::now();
  if (buffer_.size() >= options_.buffer_bytes ||
      now - last_write_ >= absl::ToChronoMicroseconds(options_.flush_period)) {
    Flush();
  }
}

void SessionRecorder::Flush() {
  if (file_ == nullptr) return;
  last_write_ = SteadyClock::now();
  if (!buffer_.empty()) {
    const size_t written = std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    if (written != buffer_.size()) {
      Fail(absl::StrCat("write failed: ", std::strerror(errno)));
      return;
    }
    bytes_written_ += written;
    buffer_.clear();
  }
  if (std::fflush(file_) != 0) Fail(absl::StrCat("write failed: ", std::strerror(errno)));
}

absl::Status SessionRecorder::Close() {
  if (closed_) return error_;
  Flush();
  closed_ = true;
  if (file_ != nullptr) {
    if (std::fclose(file_) != 0) {
      error_ = absl::DataLossError(
          absl::StrCat("recording ", path_, ": close failed: ", std::strerror(errno)));
      std::fprintf(stderr, "ss2d-brain: %s\n", error_.ToString().c_str());
    }
    file_ = nullptr;
  }
  return error_;
}

void SessionRecorder::Fail(const std::string& what) {
  error_ = absl::DataLossError(absl::StrCat("recording ", path_, ": ", what));
  std::fprintf(stderr, "ss2d-brain: %s; recording disabled for this session\n",
               error_.ToString().c_str());
  std::fclose(file_);
  file_ = nullptr;
  buffer_.clear();
  buffer_.shrink_to_fit();
}

}  // namespace ss2d::serving
