// StrategyDefinition: one named, immutable recipe for a team's play -- which
// on-ball planner ("rules", "chain") or whole strategy ("baseline") and the
// StrategyConfig it runs with -- from which each session builds its own
// Strategy instance (strategies keep per-player memory, so instances are
// never shared).
//
// Definitions are created once (compiled in, or loaded from a strategy file
// by strategy_loader.h), then only read, and handed around as
// shared_ptr<const StrategyDefinition>: a session holds the one its current
// Strategy was built from, so a definition replaced by a reload is freed when
// the last session has moved on to the new one. Thread-safe (immutable).
#ifndef SS2D_SERVICE_STRATEGY_STRATEGY_DEFINITION_H_
#define SS2D_SERVICE_STRATEGY_STRATEGY_DEFINITION_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "service/behavior/strategy.h"
#include "service/behavior/strategy_config.h"

namespace ss2d {

// The planners a definition can name.
inline constexpr char kPlannerRules[] = "rules";
inline constexpr char kPlannerChain[] = "chain";
inline constexpr char kPlannerBaseline[] = "baseline";

struct StrategyDefinition {
  // The name sessions, assignments and metrics use.
  std::string name;
  std::string description;
  // Where it came from: "compiled-in" or the file's path.
  std::string source = "compiled-in";
  // kPlannerRules, kPlannerChain or kPlannerBaseline.
  std::string planner = kPlannerRules;
  // Its parameters (config.chain: the chain planner's, null = defaults).
  StrategyConfig config;
  // Model files it names (for learned models; loaded by their users).
  std::vector<std::string> model_files;
  // The file's text (empty for compiled-in definitions).
  std::string spec_text;
  // Tests only: when set, Build calls this instead of using `planner`.
  std::function<std::unique_ptr<Strategy>()> make_for_test;
};

// A new Strategy instance from `definition`; INVALID_ARGUMENT for an unknown
// planner.
absl::StatusOr<std::unique_ptr<Strategy>> BuildStrategy(const StrategyDefinition& definition);

// The compiled-in definitions, the same as MakeStrategy's names: "rules",
// "chain", "rules_classic", "rules_goal_side_marks", "baseline".
std::vector<std::shared_ptr<const StrategyDefinition>> CompiledInDefinitions();

// The compiled-in definition called `name`, or nullptr.
std::shared_ptr<const StrategyDefinition> CompiledInDefinition(const std::string& name);

}  // namespace ss2d

#endif  // SS2D_SERVICE_STRATEGY_STRATEGY_DEFINITION_H_
