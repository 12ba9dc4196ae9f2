// ActionChainSearch: best-first search over chains of cooperative actions
// (agent2d's ActionChainGraph), anytime and budgeted.
//
// The root state is expanded with every generator; each child is
// predicted (PredictAfter + the OpponentPredictor), evaluated at once and
// pushed on a max-heap keyed by its value (ties: the earlier node first).
// The best-valued node popped next is expanded in turn while its chain is
// shorter than max_depth and not final. The search stops when the heap is
// empty, max_nodes children have been evaluated, or the deadline passed
// (the clock is read before each expansion and every clock_check_interval
// evaluations). It is anytime: the best chain found so far is returned,
// and there is always one -- a hold of the root's holder is evaluated
// first as the fallback (not counted against max_nodes). Given the same
// root and node budget (and a deadline that does not trigger) the result
// is identical.
//
// Holds scratch buffers reused across searches (no per-node allocation in
// steady state): one instance per session, not thread-safe, not copyable.
// The models, generators, evaluator, predictor and clock are borrowed and
// must outlive the search.
#ifndef SS2D_SERVICE_CHAIN_ACTION_CHAIN_SEARCH_H_
#define SS2D_SERVICE_CHAIN_ACTION_CHAIN_SEARCH_H_

#include <chrono>
#include <vector>

#include "service/chain/action_generator.h"
#include "service/chain/chain_models.h"
#include "service/chain/cooperative_action.h"
#include "service/chain/field_evaluator.h"
#include "service/chain/predict_state.h"
#include "service/chain/search_clock.h"

namespace ss2d::chain {

struct SearchLimits {
  // Longest chain (HB DEFAULT_MAX_CHAIN_LENGTH = 4).
  int max_depth = 4;
  // Children evaluated at most (HB DEFAULT_MAX_EVALUATE_LIMIT = 500).
  int max_nodes = 500;
  SearchClock::TimePoint deadline = SearchClock::TimePoint::max();
};

struct ChainResult {
  enum class Stop { kExhausted, kNodeBudget, kDeadline };
  // The best chain, first action first; never empty. The first action's
  // first_step is filled when the root was exact.
  std::vector<CooperativeAction> actions;
  // The predicted state at the end of the chain and its value.
  PredictState final_state;
  double value = 0.0;
  int nodes_evaluated = 0;  // children evaluated (the budgeted count)
  int nodes_expanded = 0;   // states the generators were run on
  int depth_reached = 0;    // longest chain evaluated
  std::chrono::nanoseconds elapsed{0};
  Stop stop = Stop::kExhausted;
};

class ActionChainSearch {
 public:
  struct Options {
    SearchLimits limits;
    // Evaluations between clock reads (Stockfish-style: a hard deadline
    // checked every few nodes; a node costs ~1-20 us here).
    int clock_check_interval = 8;
  };

  // `clock` may be null: a SteadySearchClock owned by the search is used.
  ActionChainSearch(const ChainModels& models, std::vector<const ActionGenerator*> generators,
                    const FieldEvaluator& evaluator, const OpponentPredictor& predictor,
                    const Options& options, const SearchClock* clock = nullptr);
  ActionChainSearch(const ActionChainSearch&) = delete;
  ActionChainSearch& operator=(const ActionChainSearch&) = delete;

  // Searches with options().limits but the given deadline.
  ChainResult Search(const PredictState& root, SearchClock::TimePoint deadline);
  ChainResult Search(const PredictState& root, const SearchLimits& limits);

  void set_evaluator(const FieldEvaluator& evaluator) { evaluator_ = &evaluator; }
  void set_predictor(const OpponentPredictor& predictor) { predictor_ = &predictor; }
  const Options& options() const { return options_; }

 private:
  struct Node {
    PredictState state;
    CooperativeAction action;
    int parent = -1;
    int depth = 0;
    double value = 0.0;
    double safety = 1.0;
  };
  struct HeapItem {
    double value;
    int index;
  };

  // Predicts and evaluates `action` from node `parent` into a new node;
  // returns its index.
  int AddChild(int parent, const CooperativeAction& action);

  const ChainModels& models_;
  std::vector<const ActionGenerator*> generators_;
  const FieldEvaluator* evaluator_;
  const OpponentPredictor* predictor_;
  Options options_;
  SteadySearchClock steady_clock_;
  const SearchClock* clock_;

  // Scratch, reused across searches.
  std::vector<Node> nodes_;
  std::vector<HeapItem> heap_;
  std::vector<CooperativeAction> candidates_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_ACTION_CHAIN_SEARCH_H_
