// Reading the recorded rcssserver transcripts in tests/data.
//
//   NAME.txt            one server -> player datagram per line
//   NAME.annotated.txt  "WALLTIME SOCKET >>|<< MESSAGE" for every socket
//                       (player, trainer, coach); ">>" is client -> server
#ifndef SS2D_TESTS_PROTOCOL_TRANSCRIPT_H_
#define SS2D_TESTS_PROTOCOL_TRANSCRIPT_H_

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ss2d::agent::testing {

struct TranscriptLine {
  std::string file;  // base name, for failure messages
  int line = 0;      // 1-based
  std::string socket;
  bool client_to_server = false;
  std::string message;
};

inline std::string DataPath(const std::string& name) {
  return std::string(SS2D_TEST_DATA_DIR) + "/" + name;
}

// Base names of the transcripts, sorted; `annotated` picks *.annotated.txt.
inline std::vector<std::string> TranscriptFiles(bool annotated) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(SS2D_TEST_DATA_DIR)) {
    const std::string name = entry.path().filename().string();
    const bool is_txt = name.size() > 4 && name.compare(name.size() - 4, 4, ".txt") == 0;
    const bool is_annotated = name.find(".annotated.") != std::string::npos;
    if (is_txt && is_annotated == annotated) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

inline std::vector<std::string> ReadLines(const std::string& name) {
  std::ifstream in(DataPath(name));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// Every line of a plain transcript, as server -> player messages.
inline std::vector<TranscriptLine> ReadServerTranscript(const std::string& name) {
  std::vector<TranscriptLine> out;
  int number = 0;
  for (std::string& text : ReadLines(name)) {
    ++number;
    if (text.empty()) continue;
    out.push_back(TranscriptLine{name, number, "player", false, std::move(text)});
  }
  return out;
}

// The lines of an annotated transcript; malformed lines are skipped.
inline std::vector<TranscriptLine> ReadAnnotatedTranscript(const std::string& name) {
  std::vector<TranscriptLine> out;
  int number = 0;
  for (const std::string& text : ReadLines(name)) {
    ++number;
    const size_t socket_begin = text.find(' ');
    if (socket_begin == std::string::npos) continue;
    const size_t socket_end = text.find(' ', socket_begin + 1);
    if (socket_end == std::string::npos) continue;
    const size_t arrow = text.find_first_not_of(' ', socket_end);
    if (arrow == std::string::npos || arrow + 3 > text.size()) continue;
    const std::string direction = text.substr(arrow, 2);
    if (direction != ">>" && direction != "<<") continue;
    TranscriptLine line;
    line.file = name;
    line.line = number;
    line.socket = text.substr(socket_begin + 1, socket_end - socket_begin - 1);
    line.client_to_server = direction == ">>";
    line.message = text.substr(arrow + 3);
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace ss2d::agent::testing

#endif  // SS2D_TESTS_PROTOCOL_TRANSCRIPT_H_
