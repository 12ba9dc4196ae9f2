// StrategySpec <-> StrategyDefinition: how a strategy file's message
// (proto/ss2d/brain/v1/strategy.proto) becomes a definition, and back.
//
// ParseStrategyText reads the protobuf text format with an ErrorCollector
// (syntax errors and unknown fields come back as FILE:LINE:COL: reason) and
// remembers where each field was written, so that DefinitionFromSpec can
// report semantic errors (unknown base or planner, a value out of range,
// a field set twice, a missing model file) with their place and field path
// too. Apply starts from the base's compiled-in definition and overrides
// only the fields the file sets (proto3 optional presence); the bindings
// between proto fields and C++ members are generated
// (scripts/gen_strategy_fields.py -> strategy_fields.inc).
//
// SpecFromDefinition writes every parameter of a definition into a spec (a
// complete file: `ss2d-admin dump NAME`); comparing two exported specs
// compares the two configs field by field. Stateless; thread-safe.
#ifndef SS2D_SERVICE_STRATEGY_STRATEGY_SPEC_H_
#define SS2D_SERVICE_STRATEGY_STRATEGY_SPEC_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "google/protobuf/text_format.h"
#include "service/strategy/strategy_definition.h"
#include "ss2d/brain/v1/strategy.pb.h"

namespace ss2d {

// One problem with a strategy file.
struct StrategyFileError {
  std::string file;
  // 1-based; 0 = not about one place.
  int line = 0;
  int column = 0;
  // The field path ("params.formation.max_line_gap"), when known.
  std::string field;
  std::string reason;

  // "FILE:LINE:COL: field: reason" (the parts that are known).
  std::string ToString() const;
};

// A parsed file: the message and where its fields were written.
struct ParsedStrategyFile {
  std::string file;
  std::string text;
  brain::v1::StrategySpec spec;
  google::protobuf::TextFormat::ParseInfoTree locations;
};

// Parses `text` (the contents of `file`). On failure returns false and
// appends the syntax errors (at least one) to `errors`.
bool ParseStrategyText(const std::string& file, const std::string& text, ParsedStrategyFile* out,
                       std::vector<StrategyFileError>* errors);

// The definition a parsed file describes, or nullptr with the reasons in
// `errors`. Relative model paths are resolved against `model_dir`.
std::shared_ptr<const StrategyDefinition> DefinitionFromSpec(
    const ParsedStrategyFile& parsed, const std::string& model_dir,
    std::vector<StrategyFileError>* errors);

// Every parameter of `definition` as a spec (name, description, planner,
// base = "", params and, for the chain planner, chain).
brain::v1::StrategySpec SpecFromDefinition(const StrategyDefinition& definition);
// The same in text format.
std::string SpecText(const brain::v1::StrategySpec& spec);

// Names of every bound field, "params.GROUP.FIELD" and "chain.GROUP.FIELD",
// and the proto fields no binding covers (the second is empty when the
// generated bindings are in step with strategy_params.proto).
std::vector<std::string> BoundFieldPaths();
std::vector<std::string> UnboundProtoFields();

}  // namespace ss2d

#endif  // SS2D_SERVICE_STRATEGY_STRATEGY_SPEC_H_
