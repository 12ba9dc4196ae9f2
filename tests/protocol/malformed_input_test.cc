// Hostile and broken datagrams: the parser must return (an error, or for
// lucky mutations a valid message) and never crash or read out of bounds.
// Deterministic: every random input comes from a fixed seed.
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "client-agent/protocol/server_message_parser.h"
#include "client-agent/protocol/sexp.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/protocol/transcript.h"

namespace ss2d::agent {
namespace {

using brain::v1::ServerMessage;
using ::testing::HasSubstr;

constexpr uint32_t kSeed = 20240325;

// One message of each kind in the recordings, plus hand-written forms.
std::vector<std::string> SampleMessages() {
  std::vector<std::string> samples;
  std::vector<std::string> seen_keywords;
  for (const std::string& file : testing::TranscriptFiles(/*annotated=*/false)) {
    for (const testing::TranscriptLine& line : testing::ReadServerTranscript(file)) {
      const std::string keyword = line.message.substr(0, line.message.find_first_of(" )"));
      if (std::find(seen_keywords.begin(), seen_keywords.end(), keyword) == seen_keywords.end() ||
          samples.size() < 40) {
        seen_keywords.push_back(keyword);
        samples.push_back(line.message);
      }
    }
  }
  samples.push_back("(hear 120 -45 our 7 \"pa)s(s7\")");
  samples.push_back(
      "(fullstate 120 (pmode play_on) (vmode high wide) (count 1 2 3 4 5 6 7 8 9) (score 2 1)"
      " ((b) 1 2 3 4) ((p l 1 g 3) -50 0 0.1 0 90 -10 3.5 20 (focus_point 1 2)"
      " (stamina 7000 0.9 0.8 1000) t f y))");
  return samples;
}

// Parses, and checks the result is consistent either way.
void ParseAndCheck(const std::string& input) {
  absl::StatusOr<ServerMessage> parsed = ParseServerMessage(input);
  if (parsed.ok()) {
    EXPECT_NE(parsed->body_case(), ServerMessage::BODY_NOT_SET);
  } else {
    EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_FALSE(parsed.status().message().empty());
  }
}

TEST(MalformedInputTest, EveryTruncatedPrefixIsAnError) {
  const std::vector<std::string> samples = SampleMessages();
  ASSERT_GT(samples.size(), 40u);
  int prefixes = 0;
  for (const std::string& sample : samples) {
    for (size_t length = 0; length < sample.size(); ++length) {
      const std::string prefix = sample.substr(0, length);
      absl::StatusOr<ServerMessage> parsed = ParseServerMessage(prefix);
      EXPECT_FALSE(parsed.ok()) << prefix;
      ++prefixes;
    }
  }
  EXPECT_GT(prefixes, 10000);
}

TEST(MalformedInputTest, UnbalancedParentheses) {
  for (const std::string& sample : SampleMessages()) {
    EXPECT_FALSE(ParseServerMessage(sample + ")").ok());
    EXPECT_FALSE(ParseServerMessage("(" + sample).ok());
    EXPECT_FALSE(ParseServerMessage(")" + sample).ok());
  }
}

TEST(MalformedInputTest, RandomMutationsOfRealMessages) {
  std::mt19937 rng(kSeed);
  const std::vector<std::string> samples = SampleMessages();
  static constexpr char kInteresting[] = "() \"\0-.e0123456789abcfglprtkPBFG";
  const std::string interesting(kInteresting, sizeof(kInteresting) - 1);
  for (int round = 0; round < 20000; ++round) {
    std::string input = samples[rng() % samples.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !input.empty(); ++e) {
      const size_t at = rng() % input.size();
      const char c = (rng() % 2 == 0) ? interesting[rng() % interesting.size()]
                                      : static_cast<char>(rng() % 256);
      switch (rng() % 3) {
        case 0:
          input[at] = c;
          break;
        case 1:
          input.insert(input.begin() + static_cast<std::ptrdiff_t>(at), c);
          break;
        default:
          input.erase(at, 1 + rng() % 8);
          break;
      }
    }
    ParseAndCheck(input);
  }
}

TEST(MalformedInputTest, RandomBinary) {
  std::mt19937 rng(kSeed + 1);
  for (int round = 0; round < 5000; ++round) {
    std::string input(rng() % 600, '\0');
    for (char& c : input) c = static_cast<char>(rng() % 256);
    if (round % 2 == 0 && !input.empty()) input[0] = '(';
    ParseAndCheck(input);
  }
}

TEST(MalformedInputTest, HugeInputs) {
  const std::string megabyte(1 << 20, 'a');
  absl::StatusOr<ServerMessage> atoms = ParseServerMessage("(see " + megabyte + ")");
  ASSERT_FALSE(atoms.ok());
  EXPECT_THAT(atoms.status().message(), HasSubstr("too large"));

  // A 1 MB message within a raised input cap still hits the node cap.
  std::string many;
  while (many.size() < (1 << 20)) many += "(b)";
  SexpLimits limits;
  limits.max_input_bytes = 2 << 20;
  absl::StatusOr<SexpTree> tree = SexpTree::Parse(many, limits);
  ASSERT_FALSE(tree.ok());
  EXPECT_THAT(tree.status().message(), HasSubstr("too many nodes"));

  // A 1 MB quoted string is one node; the reader takes it in stride.
  const std::string quoted = "(hear 1 self \"" + std::string((1 << 20) - 20, 'x') + "\")";
  limits = SexpLimits();
  limits.max_input_bytes = 2 << 20;
  absl::StatusOr<SexpTree> string_tree = SexpTree::Parse(quoted, limits);
  ASSERT_TRUE(string_tree.ok()) << string_tree.status();
  EXPECT_EQ(string_tree->root()[0][3].text().size(), (1u << 20) - 20);
}

TEST(MalformedInputTest, DeepNesting) {
  const std::string open(100000, '(');
  EXPECT_FALSE(ParseServerMessage(open).ok());  // over the input cap
  SexpLimits big_input;
  big_input.max_input_bytes = 1 << 20;
  absl::StatusOr<SexpTree> too_deep = SexpTree::Parse(open, big_input);
  ASSERT_FALSE(too_deep.ok());
  EXPECT_THAT(too_deep.status().message(), HasSubstr("nesting too deep at offset 64"));
  absl::StatusOr<ServerMessage> parsed = ParseServerMessage(std::string(60000, '('));
  ASSERT_FALSE(parsed.ok());
  EXPECT_THAT(parsed.status().message(), HasSubstr("nesting too deep"));

  const std::string balanced = open + std::string(100000, ')');
  EXPECT_FALSE(ParseServerMessage(balanced).ok());

  SexpLimits unlimited_depth;
  unlimited_depth.max_depth = 1 << 20;
  unlimited_depth.max_input_bytes = 1 << 20;
  unlimited_depth.max_nodes = 1 << 20;
  absl::StatusOr<SexpTree> tree = SexpTree::Parse(balanced, unlimited_depth);
  ASSERT_TRUE(tree.ok()) << tree.status();  // no recursion, so no stack overflow
  EXPECT_EQ(tree->root().size(), 1u);
  // The parser proper checks shapes before descending, at any depth.
  EXPECT_FALSE(
      ParseServerMessage("(see 1 " + std::string(60, '(') + std::string(60, ')') + ")").ok());
}

TEST(MalformedInputTest, NulInTheMiddle) {
  const std::string text("(think)\0garbage", 15);
  EXPECT_FALSE(ParseServerMessage(text).ok());
  EXPECT_TRUE(ParseServerMessage(std::string("(think)\0\0\0", 10)).ok());
}

}  // namespace
}  // namespace ss2d::agent
