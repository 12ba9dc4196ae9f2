// Strategy files: the generated bindings cover every proto field, the
// shipped strategies/*.textproto equal the compiled-in strategies field by
// field, overrides apply on top of a base, and bad files are rejected with
// the file, line, column, field and reason.
#include "service/strategy/strategy_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "google/protobuf/util/message_differencer.h"
#include "service/behavior/strategy_factory.h"
#include "service/chain/chain_config.h"

namespace ss2d {
namespace {

using ::testing::HasSubstr;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Errors(const std::vector<StrategyFileError>& errors) {
  std::string out;
  for (const StrategyFileError& e : errors) out += e.ToString() + "\n";
  return out;
}

// Parses and validates `text`; nullptr with `errors` filled on failure.
std::shared_ptr<const StrategyDefinition> Load(const std::string& text,
                                               std::vector<StrategyFileError>* errors,
                                               const std::string& file = "test.textproto") {
  ParsedStrategyFile parsed;
  if (!ParseStrategyText(file, text, &parsed, errors)) return nullptr;
  return DefinitionFromSpec(parsed, "", errors);
}

// "" when equal, else the differing fields.
std::string Differences(const StrategyDefinition& a, const StrategyDefinition& b) {
  brain::v1::StrategySpec spec_a = SpecFromDefinition(a);
  brain::v1::StrategySpec spec_b = SpecFromDefinition(b);
  // Provenance differs by design; compare what plays.
  spec_a.clear_description();
  spec_b.clear_description();
  std::string report;
  google::protobuf::util::MessageDifferencer differencer;
  differencer.ReportDifferencesToString(&report);
  differencer.Compare(spec_a, spec_b);
  return report;
}

TEST(StrategySpecTest, BindingsCoverEveryProtoField) {
  EXPECT_THAT(UnboundProtoFields(), ::testing::IsEmpty());
  // StrategyConfig and ChainConfig have ~215 tunables.
  EXPECT_GT(BoundFieldPaths().size(), 200u);
}

TEST(StrategySpecTest, ShippedFilesEqualTheCompiledInStrategies) {
  for (const char* name :
       {"rules", "chain", "rules_classic", "rules_goal_side_marks", "baseline"}) {
    SCOPED_TRACE(name);
    const std::string file = std::string(SS2D_STRATEGY_DIR) + "/" + name + ".textproto";
    const std::string text = ReadFile(file);
    ASSERT_FALSE(text.empty()) << file;
    std::vector<StrategyFileError> errors;
    std::shared_ptr<const StrategyDefinition> loaded = Load(text, &errors, file);
    ASSERT_NE(loaded, nullptr) << Errors(errors);
    EXPECT_EQ(loaded->name, name);
    EXPECT_EQ(loaded->source, file);
    std::shared_ptr<const StrategyDefinition> compiled = CompiledInDefinition(name);
    ASSERT_NE(compiled, nullptr);
    EXPECT_EQ(loaded->planner, compiled->planner);
    EXPECT_EQ(Differences(*loaded, *compiled), "")
        << "regenerate with: build/bin/ss2d-admin dump " << name;
  }
}

TEST(StrategySpecTest, TheComparisonSeesAChangedField) {
  // The equality above is not vacuous: one changed parameter shows up by name.
  std::vector<StrategyFileError> errors;
  std::shared_ptr<const StrategyDefinition> changed =
      Load("name: \"r2\" base: \"rules\" params { goalie { max_guard_dist: 7.5 } }", &errors);
  ASSERT_NE(changed, nullptr) << Errors(errors);
  EXPECT_THAT(Differences(*changed, *CompiledInDefinition("rules")), HasSubstr("max_guard_dist"));
}

TEST(StrategySpecTest, CompiledInDefinitionsRoundTripThroughText) {
  for (const auto& compiled : CompiledInDefinitions()) {
    SCOPED_TRACE(compiled->name);
    brain::v1::StrategySpec spec = SpecFromDefinition(*compiled);
    spec.set_base(compiled->name);
    std::vector<StrategyFileError> errors;
    std::shared_ptr<const StrategyDefinition> loaded = Load(SpecText(spec), &errors);
    ASSERT_NE(loaded, nullptr) << Errors(errors);
    EXPECT_EQ(Differences(*loaded, *compiled), "");
  }
}

TEST(StrategySpecTest, OverridesApplyOnTopOfTheBase) {
  std::vector<StrategyFileError> errors;
  std::shared_ptr<const StrategyDefinition> d =
      Load(R"pb(
             name: "classic_high_line"
             description: "rules_classic with a higher line"
             base: "rules_classic"
             formation { max_line_gap: 12 }
             budgets { search_ms: 15 }
             params {
               tackle { danger_x: -25 }
               marking { free_unums: [ 8, 10, 11 ] }
             }
           )pb",
           &errors);
  ASSERT_NE(d, nullptr) << Errors(errors);
  const StrategyConfig classic = ClassicRulesConfig({});
  EXPECT_EQ(d->planner, "rules");
  EXPECT_EQ(d->config.formation.max_line_gap, 12.0);
  EXPECT_EQ(d->config.chain_budget_ms, 15.0);
  EXPECT_EQ(d->config.tackle.danger_x, -25.0);
  EXPECT_EQ(d->config.marking.free_unums[0], 8);
  // The rest is the base's.
  EXPECT_EQ(d->config.tackle.min_probability, classic.tackle.min_probability);
  EXPECT_EQ(d->config.press.block_x, classic.press.block_x);
  EXPECT_EQ(d->config.goalie.max_guard_dist, classic.goalie.max_guard_dist);
  EXPECT_EQ(d->description, "rules_classic with a higher line");
}

TEST(StrategySpecTest, ChainPlannerGeneratorsAndBudgets) {
  std::vector<StrategyFileError> errors;
  std::shared_ptr<const StrategyDefinition> d = Load(R"pb(
                                                       name: "chain_pass_shoot"
                                                       base: "chain"
                                                       generators: [ "pass", "shoot" ]
                                                       evaluator: "default"
                                                       budgets { max_nodes: 2000 max_depth: 3 }
                                                       chain {
                                                         pass { max_receiver_dist: 35 }
                                                         opponents { mode: "stay" }
                                                       }
                                                     )pb",
                                                     &errors);
  ASSERT_NE(d, nullptr) << Errors(errors);
  EXPECT_EQ(d->planner, "chain");
  ASSERT_NE(d->config.chain, nullptr);
  const chain::ChainConfig& c = *d->config.chain;
  const chain::ChainConfig defaults;
  EXPECT_EQ(c.pass.max_depth, defaults.pass.max_depth);
  EXPECT_EQ(c.shoot.max_depth, defaults.shoot.max_depth);
  EXPECT_EQ(c.dribble.max_depth, 0);
  EXPECT_EQ(c.hold.max_depth, 0);
  EXPECT_EQ(c.search.limits.max_nodes, 2000);
  EXPECT_EQ(c.search.limits.max_depth, 3);
  EXPECT_EQ(c.pass.max_receiver_dist, 35.0);
  EXPECT_EQ(c.opponents.mode, chain::SimpleOpponentPredictor::Mode::kStay);
  absl::StatusOr<std::unique_ptr<Strategy>> built = BuildStrategy(*d);
  ASSERT_TRUE(built.ok());
  EXPECT_EQ((*built)->name(), "chain");
}

TEST(StrategySpecTest, SyntaxErrorNamesFileLineAndColumn) {
  std::vector<StrategyFileError> errors;
  EXPECT_EQ(
      Load("name: \"x\"\nparams {\n  formation { back_x_share: }\n}\n", &errors, "bad.textproto"),
      nullptr);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].file, "bad.textproto");
  EXPECT_EQ(errors[0].line, 3);
  EXPECT_GT(errors[0].column, 1);
  EXPECT_THAT(errors[0].ToString(), HasSubstr("bad.textproto:3:"));
}

TEST(StrategySpecTest, UnknownFieldIsASyntaxError) {
  std::vector<StrategyFileError> errors;
  EXPECT_EQ(Load("name: \"x\"\nparams { formation { back_x_shar: 0.5 } }\n", &errors), nullptr);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].line, 2);
  EXPECT_THAT(errors[0].reason, HasSubstr("back_x_shar"));
}

TEST(StrategySpecTest, BadValueNamesTheFieldAndItsLine) {
  std::vector<StrategyFileError> errors;
  EXPECT_EQ(Load("name: \"x\"\nparams {\n  formation {\n    y_share: 1.5\n  }\n}\n", &errors),
            nullptr);
  ASSERT_EQ(errors.size(), 1u) << Errors(errors);
  EXPECT_EQ(errors[0].field, "params.formation.y_share");
  EXPECT_EQ(errors[0].line, 4);
  EXPECT_EQ(errors[0].column, 5);
  EXPECT_THAT(errors[0].reason, HasSubstr("[0, 1]"));

  errors.clear();
  EXPECT_EQ(Load("name: \"x\"\nbase: \"chain\"\nchain { search { max_nodes: 0 } }", &errors),
            nullptr);
  ASSERT_EQ(errors.size(), 1u) << Errors(errors);
  EXPECT_EQ(errors[0].field, "chain.search.max_nodes");
  EXPECT_EQ(errors[0].line, 3);

  errors.clear();
  EXPECT_EQ(Load("name: \"x\"\nparams { marking { free_unums: [ 9, 12, 10 ] } }", &errors),
            nullptr);
  ASSERT_EQ(errors.size(), 1u) << Errors(errors);
  EXPECT_THAT(errors[0].reason, HasSubstr("12"));
  errors.clear();
  EXPECT_EQ(Load("name: \"x\"\nparams { marking { free_unums: [ 9, 10 ] } }", &errors), nullptr);
  ASSERT_EQ(errors.size(), 1u) << Errors(errors);
  EXPECT_THAT(errors[0].reason, HasSubstr("exactly 3"));
}

TEST(StrategySpecTest, SemanticErrorsHaveReasons) {
  struct Case {
    const char* text;
    const char* field;
    const char* reason;
  };
  const Case cases[] = {
      {"description: \"no name\"", "name", "required"},
      {"name: \"has space\"", "name", "letters"},
      {"name: \"x\" base: \"fancy\"", "base", "unknown base 'fancy'"},
      {"name: \"x\" planner: \"mcts\"", "planner", "unknown planner 'mcts'"},
      {"name: \"x\" planner: \"baseline\" params { tackle { danger_x: 1 } }", "planner",
       "no parameters"},
      {"name: \"x\" chain { pass { lead: false } }", "chain", "need planner \"chain\""},
      {"name: \"x\" base: \"chain\" generators: \"dance\"", "generators", "unknown generator"},
      {"name: \"x\" base: \"chain\" evaluator: \"nn\"", "evaluator", "unknown evaluator"},
      {"name: \"x\" formation { y_share: 0.3 } params { formation { y_share: 0.4 } }",
       "formation.y_share", "set twice"},
      {"name: \"x\" budgets { search_ms: 0 }", "budgets", "(0, 100]"},
      {"name: \"x\" budgets { search_ms: 10 } params { team { chain_budget_ms: 10 } }", "budgets",
       "twice"},
      {"name: \"x\" models { kind: \"mad\" path: \"/nonexistent/mad.onnx\" }", "models",
       "does not exist"},
      {"name: \"x\" params { kick { max_kicks: 4 } }", "params.kick.max_kicks", "1, 2 or 3"},
      {"name: \"x\" params { set_play { wait_cycles: -1 } }", "params.set_play.wait_cycles",
       ">= 0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    std::vector<StrategyFileError> errors;
    EXPECT_EQ(Load(c.text, &errors), nullptr);
    ASSERT_FALSE(errors.empty());
    EXPECT_EQ(errors[0].file, "test.textproto");
    EXPECT_THAT(errors[0].field, HasSubstr(c.field)) << Errors(errors);
    EXPECT_THAT(errors[0].reason, HasSubstr(c.reason)) << Errors(errors);
  }
}

}  // namespace
}  // namespace ss2d
