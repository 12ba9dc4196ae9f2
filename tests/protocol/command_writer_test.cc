#include "client-agent/protocol/command_writer.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "client-agent/protocol/sexp.h"
#include "gtest/gtest.h"
#include "tests/protocol/transcript.h"

namespace ss2d::agent {
namespace {

using brain::v1::PlayerCommands;

// --- A small reader of recorded command text, test-side only. -------------

double Number(SexpNode node) {
  const absl::StatusOr<double> value = node.AsDouble();
  EXPECT_TRUE(value.ok()) << node.source();
  return value.ok() ? *value : 0.0;
}

// Fills `out` from one recorded command; false for commands the writer
// does not produce (the caller then fails the test).
bool AddRecordedCommand(SexpNode command, PlayerCommands* out) {
  const std::string_view name = command.size() > 0 ? command[0].text() : "";
  const size_t n = command.size();
  if (name == "dash" && (n == 2 || n == 3)) {
    out->mutable_body()->mutable_dash()->set_power(Number(command[1]));
    if (n == 3) out->mutable_body()->mutable_dash()->set_direction(Number(command[2]));
  } else if (name == "turn" && n == 2) {
    out->mutable_body()->mutable_turn()->set_moment(Number(command[1]));
  } else if (name == "kick" && n == 3) {
    out->mutable_body()->mutable_kick()->set_power(Number(command[1]));
    out->mutable_body()->mutable_kick()->set_direction(Number(command[2]));
  } else if (name == "move" && n == 3) {
    out->mutable_body()->mutable_move()->set_x(Number(command[1]));
    out->mutable_body()->mutable_move()->set_y(Number(command[2]));
  } else if (name == "catch" && n == 2) {
    out->mutable_body()->mutable_catch_()->set_direction(Number(command[1]));
  } else if (name == "turn_neck" && n == 2) {
    out->mutable_turn_neck()->set_moment(Number(command[1]));
  } else if (name == "change_view" && n == 2) {
    const std::string_view width = command[1].text();
    out->mutable_change_view()->set_width(width == "narrow"   ? brain::v1::VIEW_WIDTH_NARROW
                                          : width == "normal" ? brain::v1::VIEW_WIDTH_NORMAL
                                                              : brain::v1::VIEW_WIDTH_WIDE);
  } else if (name == "say" && n == 2) {
    out->mutable_say()->set_message(std::string(command[1].text()));
  } else if (name == "done" && n == 1) {
    out->mutable_done();
  } else {
    return false;
  }
  return true;
}

// Token sequence for comparing command text modulo whitespace and number
// formatting: "(" and ")" markers, numbers in canonical form, other atoms
// and strings verbatim.
void Flatten(SexpNode node, std::vector<std::string>* out) {
  if (node.is_list()) {
    out->push_back("(");
    for (size_t i = 0; i < node.size(); ++i) Flatten(node[i], out);
    out->push_back(")");
    return;
  }
  double value = 0.0;
  if (node.is_atom() && ParseFiniteDouble(node.text(), &value)) {
    out->push_back("#" + std::to_string(value));
  } else {
    out->push_back(std::string(node.source()));
  }
}

std::vector<std::string> Tokens(const std::string& text) {
  absl::StatusOr<SexpTree> tree = SexpTree::Parse(text);
  EXPECT_TRUE(tree.ok()) << tree.status() << " for " << text;
  std::vector<std::string> tokens;
  if (tree.ok()) Flatten(tree->root(), &tokens);
  return tokens;
}

TEST(CommandWriterTest, ReproducesEveryRecordedPlayerCommand) {
  int checked = 0;
  for (const std::string& file : testing::TranscriptFiles(/*annotated=*/true)) {
    for (const testing::TranscriptLine& line : testing::ReadAnnotatedTranscript(file)) {
      if (line.socket != "player" || !line.client_to_server) continue;
      SCOPED_TRACE(line.file + ":" + std::to_string(line.line) + " " + line.message);
      absl::StatusOr<SexpTree> tree = SexpTree::Parse(line.message);
      ASSERT_TRUE(tree.ok()) << tree.status();
      const SexpNode root = tree->root();
      std::string written;
      const SexpNode first = root[0];
      if (first.size() > 0 && first[0].IsAtom("init")) {
        ASSERT_GE(first.size(), 3u);
        bool goalie = false;
        for (size_t i = 3; i < first.size(); ++i)
          goalie = goalie || first[i].source() == "(goalie)";
        const absl::StatusOr<int> version = first[2][1].AsInt();
        ASSERT_TRUE(version.ok());
        written = WriteInit(first[1].text(), *version, goalie);
      } else if (first.size() > 0 && first[0].IsAtom("bye")) {
        written = WriteBye();
      } else if (first.size() > 0 && first[0].IsAtom("reconnect")) {
        written = WriteReconnect(first[1].text(), *first[2].AsInt());
      } else {
        PlayerCommands commands;
        for (size_t i = 0; i < root.size(); ++i) {
          ASSERT_TRUE(AddRecordedCommand(root[i], &commands)) << root[i].source();
        }
        written = WriteCommands(commands, /*append_done=*/false);
      }
      EXPECT_EQ(Tokens(written), Tokens(line.message)) << written;
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
}

TEST(CommandWriterTest, EveryCommandInTheServersOrder) {
  PlayerCommands commands;
  commands.mutable_body()->mutable_dash()->set_power(80);
  commands.mutable_body()->mutable_dash()->set_direction(-45.5);
  commands.mutable_turn_neck()->set_moment(30);
  commands.mutable_change_view()->set_width(brain::v1::VIEW_WIDTH_WIDE);
  commands.mutable_change_view()->set_quality(brain::v1::VIEW_QUALITY_LOW);
  commands.mutable_say()->set_message("p7 (x)");
  commands.mutable_point_to()->set_distance(10.25);
  commands.mutable_point_to()->set_direction(-3);
  commands.mutable_attention_to()->set_our_team(true);
  commands.mutable_attention_to()->set_unum(7);
  commands.mutable_change_focus()->set_distance(2.5);
  commands.mutable_change_focus()->set_direction(-10);
  EXPECT_EQ(WriteCommands(commands, /*append_done=*/true),
            "(dash 80 -45.5)(turn_neck 30)(change_view wide low)(say \"p7 (x)\")"
            "(pointto 10.25 -3)(attentionto our 7)(change_focus 2.5 -10)(done)");
}

TEST(CommandWriterTest, BodyCommands) {
  auto write_body = [](const brain::v1::BodyCommand& body) {
    PlayerCommands commands;
    *commands.mutable_body() = body;
    return WriteCommands(commands, false);
  };
  brain::v1::BodyCommand body;
  body.mutable_dash()->set_power(100);
  EXPECT_EQ(write_body(body), "(dash 100)");
  body.mutable_turn()->set_moment(-179.999);
  EXPECT_EQ(write_body(body), "(turn -179.999)");
  body.mutable_kick()->set_power(55.5);
  body.mutable_kick()->set_direction(-0.25);
  EXPECT_EQ(write_body(body), "(kick 55.5 -0.25)");
  body.mutable_tackle()->set_direction(30);
  EXPECT_EQ(write_body(body), "(tackle 30)");
  body.mutable_tackle()->set_foul(true);
  EXPECT_EQ(write_body(body), "(tackle 30 on)");
  body.mutable_tackle()->set_foul(false);
  EXPECT_EQ(write_body(body), "(tackle 30 off)");
  body.mutable_catch_()->set_direction(-90);
  EXPECT_EQ(write_body(body), "(catch -90)");
  body.mutable_move()->set_x(-52.5);
  body.mutable_move()->set_y(0.001);
  EXPECT_EQ(write_body(body), "(move -52.5 0.001)");
  EXPECT_EQ(write_body(brain::v1::BodyCommand()), "");
}

TEST(CommandWriterTest, OffFormsAndEmptyCommands) {
  PlayerCommands commands;
  commands.mutable_point_to()->set_off(true);
  commands.mutable_attention_to()->set_off(true);
  EXPECT_EQ(WriteCommands(commands, false), "(pointto off)(attentionto off)");
  commands.Clear();
  commands.mutable_attention_to()->set_unum(11);
  EXPECT_EQ(WriteCommands(commands, false), "(attentionto opp 11)");
  commands.Clear();
  EXPECT_EQ(WriteCommands(commands, false), "");
  EXPECT_EQ(WriteCommands(commands, true), "(done)");
  commands.mutable_done();
  EXPECT_EQ(WriteCommands(commands, false), "(done)");
  commands.Clear();
  commands.mutable_change_view()->set_width(brain::v1::VIEW_WIDTH_NARROW);
  EXPECT_EQ(WriteCommands(commands, false), "(change_view narrow)");
  commands.mutable_change_view()->set_quality(brain::v1::VIEW_QUALITY_HIGH);
  EXPECT_EQ(WriteCommands(commands, false), "(change_view narrow high)");
  commands.mutable_change_view()->set_width(brain::v1::VIEW_WIDTH_UNSPECIFIED);
  EXPECT_EQ(WriteCommands(commands, false), "");
}

TEST(CommandWriterTest, NonFiniteValuesBecomeZeroAndAreReported) {
  PlayerCommands commands;
  commands.mutable_body()->mutable_kick()->set_power(std::numeric_limits<double>::quiet_NaN());
  commands.mutable_body()->mutable_kick()->set_direction(std::numeric_limits<double>::infinity());
  commands.mutable_turn_neck()->set_moment(-std::numeric_limits<double>::infinity());
  CommandWriteReport report;
  EXPECT_EQ(WriteCommands(commands, false, &report), "(kick 0 0)(turn_neck 0)");
  EXPECT_EQ(report.non_finite_values, 3);
}

TEST(CommandWriterTest, SayDropsCharactersTheServerRejects) {
  PlayerCommands commands;
  commands.mutable_say()->set_message("a\"b\\c\nd-_.+*/?<>");
  CommandWriteReport report;
  EXPECT_EQ(WriteCommands(commands, false, &report), "(say \"abcd-_.+*/?<>\")");
  EXPECT_EQ(report.dropped_say_chars, 3);
}

TEST(CommandWriterTest, NumberFormatting) {
  EXPECT_EQ(FormatNumber(0), "0");
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(80), "80");
  EXPECT_EQ(FormatNumber(-0.5), "-0.5");
  EXPECT_EQ(FormatNumber(0.1 + 0.2), "0.3");
  EXPECT_EQ(FormatNumber(1.0 / 3.0), "0.333333");
  EXPECT_EQ(FormatNumber(123.456789), "123.457");
  EXPECT_EQ(FormatNumber(-179.9999999), "-180");
  EXPECT_EQ(FormatNumber(1234567.8), "1234568");
  EXPECT_EQ(FormatNumber(1e-4), "0.0001");
  EXPECT_EQ(FormatNumber(1.5e-7), "0.00000015");
  EXPECT_EQ(FormatNumber(1e-20), "0");
  EXPECT_EQ(FormatNumber(1e300), "1000000000000");
  EXPECT_EQ(FormatNumber(std::nan("")), "0");
  for (const double value : {1e-9, 3.7e-5, 12345.678, -98765.4321, 1e11}) {
    const std::string text = FormatNumber(value);
    EXPECT_EQ(text.find_first_of("eE"), std::string::npos) << text;
    EXPECT_NEAR(std::stod(text), value, std::fabs(value) * 1e-5 + 1e-12) << text;
  }
}

TEST(CommandWriterTest, InitReconnectBye) {
  EXPECT_EQ(WriteInit("TestTeam", 18, false), "(init TestTeam (version 18))");
  EXPECT_EQ(WriteInit("TestTeam", 18, true), "(init TestTeam (version 18) (goalie))");
  EXPECT_EQ(WriteReconnect("TestTeam", 7), "(reconnect TestTeam 7)");
  EXPECT_EQ(WriteBye(), "(bye)");
  EXPECT_EQ(WriteEarForOpponents(false), "(ear (off opp))");
  EXPECT_EQ(WriteEarForOpponents(true), "(ear (on opp))");
}

}  // namespace
}  // namespace ss2d::agent
