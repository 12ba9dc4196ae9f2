// ReadRecording: loads a session recording written by SessionRecorder
// (proto/ss2d/brain/v1/recording.proto) and checks its structure.
//
// Errors name the file and what is wrong: cannot be read; not a recording
// (no magic); an unknown format_version; an entry that does not parse (its
// number and byte offset); a file that ends inside an entry (truncated: a
// brain killed mid-write, a cut copy); no header / no Hello first. With
// `allow_truncated`, a truncated tail is not an error: the complete entries
// before it are returned and `truncated` says where it was cut. Pure
// function of the file; thread-safe.
#ifndef SS2D_SERVICE_SERVING_RECORDING_READER_H_
#define SS2D_SERVICE_SERVING_RECORDING_READER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "ss2d/brain/v1/recording.pb.h"

namespace ss2d::serving {

struct Recording {
  std::string path;
  brain::v1::RecordingHeader header;
  // Every entry after the header: the first is a Hello.
  std::vector<brain::v1::RecordEntry> entries;
  // Non-empty when the file was cut inside an entry (allow_truncated only).
  std::string truncated;

  size_t decision_count() const;
};

absl::StatusOr<Recording> ReadRecording(const std::string& path, bool allow_truncated = false);

// The same over bytes already in memory (`path` only names them in errors).
absl::StatusOr<Recording> ParseRecording(const std::string& bytes, const std::string& path,
                                         bool allow_truncated = false);

// The recording files (*.ss2drec) of `path`: itself when it is a file, its
// entries (sorted) when it is a directory.
absl::StatusOr<std::vector<std::string>> RecordingFiles(const std::string& path);

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_RECORDING_READER_H_
