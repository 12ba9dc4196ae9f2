// Session recordings and their replay: the recorder's file reads back
// entry for entry; a write error disables only the recording; truncated and
// corrupt files give a clear error; and a session recorded through the real
// world model and strategy (a real rcssserver transcript vs helios-base)
// replays to the very same commands, decision for decision.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "client-agent/protocol/server_message_parser.h"
#include "google/protobuf/util/message_differencer.h"
#include "service/behavior/strategy_factory.h"
#include "service/serving/model_factory.h"
#include "service/serving/recording_reader.h"
#include "service/serving/session_recorder.h"
#include "service/serving/session_registry.h"
#include "service/strategy/strategy_files.h"
#include "service/strategy/strategy_store.h"
#include "tools/rcg_reader.h"
#include "tools/replay/rcg_fullstate.h"
#include "tools/replay/replayer.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using google::protobuf::util::MessageDifferencer;
using SteadyClock = std::chrono::steady_clock;

std::string TempDir(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "/replay_test_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

pb::Hello SmallHello(int unum) {
  pb::Hello hello;
  hello.set_match_id("m/1");  // '/' must not reach the file name
  hello.set_team_name("REC");
  hello.set_unum(unum);
  hello.set_protocol_version(18);
  hello.set_side(pb::SIDE_LEFT);
  return hello;
}

pb::DecisionRequest Request(int cycle) {
  pb::DecisionRequest request;
  request.set_sequence(static_cast<uint64_t>(cycle) + 1);
  request.set_cycle(cycle);
  request.set_deadline_ms(40);
  request.add_messages()->set_receive_time_ms(cycle * 100.0);
  return request;
}

pb::Decision DecisionFor(int cycle) {
  pb::Decision decision;
  decision.set_sequence(static_cast<uint64_t>(cycle) + 1);
  decision.set_cycle(cycle);
  decision.mutable_commands()->mutable_body()->mutable_dash()->set_power(cycle);
  decision.mutable_timings()->set_total_us(100 + cycle);
  return decision;
}

// A recording with `decisions` decisions and a resume Hello after the first.
std::string WriteSmallRecording(const std::string& dir, int decisions) {
  auto recorder = SessionRecorder::Open(dir, "s1-REC-7", SmallHello(7), {});
  EXPECT_TRUE(recorder.ok()) << recorder.status();
  const SteadyClock::time_point t0 = SteadyClock::now();
  for (int c = 0; c < decisions; ++c) {
    (*recorder)->RecordDecision(Request(c), t0 + std::chrono::milliseconds(100 * c), DecisionFor(c),
                                "rules");
    if (c == 0) {
      pb::Hello resumed = SmallHello(7);
      resumed.set_strategy("chain");
      (*recorder)->RecordHello(resumed, t0 + std::chrono::milliseconds(50));
    }
  }
  EXPECT_TRUE((*recorder)->Close().ok());
  return (*recorder)->path();
}

TEST(SessionRecorderTest, RoundTripKeepsEveryEntryInOrder) {
  const std::string dir = TempDir("roundtrip");
  const std::string path = WriteSmallRecording(dir, 5);
  EXPECT_EQ(std::filesystem::path(path).filename().string(), "m_1_REC_7.ss2drec");

  absl::StatusOr<Recording> recording = ReadRecording(path);
  ASSERT_TRUE(recording.ok()) << recording.status();
  EXPECT_EQ(recording->header.format_version(), kRecordingFormatVersion);
  EXPECT_EQ(recording->header.session_id(), "s1-REC-7");
  EXPECT_EQ(recording->header.match_id(), "m/1");
  EXPECT_EQ(recording->header.unum(), 7);
  EXPECT_GT(recording->header.started_unix_us(), 0);
  ASSERT_EQ(recording->entries.size(), 7u);  // hello, d0, resume hello, d1..d4
  EXPECT_TRUE(MessageDifferencer::Equals(recording->entries[0].hello(), SmallHello(7)));
  EXPECT_EQ(recording->entries[2].hello().strategy(), "chain");
  EXPECT_EQ(recording->decision_count(), 5u);
  int cycle = 0;
  int64_t first_arrival_us = -1;
  for (const pb::RecordEntry& entry : recording->entries) {
    if (!entry.has_decision()) continue;
    EXPECT_TRUE(MessageDifferencer::Equals(entry.decision().request(), Request(cycle)));
    EXPECT_TRUE(MessageDifferencer::Equals(entry.decision().decision(), DecisionFor(cycle)));
    EXPECT_EQ(entry.decision().strategy(), "rules");
    // Arrivals are kept on the recorder's clock, from its start: the first
    // one just after the recorder opened (however long that took under
    // load, well within a second), then 100 ms apart as given.
    if (first_arrival_us < 0) first_arrival_us = entry.arrival_us();
    EXPECT_GE(first_arrival_us, 0);
    EXPECT_LT(first_arrival_us, 1'000'000);
    EXPECT_NEAR(static_cast<double>(entry.arrival_us() - first_arrival_us), 100'000.0 * cycle, 1.0);
    ++cycle;
  }
}

TEST(SessionRecorderTest, NeverOverwritesAnEarlierRecording) {
  const std::string dir = TempDir("twice");
  const std::string first = WriteSmallRecording(dir, 1);
  const std::string second = WriteSmallRecording(dir, 2);
  EXPECT_NE(first, second);
  EXPECT_EQ(std::filesystem::path(second).filename().string(), "m_1_REC_7-2.ss2drec");
  EXPECT_EQ(ReadRecording(first)->decision_count(), 1u);
  EXPECT_EQ(ReadRecording(second)->decision_count(), 2u);
}

TEST(SessionRecorderTest, BufferStaysBoundedAndTheFileFollows) {
  const std::string dir = TempDir("bounded");
  SessionRecorder::Options options;
  options.buffer_bytes = 4096;
  auto recorder = SessionRecorder::OpenFile(dir + "/r.ss2drec", "s", SmallHello(2), options);
  ASSERT_TRUE(recorder.ok());
  for (int c = 0; c < 2000; ++c) {
    (*recorder)->RecordDecision(Request(c), SteadyClock::now(), DecisionFor(c), "rules");
  }
  // Everything but at most one buffer is in the file before Close.
  const auto size_before_close = std::filesystem::file_size(dir + "/r.ss2drec");
  EXPECT_GT((*recorder)->bytes_written(), 0u);
  EXPECT_EQ(size_before_close, (*recorder)->bytes_written());
  ASSERT_TRUE((*recorder)->Close().ok());
  const auto size = std::filesystem::file_size(dir + "/r.ss2drec");
  EXPECT_LE(size - size_before_close, options.buffer_bytes + 200);
  EXPECT_EQ(ReadRecording(dir + "/r.ss2drec")->decision_count(), 2000u);
}

TEST(SessionRecorderTest, WriteErrorDisablesTheRecorderOnly) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  auto recorder = SessionRecorder::OpenFile("/dev/full", "s", SmallHello(3), {});
  ASSERT_TRUE(recorder.ok()) << recorder.status();
  EXPECT_TRUE((*recorder)->ok());
  (*recorder)->RecordDecision(Request(0), SteadyClock::now(), DecisionFor(0), "rules");
  (*recorder)->Flush();
  EXPECT_FALSE((*recorder)->ok());
  // Later calls are harmless no-ops.
  (*recorder)->RecordDecision(Request(1), SteadyClock::now(), DecisionFor(1), "rules");
  const absl::Status closed = (*recorder)->Close();
  EXPECT_FALSE(closed.ok());
  EXPECT_NE(closed.message().find("/dev/full"), std::string::npos) << closed;
}

TEST(RecordingReaderTest, TruncatedFileIsAClearError) {
  const std::string dir = TempDir("truncated");
  const std::string path = WriteSmallRecording(dir, 4);
  const std::string bytes = ReadBytes(path);
  WriteBytes(dir + "/cut.ss2drec", bytes.substr(0, bytes.size() - 3));

  absl::StatusOr<Recording> cut = ReadRecording(dir + "/cut.ss2drec");
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(cut.status().message().find("cut.ss2drec: truncated: entry 7"), std::string::npos)
      << cut.status();
  // Asked to, the complete entries before the cut replay.
  absl::StatusOr<Recording> prefix = ReadRecording(dir + "/cut.ss2drec", /*allow_truncated=*/true);
  ASSERT_TRUE(prefix.ok()) << prefix.status();
  EXPECT_EQ(prefix->decision_count(), 3u);
  EXPECT_NE(prefix->truncated.find("truncated"), std::string::npos);
  // Cut inside the header: nothing to replay, even when allowed.
  WriteBytes(dir + "/tiny.ss2drec", bytes.substr(0, 12));
  EXPECT_FALSE(ReadRecording(dir + "/tiny.ss2drec", true).ok());
}

TEST(RecordingReaderTest, CorruptFilesAreClearErrors) {
  const std::string dir = TempDir("corrupt");
  const std::string bytes = ReadBytes(WriteSmallRecording(dir, 3));

  absl::StatusOr<Recording> not_one = ParseRecording("hello world", "x.ss2drec");
  ASSERT_FALSE(not_one.ok());
  EXPECT_NE(not_one.status().message().find("x.ss2drec: not an ss2d session recording"),
            std::string::npos)
      << not_one.status();

  // An absurd length prefix right after the magic.
  std::string huge = bytes.substr(0, kRecordingMagic.size()) + "\xff\xff\xff\xff\x0f";
  absl::StatusOr<Recording> bad_length = ParseRecording(huge, "h.ss2drec");
  ASSERT_FALSE(bad_length.ok());
  EXPECT_NE(bad_length.status().message().find("entry 1 at byte 8"), std::string::npos)
      << bad_length.status();

  // Garbage inside the second entry (the Hello): it must not parse as one.
  std::string garbled = bytes;
  const size_t header_size = static_cast<unsigned char>(bytes[kRecordingMagic.size()]);
  const size_t hello_at = kRecordingMagic.size() + 1 + header_size;
  for (size_t i = hello_at + 2; i < hello_at + 12 && i < garbled.size(); ++i) garbled[i] = '\xff';
  absl::StatusOr<Recording> bad_entry = ParseRecording(garbled, "g.ss2drec");
  ASSERT_FALSE(bad_entry.ok());
  EXPECT_NE(bad_entry.status().message().find("g.ss2drec: entry 2"), std::string::npos)
      << bad_entry.status();

  // A header of a future format version.
  std::string future(kRecordingMagic);
  pb::RecordEntry header;
  header.mutable_header()->set_format_version(kRecordingFormatVersion + 1);
  AppendDelimited(header, &future);
  absl::StatusOr<Recording> too_new = ParseRecording(future, "f.ss2drec");
  ASSERT_FALSE(too_new.ok());
  EXPECT_NE(too_new.status().message().find("format version 2 is not supported"), std::string::npos)
      << too_new.status();

  EXPECT_EQ(ReadRecording(dir + "/missing.ss2drec").status().code(), absl::StatusCode::kNotFound);
}

// The Hello and sensations of one real transcript (player_v18_vs_helios:
// perception, against helios-base), the way the proxy builds them.
struct Transcript {
  pb::Hello hello;
  std::vector<pb::ServerMessage> sensations;
};

Transcript LoadTranscript(const std::string& path) {
  Transcript t;
  t.hello.set_match_id("rec-test");
  t.hello.set_team_name("SS2D");
  t.hello.set_protocol_version(18);
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    absl::StatusOr<pb::ServerMessage> message = agent::ParseServerMessage(line);
    if (!message.ok()) continue;
    pb::InitParams* init = t.hello.mutable_init();
    switch (message->body_case()) {
      case pb::ServerMessage::kInit:
        if (t.hello.unum() == 0) {
          *init->mutable_init() = message->init();
          t.hello.set_side(message->init().side());
          t.hello.set_unum(message->init().unum());
        }
        break;
      case pb::ServerMessage::kServerParam:
        *init->mutable_server_param() = message->server_param();
        break;
      case pb::ServerMessage::kPlayerParam:
        *init->mutable_player_param() = message->player_param();
        break;
      case pb::ServerMessage::kPlayerType:
        *init->add_player_types() = message->player_type();
        break;
      default:
        t.sensations.push_back(*std::move(message));
    }
  }
  return t;
}

// Plays the transcript through a registry whose sessions record into `dir`
// (the brain's --record_dir path); returns the decisions answered.
int RecordTranscript(const std::string& dir, const std::string& strategy) {
  Transcript t = LoadTranscript(std::string(SS2D_TEST_DATA_DIR) + "/player_v18_vs_helios.txt");
  EXPECT_GT(t.hello.unum(), 0);
  t.hello.set_strategy(strategy);
  SessionFactories factories = DefaultSessionFactories();
  factories.record_dir = dir;
  SessionRegistry registry(SessionRegistry::Options{}, factories);
  absl::StatusOr<SessionRegistry::Attached> attached = registry.Attach(t.hello);
  EXPECT_TRUE(attached.ok()) << attached.status();
  if (!attached.ok()) return 0;
  pb::PlayerCommands previous;
  uint64_t sequence = 0;
  int decisions = 0;
  // One request per think (synch mode), carrying the sensations since the
  // previous one.
  pb::DecisionRequest request;
  int cycle = 0;
  for (const pb::ServerMessage& sensation : t.sensations) {
    *request.add_messages() = sensation;
    if (sensation.has_sense_body()) cycle = sensation.sense_body().time();
    if (!sensation.has_think()) continue;
    request.set_sequence(++sequence);
    request.set_cycle(cycle);  // as the proxy sets it: the latest sensation's
    request.set_deadline_ms(40);
    request.set_trigger(pb::DECISION_TRIGGER_THINK);
    if (sequence > 1) *request.mutable_previous_sent() = previous;
    absl::StatusOr<pb::Decision> decision = attached->session->Decide(
        attached->token, request, SteadyClock::now(), DecisionTimingOptions{});
    EXPECT_TRUE(decision.ok()) << decision.status();
    if (!decision.ok()) break;
    previous = decision->commands();
    ++decisions;
    request.Clear();
  }
  registry.Remove(*attached);  // the session ends: its recording is closed
  return decisions;
}

TEST(ReplayTest, RecordedSessionReplaysToTheSameDecisions) {
  const std::string dir = TempDir("replay");
  const int decisions = RecordTranscript(dir, "");
  ASSERT_GT(decisions, 20);
  absl::StatusOr<std::vector<std::string>> files = RecordingFiles(dir);
  ASSERT_TRUE(files.ok()) << files.status();
  ASSERT_EQ(files->size(), 1u);
  absl::StatusOr<Recording> recording = ReadRecording(files->front());
  ASSERT_TRUE(recording.ok()) << recording.status();
  ASSERT_EQ(recording->decision_count(), static_cast<size_t>(decisions));

  absl::StatusOr<replay::SessionReplay> same = replay::Replay(*recording, {});
  ASSERT_TRUE(same.ok()) << same.status();
  EXPECT_EQ(same->decisions.size(), static_cast<size_t>(decisions));
  EXPECT_EQ(same->identical, same->decisions.size()) << same->first_difference;
  EXPECT_EQ(same->strategy, ::ss2d::kDefaultStrategyName);
  EXPECT_EQ(same->recorded_strategy, ::ss2d::kDefaultStrategyName);
  const std::string report = replay::LatencyReport({*same});
  EXPECT_NE(report.find("identical decisions: " + std::to_string(decisions) + " of " +
                        std::to_string(decisions) + " (100.00 %)"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("world_update"), std::string::npos);

  // Another strategy decides differently somewhere (and says which it was).
  replay::ReplayOptions baseline;
  baseline.strategy = "baseline";
  absl::StatusOr<replay::SessionReplay> other = replay::Replay(*recording, baseline);
  ASSERT_TRUE(other.ok()) << other.status();
  EXPECT_EQ(other->decisions.size(), static_cast<size_t>(decisions));
  EXPECT_LT(other->identical, other->decisions.size());
  EXPECT_FALSE(other->first_difference.empty());

  replay::ReplayOptions unknown;
  unknown.strategy = "no_such_strategy";
  absl::StatusOr<replay::SessionReplay> refused = replay::Replay(*recording, unknown);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("unknown strategy 'no_such_strategy'"),
            std::string::npos);
}

// --strategy_dir: the replay resolves strategies as the brain does, from
// the files first, so a recorded match can be replayed against a file.
TEST(ReplayTest, StrategyFilesReplaceTheRecordedStrategyAndCanBeNamed) {
  const std::string dir = TempDir("replay_files");
  std::filesystem::create_directories(dir + "/rec");
  const int decisions = RecordTranscript(dir + "/rec", "");
  ASSERT_GT(decisions, 20);
  absl::StatusOr<Recording> recording = ReadRecording(RecordingFiles(dir + "/rec")->front());
  ASSERT_TRUE(recording.ok()) << recording.status();
  const std::string files = dir + "/strategies";
  std::filesystem::create_directories(files);
  std::ofstream(files + "/same.textproto") << "name: \"same\"\nbase: \"rules\"\n";
  std::ofstream(files + "/other.textproto") << "name: \"other\"\nbase: \"baseline\"\n";
  auto load = [&files]() {
    auto store = std::make_shared<StrategyStore>();
    StrategyFiles::Options options;
    options.dir = files;
    options.poll = absl::ZeroDuration();
    absl::StatusOr<std::unique_ptr<StrategyFiles>> opened = StrategyFiles::Open(options, store);
    EXPECT_TRUE(opened.ok()) << opened.status();
    if (opened.ok()) {
      EXPECT_TRUE((*opened)->initial_report().errors.empty());
    }
    return store;
  };

  replay::ReplayOptions same;
  same.strategies = load();
  same.strategy = "same";
  absl::StatusOr<replay::SessionReplay> replayed = replay::Replay(*recording, same);
  ASSERT_TRUE(replayed.ok()) << replayed.status();
  EXPECT_EQ(replayed->strategy, "same");
  EXPECT_EQ(replayed->identical, replayed->decisions.size()) << replayed->first_difference;

  replay::ReplayOptions other;
  other.strategies = load();
  other.strategy = "other";
  replayed = replay::Replay(*recording, other);
  ASSERT_TRUE(replayed.ok()) << replayed.status();
  EXPECT_EQ(replayed->strategy, "other");
  EXPECT_LT(replayed->identical, replayed->decisions.size());

  // A file named like the recorded strategy replaces it without --strategy.
  std::ofstream(files + "/rules.textproto") << "name: \"rules\"\nbase: \"baseline\"\n";
  replay::ReplayOptions recorded_name;
  recorded_name.strategies = load();
  replayed = replay::Replay(*recording, recorded_name);
  ASSERT_TRUE(replayed.ok()) << replayed.status();
  EXPECT_EQ(replayed->strategy, "rules");
  EXPECT_LT(replayed->identical, replayed->decisions.size());

  replay::ReplayOptions unknown;
  unknown.strategies = load();
  unknown.strategy = "no_such_file";
  absl::StatusOr<replay::SessionReplay> refused = replay::Replay(*recording, unknown);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("unknown strategy 'no_such_file'"), std::string::npos)
      << refused.status();
  EXPECT_NE(refused.status().message().find(" other"), std::string::npos) << refused.status();
}

TEST(ReplayTest, ChainStrategyRecordingReplaysIdentically) {
  const std::string dir = TempDir("replay_chain");
  const int decisions = RecordTranscript(dir, "chain");
  ASSERT_GT(decisions, 20);
  absl::StatusOr<Recording> recording = ReadRecording(RecordingFiles(dir)->front());
  ASSERT_TRUE(recording.ok()) << recording.status();
  absl::StatusOr<replay::SessionReplay> same = replay::Replay(*recording, {});
  ASSERT_TRUE(same.ok()) << same.status();
  EXPECT_EQ(same->recorded_strategy, "chain");
  // The chain search is anytime: under a loaded machine a search may stop at
  // its deadline after fewer nodes than in the recording. Every decision
  // whose search expanded as many nodes as recorded must be the same.
  size_t same_nodes = 0;
  for (const replay::ReplayedDecision& d : same->decisions) {
    if (d.nodes != d.recorded_nodes) continue;
    ++same_nodes;
    EXPECT_TRUE(d.identical) << "cycle " << d.cycle << " nodes " << d.nodes;
  }
  EXPECT_GT(same_nodes, same->decisions.size() / 2);
}

// --world_trace: the replayed session writes the brain's world-model trace,
// one JSON line per decision, so a perception change can be scored offline
// against the match's .rcg.
TEST(ReplayTest, WorldTraceHasOneLinePerDecision) {
  const std::string dir = TempDir("replay_world_trace");
  const int decisions = RecordTranscript(dir, "");
  ASSERT_GT(decisions, 20);
  absl::StatusOr<Recording> recording = ReadRecording(RecordingFiles(dir)->front());
  ASSERT_TRUE(recording.ok()) << recording.status();
  replay::ReplayOptions options;
  options.world_trace_dir = dir + "/world";
  std::filesystem::create_directories(options.world_trace_dir);
  absl::StatusOr<replay::SessionReplay> replayed = replay::Replay(*recording, options);
  ASSERT_TRUE(replayed.ok()) << replayed.status();
  std::vector<std::filesystem::path> traces;
  for (const auto& entry : std::filesystem::directory_iterator(options.world_trace_dir)) {
    traces.push_back(entry.path());
  }
  ASSERT_EQ(traces.size(), 1u);
  std::ifstream in(traces.front());
  std::string line;
  int lines = 0, with_ball = 0, with_body = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_EQ(line.front(), '{');
    EXPECT_NE(line.find("\"cycle\""), std::string::npos);
    if (line.find("\"ball\"") != std::string::npos) ++with_ball;
    // Each line carries the decision taken on that world.
    EXPECT_NE(line.find(",\"decision\":{\"intent\":\""), std::string::npos) << line;
    if (line.find("\"body\":\"dash ") != std::string::npos ||
        line.find("\"body\":\"turn ") != std::string::npos ||
        line.find("\"body\":\"move ") != std::string::npos ||
        line.find("\"body\":\"kick ") != std::string::npos) {
      ++with_body;
    }
  }
  EXPECT_EQ(lines, decisions);
  EXPECT_EQ(with_ball, lines);
  EXPECT_EQ(with_body, lines);
}

// A show line becomes the fullstate the server would have sent: global
// frame, sides, flags; players not on the field are left out.
TEST(RcgFullStateTest, AShowBecomesTheServersFullstate) {
  const std::string text =
      "ULG6\n(playmode 0 play_on)\n"
      "(show 12 ((b) 1.5 -2 0.5 0.25) "
      "((l 1) 3 0x9 -50 1 0.1 0 10 20 (v h 120) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0)) "
      "((r 7) 2 0x1003 4 -5 -0.2 0.3 -170 -30 (v h 90) (s 7000 0.9 1 120000) "
      "(c 1 2 3 0 0 0 0 0 0 0 0 0)) "
      "((r 8) 0 0x0 0 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0)))\n";
  absl::StatusOr<rcg::Log> log = rcg::ParseRcg(text);
  ASSERT_TRUE(log.ok()) << log.status();
  ASSERT_EQ(log->LastShowAt(12), 0);
  const pb::FullState fs = replay::FullStateFromShow(log->shows[0]);
  EXPECT_EQ(fs.time(), 12);
  EXPECT_EQ(fs.play_mode(), "play_on");
  EXPECT_DOUBLE_EQ(fs.ball().x(), 1.5);
  EXPECT_DOUBLE_EQ(fs.ball().vy(), 0.25);
  ASSERT_EQ(fs.players_size(), 2);  // #8 of the right is off the field
  const pb::FullStatePlayer& goalie = fs.players(0);
  EXPECT_EQ(goalie.side(), pb::SIDE_LEFT);
  EXPECT_TRUE(goalie.goalie());
  EXPECT_EQ(goalie.type(), 3);
  EXPECT_DOUBLE_EQ(goalie.body(), 10.0);
  const pb::FullStatePlayer& seven = fs.players(1);
  EXPECT_EQ(seven.side(), pb::SIDE_RIGHT);
  EXPECT_EQ(seven.unum(), 7);
  EXPECT_FALSE(seven.goalie());
  EXPECT_TRUE(seven.kicking());
  EXPECT_TRUE(seven.tackling());
  EXPECT_DOUBLE_EQ(seven.x(), 4.0);
  EXPECT_DOUBLE_EQ(seven.vy(), 0.3);
  EXPECT_DOUBLE_EQ(seven.neck(), -30.0);
  EXPECT_DOUBLE_EQ(seven.stamina(), 7000.0);
}

// --truth_rcg: the game log's truth reaches the replayed decisions only
// through the parts asked for.
TEST(ReplayTest, TheGameLogsTruthChangesOnlyTheDecisionsOfTheChosenParts) {
  const std::string dir = TempDir("replay_truth");
  const int decisions = RecordTranscript(dir, "");
  ASSERT_GT(decisions, 20);
  absl::StatusOr<Recording> recording = ReadRecording(RecordingFiles(dir)->front());
  ASSERT_TRUE(recording.ok()) << recording.status();
  // A "truth" with the ball somewhere else at every recorded cycle.
  std::string text = "ULG6\n(playmode 0 play_on)\n";
  int shows = 0;
  int last_cycle = -1;
  for (const pb::RecordEntry& entry : recording->entries) {
    if (!entry.has_decision()) continue;
    const int cycle = entry.decision().request().cycle();
    if (cycle == last_cycle) continue;
    last_cycle = cycle;
    absl::StrAppend(&text, "(show ", cycle,
                    " ((b) 30 -20 0 0) ((r 9) 0 0x1 25 -18 0 0 180 0 (v h 90) "
                    "(s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0)))\n");
    ++shows;
  }
  ASSERT_GT(shows, 20);
  absl::StatusOr<rcg::Log> log = rcg::ParseRcg(text);
  ASSERT_TRUE(log.ok()) << log.status();

  replay::ReplayOptions no_parts;
  no_parts.truth_log = &*log;
  absl::StatusOr<replay::SessionReplay> same = replay::Replay(*recording, no_parts);
  ASSERT_TRUE(same.ok()) << same.status();
  EXPECT_EQ(same->identical, same->decisions.size()) << same->first_difference;

  replay::ReplayOptions ball = no_parts;
  ball.perception.decide_on_truth.ball = true;
  absl::StatusOr<replay::SessionReplay> moved = replay::Replay(*recording, ball);
  ASSERT_TRUE(moved.ok()) << moved.status();
  size_t same_body = 0;
  for (const replay::ReplayedDecision& d : moved->decisions) same_body += d.identical_body;
  // (The transcript starts before the kick-off, where the ball matters
  // less.)
  EXPECT_LT(same_body, moved->decisions.size() * 9 / 10);
  const std::string report = replay::LatencyReport({*moved});
  EXPECT_NE(report.find("identical body commands: "), std::string::npos) << report;
  EXPECT_NE(report.find("recorded kicks replayed as the same kick: "), std::string::npos) << report;
}

TEST(ReplayTest, PercentileIsNearestRank) {
  EXPECT_EQ(replay::Percentile({}, 0.5), 0.0);
  EXPECT_EQ(replay::Percentile({5, 1, 3, 2, 4}, 0.5), 3.0);
  EXPECT_EQ(replay::Percentile({5, 1, 3, 2, 4}, 0.99), 5.0);
  EXPECT_EQ(replay::Percentile({5, 1, 3, 2, 4}, 0.0), 1.0);
}

}  // namespace
}  // namespace ss2d::serving
