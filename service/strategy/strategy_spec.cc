#include "service/strategy/strategy_spec.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "google/protobuf/io/tokenizer.h"
#include "service/chain/chain_config.h"

namespace ss2d {
namespace {

namespace pb = ::ss2d::brain::v1;
using ::google::protobuf::FieldDescriptor;
using ::google::protobuf::Message;
using ::google::protobuf::Reflection;
using ::google::protobuf::TextFormat;

// fn(group, field, member) for every generated binding.
template <typename Fn>
void ForEachStrategyField(StrategyConfig& c, Fn& fn) {
#define SS2D_STRATEGY_FIELD(group, field, member) fn(#group, #field, c.member);
#define SS2D_CHAIN_FIELD(group, field, member)
#include "service/strategy/strategy_fields.inc"
#undef SS2D_STRATEGY_FIELD
#undef SS2D_CHAIN_FIELD
}

template <typename Fn>
void ForEachChainField(chain::ChainConfig& c, Fn& fn) {
#define SS2D_STRATEGY_FIELD(group, field, member)
#define SS2D_CHAIN_FIELD(group, field, member) fn(#group, #field, c.member);
#include "service/strategy/strategy_fields.inc"
#undef SS2D_STRATEGY_FIELD
#undef SS2D_CHAIN_FIELD
}

constexpr const char* kGenerators[] = {"shoot", "pass", "cross", "dribble", "clear", "hold"};

class Collector final : public google::protobuf::io::ErrorCollector {
 public:
  Collector(std::string file, std::vector<StrategyFileError>* errors)
      : file_(std::move(file)), errors_(errors) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    errors_->push_back({file_, line + 1, column + 1, "", message});
  }
  void AddWarning(int line, google::protobuf::io::ColumnNumber column,
                  const std::string& message) override {
    AddError(line, column, message);
  }

 private:
  std::string file_;
  std::vector<StrategyFileError>* errors_;
};

// Reports errors with their place in the file.
class Reporter {
 public:
  Reporter(const ParsedStrategyFile& parsed, std::vector<StrategyFileError>* errors)
      : parsed_(parsed), errors_(errors) {}

  // `tree` holds `field` (may be null: no place known).
  void At(const TextFormat::ParseInfoTree* tree, const FieldDescriptor* field, int index,
          std::string path, std::string reason) {
    StrategyFileError error{parsed_.file, 0, 0, std::move(path), std::move(reason)};
    if (tree != nullptr && field != nullptr) {
      const google::protobuf::TextFormat::ParseLocation location =
          tree->GetLocation(field, field->is_repeated() ? std::max(index, 0) : -1);
      if (location.line >= 0) {
        error.line = location.line + 1;
        error.column = location.column + 1;
      }
    }
    errors_->push_back(std::move(error));
  }
  // A top-level field of the spec.
  void Top(const char* field_name, std::string reason, int index = -1) {
    const FieldDescriptor* field = pb::StrategySpec::descriptor()->FindFieldByName(field_name);
    At(&parsed_.locations, field, index, field_name, std::move(reason));
  }
  size_t count() const { return errors_->size(); }

 private:
  const ParsedStrategyFile& parsed_;
  std::vector<StrategyFileError>* errors_;
};

// Applies the set fields of one container message (StrategyParams,
// ChainParams, or the spec itself for its `formation`) to the config
// members, checking ranges.
class Applier {
 public:
  // `container_field`: the spec's field holding the container ("params",
  // "chain"), or null when the container is the spec itself; `only_group`:
  // visit just this group.
  Applier(const Message& container, const FieldDescriptor* container_field,
          const TextFormat::ParseInfoTree* root, std::string prefix, const char* only_group,
          std::set<std::string>* seen, Reporter* report)
      : container_(container),
        tree_(container_field == nullptr ? root
              : root == nullptr          ? nullptr
                                         : root->GetTreeForNested(container_field, -1)),
        prefix_(std::move(prefix)),
        only_group_(only_group),
        seen_(seen),
        report_(report) {}

  void operator()(const char* group, const char* field, double& value) {
    Ref ref;
    if (!Locate(group, field, &ref)) return;
    const double v = ref.reflection->GetDouble(*ref.group, ref.field);
    if (!std::isfinite(v)) return Error(ref, "must be a finite number");
    const std::string name = field;
    if ((absl::EndsWith(name, "_share") || absl::StrContains(name, "probability")) &&
        (v < 0.0 || v > 1.0)) {
      return Error(ref, absl::StrCat("is ", v, "; must be in [0, 1]"));
    }
    if (name == "chain_budget_ms" && (v <= 0.0 || v > 100.0)) {
      return Error(ref, absl::StrCat("is ", v, "; must be in (0, 100] ms"));
    }
    value = v;
  }
  void operator()(const char* group, const char* field, int& value) {
    Ref ref;
    if (!Locate(group, field, &ref)) return;
    const int v = ref.reflection->GetInt32(*ref.group, ref.field);
    const std::string name = field;
    if (name == "max_kicks" && (v < 1 || v > 3)) {
      return Error(ref, absl::StrCat("is ", v, "; must be 1, 2 or 3"));
    }
    if (name == "max_nodes" && v < 1) return Error(ref, absl::StrCat("is ", v, "; must be >= 1"));
    if (!absl::StrContains(name, "margin") && v < 0) {
      return Error(ref, absl::StrCat("is ", v, "; must be >= 0"));
    }
    value = v;
  }
  void operator()(const char* group, const char* field, bool& value) {
    Ref ref;
    if (!Locate(group, field, &ref)) return;
    value = ref.reflection->GetBool(*ref.group, ref.field);
  }
  template <size_t N>
  void operator()(const char* group, const char* field, std::array<int, N>& value) {
    Ref ref;
    if (!Locate(group, field, &ref)) return;
    const int n = ref.reflection->FieldSize(*ref.group, ref.field);
    if (n != static_cast<int>(N)) {
      return Error(ref, absl::StrCat("has ", n, " values; must have exactly ", N));
    }
    std::array<int, N> out{};
    for (int i = 0; i < n; ++i) {
      out[i] = ref.reflection->GetRepeatedInt32(*ref.group, ref.field, i);
      if (std::string(field) == "free_unums" && (out[i] < 1 || out[i] > 11)) {
        return Error(ref, absl::StrCat("value ", out[i], " is not a uniform number 1..11"));
      }
    }
    value = out;
  }
  template <size_t N>
  void operator()(const char* group, const char* field, std::array<double, N>& value) {
    Ref ref;
    if (!Locate(group, field, &ref)) return;
    const int n = ref.reflection->FieldSize(*ref.group, ref.field);
    if (n != static_cast<int>(N)) {
      return Error(ref, absl::StrCat("has ", n, " values; must have exactly ", N));
    }
    std::array<double, N> out{};
    for (int i = 0; i < n; ++i) {
      out[i] = ref.reflection->GetRepeatedDouble(*ref.group, ref.field, i);
      if (!std::isfinite(out[i])) return Error(ref, "values must be finite numbers");
    }
    value = out;
  }

 private:
  struct Ref {
    const Message* group = nullptr;
    const Reflection* reflection = nullptr;
    const FieldDescriptor* field = nullptr;
    const TextFormat::ParseInfoTree* tree = nullptr;
    std::string path;
  };

  bool Locate(const char* group, const char* field, Ref* ref) {
    if (only_group_ != nullptr && std::string(group) != only_group_) return false;
    const FieldDescriptor* group_field = container_.GetDescriptor()->FindFieldByName(group);
    const Reflection* reflection = container_.GetReflection();
    if (group_field == nullptr || !reflection->HasField(container_, group_field)) return false;
    ref->group = &reflection->GetMessage(container_, group_field);
    ref->reflection = ref->group->GetReflection();
    ref->field = ref->group->GetDescriptor()->FindFieldByName(field);
    if (ref->field == nullptr) return false;  // UnboundProtoFields' test catches drift
    const bool set = ref->field->is_repeated()
                         ? ref->reflection->FieldSize(*ref->group, ref->field) > 0
                         : ref->reflection->HasField(*ref->group, ref->field);
    if (!set) return false;
    ref->tree = tree_ == nullptr ? nullptr : tree_->GetTreeForNested(group_field, -1);
    ref->path = absl::StrCat(prefix_, prefix_.empty() ? "" : ".", group, ".", field);
    // The same parameter written in two places (formation, budgets).
    const std::string key = absl::StrCat(group, ".", field);
    if (seen_ != nullptr && !seen_->insert(key).second) {
      Error(*ref, "is set twice (also in another part of the file)");
      return false;
    }
    return true;
  }
  void Error(const Ref& ref, std::string reason) {
    report_->At(ref.tree, ref.field, 0, ref.path, std::move(reason));
  }

  const Message& container_;
  const TextFormat::ParseInfoTree* tree_;
  std::string prefix_;
  const char* only_group_;
  std::set<std::string>* seen_;
  Reporter* report_;
};

// Writes every bound member into the container message.
class Exporter {
 public:
  explicit Exporter(Message* container) : container_(container) {}
  void operator()(const char* group, const char* field, double& value) {
    Message* m = Group(group);
    m->GetReflection()->SetDouble(m, Field(*m, field), value);
  }
  void operator()(const char* group, const char* field, int& value) {
    Message* m = Group(group);
    m->GetReflection()->SetInt32(m, Field(*m, field), value);
  }
  void operator()(const char* group, const char* field, bool& value) {
    Message* m = Group(group);
    m->GetReflection()->SetBool(m, Field(*m, field), value);
  }
  template <size_t N>
  void operator()(const char* group, const char* field, std::array<int, N>& value) {
    Message* m = Group(group);
    for (const int v : value) m->GetReflection()->AddInt32(m, Field(*m, field), v);
  }
  template <size_t N>
  void operator()(const char* group, const char* field, std::array<double, N>& value) {
    Message* m = Group(group);
    for (const double v : value) m->GetReflection()->AddDouble(m, Field(*m, field), v);
  }

 private:
  Message* Group(const char* group) {
    return container_->GetReflection()->MutableMessage(
        container_, container_->GetDescriptor()->FindFieldByName(group));
  }
  static const FieldDescriptor* Field(const Message& m, const char* field) {
    return m.GetDescriptor()->FindFieldByName(field);
  }
  Message* container_;
};

// Collects "prefix.group.field" names.
struct Namer {
  std::string prefix;
  std::vector<std::string>* out;
  template <typename T>
  void operator()(const char* group, const char* field, T& /*member*/) {
    out->push_back(absl::StrCat(prefix, ".", group, ".", field));
  }
};

bool ValidName(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

const char* OpponentModeName(chain::SimpleOpponentPredictor::Mode mode) {
  return mode == chain::SimpleOpponentPredictor::Mode::kStay ? "stay" : "toward_ball";
}

}  // namespace

std::string StrategyFileError::ToString() const {
  std::string out = file;
  if (line > 0) absl::StrAppend(&out, ":", line, ":", column);
  absl::StrAppend(&out, ": ");
  if (!field.empty()) absl::StrAppend(&out, field, ": ");
  absl::StrAppend(&out, reason);
  return out;
}

bool ParseStrategyText(const std::string& file, const std::string& text, ParsedStrategyFile* out,
                       std::vector<StrategyFileError>* errors) {
  out->file = file;
  out->text = text;
  out->spec.Clear();
  const size_t before = errors->size();
  Collector collector(file, errors);
  TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  parser.WriteLocationsTo(&out->locations);
  const bool ok = parser.ParseFromString(text, &out->spec);
  if (!ok && errors->size() == before) errors->push_back({file, 0, 0, "", "does not parse"});
  return ok && errors->size() == before;
}

std::shared_ptr<const StrategyDefinition> DefinitionFromSpec(
    const ParsedStrategyFile& parsed, const std::string& model_dir,
    std::vector<StrategyFileError>* errors) {
  const pb::StrategySpec& spec = parsed.spec;
  Reporter report(parsed, errors);
  const size_t before = report.count();

  if (!ValidName(spec.name())) {
    report.Top("name", spec.name().empty()
                           ? "is required"
                           : absl::StrCat("'", spec.name(),
                                          "' may contain only letters, digits, '_', '-', '.'"));
  }
  const std::string base_name = spec.base().empty() ? "rules" : spec.base();
  std::shared_ptr<const StrategyDefinition> base = CompiledInDefinition(base_name);
  if (base == nullptr) {
    report.Top(
        "base",
        absl::StrCat("unknown base '", spec.base(),
                     "'; known: rules, chain, rules_classic, rules_goal_side_marks, baseline"));
    return nullptr;
  }
  auto definition = std::make_shared<StrategyDefinition>(*base);
  definition->name = spec.name();
  definition->description = spec.description();
  definition->source = parsed.file;
  definition->spec_text = parsed.text;
  definition->model_files.clear();
  if (!spec.planner().empty()) definition->planner = spec.planner();
  const std::string& planner = definition->planner;
  if (planner != kPlannerRules && planner != kPlannerChain && planner != kPlannerBaseline) {
    report.Top("planner",
               absl::StrCat("unknown planner '", planner, "'; known: rules, chain, baseline"));
  }
  const bool chain_planner = planner == kPlannerChain;
  if (planner == kPlannerBaseline &&
      (spec.has_params() || spec.has_chain() || spec.has_budgets() || spec.has_formation())) {
    report.Top("planner",
               "the baseline planner takes no parameters (params, chain, budgets, "
               "formation)");
  }
  if (!chain_planner) {
    if (spec.has_chain()) report.Top("chain", "chain parameters need planner \"chain\"");
    if (spec.generators_size() > 0) {
      report.Top("generators", "generators need planner \"chain\"");
    }
    if (spec.budgets().has_max_nodes() || spec.budgets().has_max_depth()) {
      report.Top("budgets", "max_nodes / max_depth need planner \"chain\"");
    }
  }
  if (!spec.evaluator().empty() && spec.evaluator() != "default") {
    report.Top("evaluator",
               absl::StrCat("unknown evaluator '", spec.evaluator(), "'; known: default"));
  }

  // StrategyConfig: params, then the spec's formation.
  StrategyConfig& config = definition->config;
  std::set<std::string> seen_params;
  const FieldDescriptor* params_field = pb::StrategySpec::descriptor()->FindFieldByName("params");
  Applier params(spec.params(), params_field, &parsed.locations, "params", nullptr, &seen_params,
                 &report);
  ForEachStrategyField(config, params);
  Applier formation(spec, nullptr, &parsed.locations, "", "formation", &seen_params, &report);
  ForEachStrategyField(config, formation);

  // chain::ChainConfig.
  chain::ChainConfig chain_config = config.chain ? *config.chain : chain::ChainConfig{};
  std::set<std::string> seen_chain;
  const FieldDescriptor* chain_field = pb::StrategySpec::descriptor()->FindFieldByName("chain");
  Applier chain_params(spec.chain(), chain_field, &parsed.locations, "chain", nullptr, &seen_chain,
                       &report);
  ForEachChainField(chain_config, chain_params);
  if (spec.chain().opponents().has_mode()) {
    const std::string& mode = spec.chain().opponents().mode();
    if (mode == "stay") {
      chain_config.opponents.mode = chain::SimpleOpponentPredictor::Mode::kStay;
    } else if (mode == "toward_ball") {
      chain_config.opponents.mode = chain::SimpleOpponentPredictor::Mode::kTowardBall;
    } else {
      report.Top("chain", absl::StrCat("chain.opponents.mode '", mode,
                                       "' is unknown; known: stay, toward_ball"));
    }
  }

  // Budgets (each value in one place only).
  const pb::Budgets& budgets = spec.budgets();
  if (budgets.has_search_ms()) {
    if (spec.params().team().has_chain_budget_ms()) {
      report.Top("budgets", "search_ms is set twice (also params.team.chain_budget_ms)");
    } else if (!(budgets.search_ms() > 0.0 && budgets.search_ms() <= 100.0)) {
      report.Top("budgets",
                 absl::StrCat("search_ms is ", budgets.search_ms(), "; must be in (0, 100] ms"));
    } else {
      config.chain_budget_ms = budgets.search_ms();
    }
  }
  if (budgets.has_max_nodes()) {
    if (spec.chain().search().has_max_nodes()) {
      report.Top("budgets", "max_nodes is set twice (also chain.search.max_nodes)");
    } else if (budgets.max_nodes() < 1) {
      report.Top("budgets", absl::StrCat("max_nodes is ", budgets.max_nodes(), "; must be >= 1"));
    } else {
      chain_config.search.limits.max_nodes = budgets.max_nodes();
    }
  }
  if (budgets.has_max_depth()) {
    if (spec.chain().search().has_max_depth()) {
      report.Top("budgets", "max_depth is set twice (also chain.search.max_depth)");
    } else if (budgets.max_depth() < 1 || budgets.max_depth() > 10) {
      report.Top("budgets", absl::StrCat("max_depth is ", budgets.max_depth(), "; must be 1..10"));
    } else {
      chain_config.search.limits.max_depth = budgets.max_depth();
    }
  }
  if (chain_config.search.limits.max_depth > 10) {
    report.Top("chain", absl::StrCat("chain.search.max_depth is ",
                                     chain_config.search.limits.max_depth, "; must be 1..10"));
  }

  // Generators: the listed ones stay, the others are switched off.
  if (spec.generators_size() > 0) {
    std::set<std::string> on;
    for (int i = 0; i < spec.generators_size(); ++i) {
      const std::string& g = spec.generators(i);
      bool known = false;
      for (const char* k : kGenerators) known = known || g == k;
      if (!known) {
        report.Top(
            "generators",
            absl::StrCat("unknown generator '", g, "'; known: ",
                         absl::StrJoin(std::begin(kGenerators), std::end(kGenerators), ", ")),
            i);
      }
      on.insert(g);
    }
    if (on.count("shoot") == 0) chain_config.shoot.max_depth = 0;
    if (on.count("pass") == 0) chain_config.pass.max_depth = 0;
    if (on.count("cross") == 0) chain_config.cross.max_depth = 0;
    if (on.count("dribble") == 0) chain_config.dribble.max_depth = 0;
    if (on.count("clear") == 0) chain_config.clear.max_depth = 0;
    if (on.count("hold") == 0) chain_config.hold.max_depth = 0;
  }
  if (chain_planner) config.chain = std::make_shared<const chain::ChainConfig>(chain_config);

  // Model files must exist.
  for (int i = 0; i < spec.models_size(); ++i) {
    const pb::ModelFile& model = spec.models(i);
    if (model.path().empty()) {
      report.Top("models", "a model needs a path", i);
      continue;
    }
    std::filesystem::path path(model.path());
    if (path.is_relative() && !model_dir.empty()) path = std::filesystem::path(model_dir) / path;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      report.Top("models", absl::StrCat("model file ", path.string(), " does not exist"), i);
      continue;
    }
    definition->model_files.push_back(path.string());
  }

  if (report.count() != before) return nullptr;
  return definition;
}

pb::StrategySpec SpecFromDefinition(const StrategyDefinition& definition) {
  pb::StrategySpec spec;
  spec.set_name(definition.name);
  spec.set_description(definition.description);
  spec.set_planner(definition.planner);
  for (const std::string& path : definition.model_files) spec.add_models()->set_path(path);
  if (definition.planner == kPlannerBaseline) return spec;
  StrategyConfig config = definition.config;
  Exporter params(spec.mutable_params());
  ForEachStrategyField(config, params);
  if (definition.planner == kPlannerChain) {
    chain::ChainConfig chain_config = config.chain ? *config.chain : chain::ChainConfig{};
    Exporter chain_params(spec.mutable_chain());
    ForEachChainField(chain_config, chain_params);
    spec.mutable_chain()->mutable_opponents()->set_mode(
        OpponentModeName(chain_config.opponents.mode));
  }
  return spec;
}

std::string SpecText(const pb::StrategySpec& spec) {
  std::string text;
  TextFormat::Printer printer;
  printer.PrintToString(spec, &text);
  return text;
}

std::vector<std::string> BoundFieldPaths() {
  std::vector<std::string> paths;
  StrategyConfig config;
  chain::ChainConfig chain_config;
  Namer strategy_namer{"params", &paths};
  ForEachStrategyField(config, strategy_namer);
  Namer chain_namer{"chain", &paths};
  ForEachChainField(chain_config, chain_namer);
  return paths;
}

std::vector<std::string> UnboundProtoFields() {
  std::vector<std::string> bound = BoundFieldPaths();
  bound.push_back("chain.opponents.mode");  // the enum, written by hand
  const std::set<std::string> known(bound.begin(), bound.end());
  std::vector<std::string> unbound;
  const std::pair<const char*, const google::protobuf::Descriptor*> containers[] = {
      {"params", pb::StrategyParams::descriptor()}, {"chain", pb::ChainParams::descriptor()}};
  for (const auto& [prefix, container] : containers) {
    for (int g = 0; g < container->field_count(); ++g) {
      const FieldDescriptor* group = container->field(g);
      const google::protobuf::Descriptor* message = group->message_type();
      for (int f = 0; f < message->field_count(); ++f) {
        const std::string path =
            absl::StrCat(prefix, ".", group->name(), ".", message->field(f)->name());
        if (known.count(path) == 0) unbound.push_back(path);
      }
    }
  }
  return unbound;
}

}  // namespace ss2d
