// ss2d-replay: re-runs session recordings (ss2d-brain --record_dir) offline
// through the brain's world model and strategy and prints whether every
// decision came out the same, and a latency summary per stage.
//
//   ss2d-replay [--strategy_dir DIR] [--strategy NAME] [--per_decision] [--trace FILE]
//               [--world_trace DIR] [--expect_identical] [--allow_truncated]
//               [--truth_rcg FILE --decide_on_truth PARTS] PATH...
//   ss2d-replay --cut_to_cycle C --out DIR PATH...     (shorten recordings)
//
// --truth_rcg gives the recorded match's ground truth (its .rcg) so that
// --decide_on_truth (ss2d-brain's research ablation, TruthParts) applies
// offline (a match recorded with fullstate on needs no .rcg): the identical
// shares then say how many decisions those parts of the truth change.
// PATH: a .ss2drec file or a directory of them. Exit codes: 0 done; 1 a
// recording could not be read or replayed (one line each on stderr says
// why); 2 bad flags; 3 with --expect_identical, some decision differed.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_cat.h"
#include "service/serving/decision_trace.h"
#include "service/serving/model_factory.h"
#include "service/serving/recording_reader.h"
#include "service/serving/session_recorder.h"
#include "service/strategy/strategy_files.h"
#include "service/world/perception/tracker_flags.h"
#include "tools/rcg_reader.h"
#include "tools/replay/replayer.h"

ABSL_FLAG(std::string, strategy, "",
          "replay against this strategy (by name) instead of the recorded one");
ABSL_FLAG(std::string, strategy_dir, "",
          "load the strategy files of this directory (as ss2d-brain --strategy_dir): the "
          "recorded strategy's name, and --strategy, resolve to them first");
ABSL_FLAG(bool, per_decision, false,
          "print one line per decision: file, cycle, seq, identical, replayed and recorded "
          "world_update/decide/total us");
ABSL_FLAG(std::string, trace, "",
          "write the replay's decision trace (JSON lines, as ss2d-brain --decision_trace) here");
ABSL_FLAG(std::string, world_trace, "",
          "write each replayed session's world-model trace (as ss2d-brain --world_trace) into "
          "this directory (created if missing), for ss2d-world-accuracy against the match's .rcg");
ABSL_FLAG(std::string, truth_rcg, "",
          "the recorded match's .rcg: each replayed request gets that cycle's fullstate (for "
          "--decide_on_truth)");
ABSL_FLAG(bool, expect_identical, false, "exit 3 unless every decision equals the recorded one");
ABSL_FLAG(bool, allow_truncated, false,
          "replay the complete entries of a recording cut mid-entry instead of refusing it");
ABSL_FLAG(int, cut_to_cycle, -1,
          "with --out: write each recording shortened to the decisions of cycles <= this");
ABSL_FLAG(std::string, out, "", "output directory for --cut_to_cycle");

namespace {

namespace pb = ::ss2d::brain::v1;

int Cut(const std::vector<ss2d::serving::Recording>& recordings, int cycle,
        const std::string& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  int failures = 0;
  for (const ss2d::serving::Recording& recording : recordings) {
    std::string bytes(ss2d::serving::kRecordingMagic);
    pb::RecordEntry header;
    *header.mutable_header() = recording.header;
    ss2d::serving::AppendDelimited(header, &bytes);
    size_t kept = 0;
    for (const pb::RecordEntry& entry : recording.entries) {
      if (entry.has_decision()) {
        if (entry.decision().request().cycle() > cycle) break;
        ++kept;
      }
      ss2d::serving::AppendDelimited(entry, &bytes);
    }
    const std::string path =
        out_dir + "/" + std::filesystem::path(recording.path).filename().string();
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) {
      std::fprintf(stderr, "ss2d-replay: cannot write %s\n", path.c_str());
      ++failures;
      continue;
    }
    std::printf("%s: %zu decisions, %zu bytes\n", path.c_str(), kept, bytes.size());
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "ss2d-replay [--strategy_dir DIR] [--strategy NAME] [--per_decision] [--trace FILE] PATH...: "
      "replay session "
      "recordings (ss2d-brain --record_dir) offline and report identical decisions and "
      "latencies");
  std::vector<char*> args = absl::ParseCommandLine(argc, argv);
  if (args.size() < 2) {
    std::fprintf(stderr, "ss2d-replay: no recording given (a .ss2drec file or a directory)\n");
    return 2;
  }
  const int cut_to_cycle = absl::GetFlag(FLAGS_cut_to_cycle);
  const std::string out_dir = absl::GetFlag(FLAGS_out);
  if ((cut_to_cycle >= 0) != !out_dir.empty()) {
    std::fprintf(stderr, "ss2d-replay: --cut_to_cycle and --out go together\n");
    return 2;
  }

  std::vector<std::string> files;
  bool failed = false;
  for (size_t i = 1; i < args.size(); ++i) {
    absl::StatusOr<std::vector<std::string>> found = ss2d::serving::RecordingFiles(args[i]);
    if (!found.ok()) {
      std::fprintf(stderr, "ss2d-replay: %s\n", std::string(found.status().message()).c_str());
      failed = true;
      continue;
    }
    files.insert(files.end(), found->begin(), found->end());
  }
  std::vector<ss2d::serving::Recording> recordings;
  for (const std::string& file : files) {
    absl::StatusOr<ss2d::serving::Recording> recording =
        ss2d::serving::ReadRecording(file, absl::GetFlag(FLAGS_allow_truncated));
    if (!recording.ok()) {
      std::fprintf(stderr, "ss2d-replay: %s\n", std::string(recording.status().message()).c_str());
      failed = true;
      continue;
    }
    if (!recording->truncated.empty()) {
      std::fprintf(stderr, "ss2d-replay: note: %s (replaying the %zu complete decisions)\n",
                   recording->truncated.c_str(), recording->decision_count());
    }
    recordings.push_back(*std::move(recording));
  }
  if (cut_to_cycle >= 0) {
    const int code = Cut(recordings, cut_to_cycle, out_dir);
    return failed ? 1 : code;
  }

  std::unique_ptr<ss2d::serving::DecisionTraceWriter> trace;
  if (const std::string path = absl::GetFlag(FLAGS_trace); !path.empty()) {
    absl::StatusOr<std::unique_ptr<ss2d::serving::DecisionTraceWriter>> opened =
        ss2d::serving::DecisionTraceWriter::Open(path, {});
    if (!opened.ok()) {
      std::fprintf(stderr, "ss2d-replay: %s\n", std::string(opened.status().message()).c_str());
      return 2;
    }
    trace = *std::move(opened);
  }

  ss2d::replay::ReplayOptions options;
  options.strategy = absl::GetFlag(FLAGS_strategy);
  std::unique_ptr<ss2d::StrategyFiles> strategy_files;
  if (const std::string dir = absl::GetFlag(FLAGS_strategy_dir); !dir.empty()) {
    // The brain's catalog (compiled-in, default name), the files on top.
    options.strategies = ss2d::serving::DefaultSessionFactories().strategies;
    ss2d::StrategyFiles::Options watch;
    watch.dir = dir;
    watch.poll = absl::ZeroDuration();  // read once
    absl::StatusOr<std::unique_ptr<ss2d::StrategyFiles>> opened =
        ss2d::StrategyFiles::OpenReportingRejects(watch, options.strategies, "ss2d-replay");
    if (!opened.ok()) {
      std::fprintf(stderr, "ss2d-replay: --strategy_dir %s: %s\n", dir.c_str(),
                   std::string(opened.status().message()).c_str());
      return 2;
    }
    strategy_files = *std::move(opened);
  }
  options.world_trace_dir = absl::GetFlag(FLAGS_world_trace);
  if (absl::Status status = ss2d::ApplyPerceptionFlags(options.perception); !status.ok()) {
    std::fprintf(stderr, "ss2d-replay: %s\n", std::string(status.message()).c_str());
    return 2;
  }
  ss2d::rcg::Log truth_log;
  if (const std::string path = absl::GetFlag(FLAGS_truth_rcg); !path.empty()) {
    absl::StatusOr<ss2d::rcg::Log> read = ss2d::rcg::ReadRcgFile(path);
    if (!read.ok()) {
      std::fprintf(stderr, "ss2d-replay: --truth_rcg %s: %s\n", path.c_str(),
                   std::string(read.status().message()).c_str());
      return 2;
    }
    truth_log = *std::move(read);
    options.truth_log = &truth_log;
  }
  if (!options.world_trace_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.world_trace_dir, error);
    if (error) {
      std::fprintf(stderr, "ss2d-replay: --world_trace %s: %s\n", options.world_trace_dir.c_str(),
                   error.message().c_str());
      return 2;
    }
  }
  std::vector<ss2d::replay::SessionReplay> replays;
  for (const ss2d::serving::Recording& recording : recordings) {
    absl::StatusOr<ss2d::replay::SessionReplay> replay =
        ss2d::replay::Replay(recording, options, trace.get());
    if (!replay.ok()) {
      std::fprintf(stderr, "ss2d-replay: %s\n", std::string(replay.status().message()).c_str());
      failed = true;
      if (absl::IsInvalidArgument(replay.status()) && !options.strategy.empty()) return 2;
      continue;
    }
    if (absl::GetFlag(FLAGS_per_decision)) {
      for (const ss2d::replay::ReplayedDecision& d : replay->decisions) {
        std::printf(
            "%s cycle=%d seq=%llu identical=%d world_update_us=%lld/%lld "
            "decide_us=%lld/%lld total_us=%lld/%lld nodes=%lld/%lld\n",
            replay->session.c_str(), d.cycle, static_cast<unsigned long long>(d.sequence),
            d.identical ? 1 : 0, static_cast<long long>(d.world_update_us),
            static_cast<long long>(d.recorded_world_update_us), static_cast<long long>(d.decide_us),
            static_cast<long long>(d.recorded_decide_us), static_cast<long long>(d.total_us),
            static_cast<long long>(d.recorded_total_us), static_cast<long long>(d.nodes),
            static_cast<long long>(d.recorded_nodes));
      }
    }
    if (!replay->first_difference.empty()) {
      std::printf("%s: %zu of %zu identical; first difference at %s\n", replay->session.c_str(),
                  replay->identical, replay->decisions.size(), replay->first_difference.c_str());
    }
    replays.push_back(*std::move(replay));
  }
  if (trace != nullptr) trace->Close();
  std::fputs(ss2d::replay::LatencyReport(replays).c_str(), stdout);
  std::fflush(stdout);
  if (failed) return 1;
  if (absl::GetFlag(FLAGS_expect_identical)) {
    for (const ss2d::replay::SessionReplay& r : replays) {
      if (r.identical != r.decisions.size()) return 3;
    }
  }
  return 0;
}
