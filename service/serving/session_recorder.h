// SessionRecorder: writes one player session's inputs and answers to a
// recording file (proto/ss2d/brain/v1/recording.proto: the magic, a
// versioned header, the Hello, then every DecisionRequest as received with
// its arrival time and the Decision that was built for it).
//
// Contract:
// - Open() creates a new file (never overwrites: <name>.ss2drec, else
//   <name>-2.ss2drec, ...) and queues the magic, header and first Hello.
// - Entries go to an in-memory buffer that is written to the file whenever
//   it holds `buffer_bytes` or `flush_period` has passed since the last
//   write, so memory stays bounded by about one buffer plus one entry and
//   the file is at most `flush_period` behind. Close() (and the destructor)
//   writes the rest and closes the file.
// - A write error is logged once on stderr, closes the file and disables
//   the recorder (ok() turns false; later calls do nothing): it never
//   reaches the caller's decision.
// Not thread-safe: one recorder per session, used under the session's lock.
#ifndef SS2D_SERVICE_SERVING_SESSION_RECORDER_H_
#define SS2D_SERVICE_SERVING_SESSION_RECORDER_H_

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/time/time.h"
#include "ss2d/brain/v1/recording.pb.h"
#include "ss2d/brain/v1/session.pb.h"

namespace ss2d::serving {

// The first 8 bytes of every recording, and the format this code writes.
inline constexpr absl::string_view kRecordingMagic = "SS2DREC\n";
inline constexpr uint32_t kRecordingFormatVersion = 1;
// The file name suffix.
inline constexpr absl::string_view kRecordingSuffix = ".ss2drec";

// `name` with every character outside [A-Za-z0-9._-] replaced by '_'.
std::string SanitizedFileName(absl::string_view name);

// One length-delimited entry (varint byte count + the message) appended to
// `out`.
void AppendDelimited(const google::protobuf::MessageLite& message, std::string* out);

class SessionRecorder {
 public:
  using SteadyClock = std::chrono::steady_clock;

  struct Options {
    size_t buffer_bytes = 64 * 1024;
    absl::Duration flush_period = absl::Seconds(1);
  };

  // A new file in `dir` (which must exist) named after the session key:
  // <match>_<team>_<unum>.ss2drec (sanitized), with -2, -3, ... when taken.
  static absl::StatusOr<std::unique_ptr<SessionRecorder>> Open(const std::string& dir,
                                                               const std::string& session_id,
                                                               const brain::v1::Hello& hello,
                                                               Options options);
  // The same into exactly `path` (truncated if it exists).
  static absl::StatusOr<std::unique_ptr<SessionRecorder>> OpenFile(const std::string& path,
                                                                   const std::string& session_id,
                                                                   const brain::v1::Hello& hello,
                                                                   Options options);
  ~SessionRecorder();

  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  // A later Hello of the session (a resume that changed it).
  void RecordHello(const brain::v1::Hello& hello, SteadyClock::time_point arrival);
  void RecordDecision(const brain::v1::DecisionRequest& request, SteadyClock::time_point arrival,
                      const brain::v1::Decision& decision, const std::string& strategy);
  // Writes the buffer to the file now.
  void Flush();
  // Flushes and closes; idempotent. The status of the last write.
  absl::Status Close();

  bool ok() const { return error_.ok(); }
  const std::string& path() const { return path_; }
  uint64_t decisions_recorded() const { return decisions_; }
  uint64_t bytes_written() const { return bytes_written_; }

 private:
  SessionRecorder(std::FILE* file, std::string path, Options options);
  void Append(brain::v1::RecordEntry& entry, SteadyClock::time_point arrival);
  void Fail(const std::string& what);

  const Options options_;
  std::FILE* file_;
  const std::string path_;
  const SteadyClock::time_point started_;
  SteadyClock::time_point last_write_;
  std::string buffer_;
  uint64_t decisions_ = 0;
  uint64_t bytes_written_ = 0;
  bool closed_ = false;
  absl::Status error_;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_SESSION_RECORDER_H_
