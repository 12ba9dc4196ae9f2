#include "service/serving/recording_reader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "service/serving/session_recorder.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;

// No single entry of a real session comes near this (a Hello with every
// parameter is ~10 KB, a request a few KB).
constexpr uint32_t kMaxEntryBytes = 64 * 1024 * 1024;

// Reads a varint32 at `*at`; false when the bytes end first or it is malformed.
bool ReadVarint(absl::string_view bytes, size_t* at, uint32_t* value, bool* ended) {
  uint64_t result = 0;
  for (int shift = 0; shift < 35; shift += 7) {
    if (*at >= bytes.size()) {
      *ended = true;
      return false;
    }
    const uint8_t byte = static_cast<uint8_t>(bytes[(*at)++]);
    result |= static_cast<uint64_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) {
      if (result > UINT32_MAX) return false;
      *value = static_cast<uint32_t>(result);
      return true;
    }
  }
  return false;
}

}  // namespace

size_t Recording::decision_count() const {
  return static_cast<size_t>(std::count_if(
      entries.begin(), entries.end(), [](const pb::RecordEntry& e) { return e.has_decision(); }));
}

absl::StatusOr<Recording> ParseRecording(const std::string& bytes, const std::string& path,
                                         bool allow_truncated) {
  if (bytes.size() < kRecordingMagic.size() ||
      absl::string_view(bytes).substr(0, kRecordingMagic.size()) != kRecordingMagic) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": not an ss2d session recording (it does not start with \"SS2DREC\")"));
  }
  Recording recording;
  recording.path = path;
  const absl::string_view data(bytes);
  size_t at = kRecordingMagic.size();
  int number = 0;
  while (at < data.size()) {
    ++number;
    const size_t entry_start = at;
    uint32_t size = 0;
    bool ended = false;
    std::string truncated;
    if (!ReadVarint(data, &at, &size, &ended)) {
      if (!ended) {
        return absl::DataLossError(absl::StrCat(path, ": entry ", number, " at byte ", entry_start,
                                                ": malformed length prefix"));
      }
      truncated = absl::StrCat(path, ": truncated: the file ends inside the length of entry ",
                               number, " at byte ", entry_start);
    } else if (size > kMaxEntryBytes) {
      return absl::DataLossError(absl::StrCat(path, ": entry ", number, " at byte ", entry_start,
                                              ": length ", size, " is not plausible (corrupt)"));
    } else if (data.size() - at < size) {
      truncated = absl::StrCat(path, ": truncated: entry ", number, " at byte ", entry_start,
                               " needs ", size, " bytes, only ", data.size() - at, " are left");
    }
    if (!truncated.empty()) {
      if (!allow_truncated || number <= 2) return absl::DataLossError(truncated);
      recording.truncated = truncated;
      break;
    }
    pb::RecordEntry entry;
    if (!entry.ParseFromArray(data.data() + at, static_cast<int>(size))) {
      return absl::DataLossError(absl::StrCat(path, ": entry ", number, " at byte ", entry_start,
                                              " (", size, " bytes) does not parse (corrupt)"));
    }
    at += size;
    if (number == 1) {
      if (!entry.has_header()) {
        return absl::DataLossError(absl::StrCat(path, ": the first entry is not a header"));
      }
      if (entry.header().format_version() != kRecordingFormatVersion) {
        return absl::InvalidArgumentError(absl::StrCat(
            path, ": recording format version ", entry.header().format_version(),
            " is not supported (this build reads version ", kRecordingFormatVersion, ")"));
      }
      recording.header = entry.header();
      continue;
    }
    if (number == 2 && !entry.has_hello()) {
      return absl::DataLossError(absl::StrCat(path, ": the second entry is not the Hello"));
    }
    if (entry.has_header()) {
      return absl::DataLossError(
          absl::StrCat(path, ": entry ", number, " at byte ", entry_start, " is a second header"));
    }
    if (entry.body_case() == pb::RecordEntry::BODY_NOT_SET) {
      return absl::DataLossError(
          absl::StrCat(path, ": entry ", number, " at byte ", entry_start, " has no body"));
    }
    recording.entries.push_back(std::move(entry));
  }
  if (number < 2) {
    return absl::DataLossError(
        absl::StrCat(path, ": truncated: no ", number == 0 ? "header" : "Hello"));
  }
  return recording;
}

absl::StatusOr<Recording> ReadRecording(const std::string& path, bool allow_truncated) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return absl::DataLossError(absl::StrCat("error reading ", path));
  return ParseRecording(bytes.str(), path, allow_truncated);
}

absl::StatusOr<std::vector<std::string>> RecordingFiles(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_directory(path, error)) {
    if (!std::filesystem::exists(path, error)) {
      return absl::NotFoundError(absl::StrCat(path, ": no such file or directory"));
    }
    return std::vector<std::string>{path};
  }
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(path, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.size() > kRecordingSuffix.size() &&
        absl::string_view(name).substr(name.size() - kRecordingSuffix.size()) == kRecordingSuffix) {
      files.push_back(entry.path().string());
    }
  }
  if (error) return absl::UnavailableError(absl::StrCat(path, ": ", error.message()));
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    return absl::NotFoundError(absl::StrCat(path, ": no *", kRecordingSuffix, " files in it"));
  }
  return files;
}

}  // namespace ss2d::serving
