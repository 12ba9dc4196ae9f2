#include "service/chain/action_chain_search.h"

#include <algorithm>
#include <utility>

#include "service/chain/first_step.h"
#include "service/chain/hold_generator.h"

namespace ss2d::chain {
ActionChainSearch::ActionChainSearch(const ChainModels& models,
                                     std::vector<const ActionGenerator*> generators,
                                     const FieldEvaluator& evaluator,
                                     const OpponentPredictor& predictor, const Options& options,
                                     const SearchClock* clock)
    : models_(models),
      generators_(std::move(generators)),
      evaluator_(&evaluator),
      predictor_(&predictor),
      options_(options),
      clock_(clock != nullptr ? clock : &steady_clock_) {
  options_.clock_check_interval = std::max(1, options_.clock_check_interval);
}

ChainResult ActionChainSearch::Search(const PredictState& root, SearchClock::TimePoint deadline) {
  SearchLimits limits = options_.limits;
  limits.deadline = deadline;
  return Search(root, limits);
}

int ActionChainSearch::AddChild(int parent, const CooperativeAction& action) {
  nodes_.emplace_back();
  const int index = static_cast<int>(nodes_.size()) - 1;
  Node& child = nodes_.back();
  const Node& p = nodes_[static_cast<size_t>(parent)];
  PredictAfter(p.state, action, *predictor_, &child.state);
  child.action = action;
  child.parent = parent;
  child.depth = p.depth + 1;
  child.safety = p.safety * action.safety;
  ChainSummary summary;
  summary.length = child.depth;
  summary.safety = child.safety;
  summary.last = &child.action;
  child.value = evaluator_->Evaluate(child.state, summary);
  return index;
}

ChainResult ActionChainSearch::Search(const PredictState& root, const SearchLimits& limits) {
  const SearchClock::TimePoint start = clock_->Now();
  const int max_nodes = std::max(0, limits.max_nodes);
  ChainResult result;

  nodes_.clear();
  heap_.clear();
  // Root + fallback + every budgeted child: no reallocation mid-search.
  nodes_.reserve(static_cast<size_t>(max_nodes) + 2);
  nodes_.emplace_back();
  nodes_[0].state = root;

  // The fallback: hold (always valid, even at a budget of 0 nodes).
  int best = AddChild(0, MakeHoldAction(models_, root));

  // Max-heap order: the larger value on top, then the earlier node.
  auto less = [](const HeapItem& a, const HeapItem& b) {
    if (a.value != b.value) return a.value < b.value;
    return a.index > b.index;
  };
  heap_.push_back({0.0, 0});
  int evaluated = 0;
  int depth_reached = 1;
  bool stopped = false;
  const int interval = options_.clock_check_interval;

  while (!heap_.empty() && !stopped) {
    if (evaluated >= max_nodes) {
      result.stop = ChainResult::Stop::kNodeBudget;
      break;
    }
    if (clock_->Now() >= limits.deadline) {
      result.stop = ChainResult::Stop::kDeadline;
      break;
    }
    std::pop_heap(heap_.begin(), heap_.end(), less);
    const int index = heap_.back().index;
    heap_.pop_back();
    const Node& node = nodes_[static_cast<size_t>(index)];
    if (node.depth >= limits.max_depth || (index != 0 && node.action.final_action)) continue;

    candidates_.clear();
    for (const ActionGenerator* g : generators_) g->Generate(node.state, node.depth, &candidates_);
    ++result.nodes_expanded;

    for (const CooperativeAction& a : candidates_) {
      if (evaluated >= max_nodes) {
        result.stop = ChainResult::Stop::kNodeBudget;
        stopped = true;
        break;
      }
      if (evaluated > 0 && evaluated % interval == 0 && clock_->Now() >= limits.deadline) {
        result.stop = ChainResult::Stop::kDeadline;
        stopped = true;
        break;
      }
      const int child = AddChild(index, a);
      ++evaluated;
      const Node& c = nodes_[static_cast<size_t>(child)];
      depth_reached = std::max(depth_reached, c.depth);
      if (c.value > nodes_[static_cast<size_t>(best)].value) best = child;
      if (!c.action.final_action && c.depth < limits.max_depth) {
        heap_.push_back({c.value, child});
        std::push_heap(heap_.begin(), heap_.end(), less);
      }
    }
  }

  for (int i = best; i > 0; i = nodes_[static_cast<size_t>(i)].parent) {
    result.actions.push_back(nodes_[static_cast<size_t>(i)].action);
  }
  std::reverse(result.actions.begin(), result.actions.end());
  if (root.exact) PlanFirstStep(models_, root, &result.actions.front());
  const Node& b = nodes_[static_cast<size_t>(best)];
  result.final_state = b.state;
  result.value = b.value;
  result.nodes_evaluated = evaluated;
  result.depth_reached = depth_reached;
  result.elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(clock_->Now() - start);
  return result;
}

}  // namespace ss2d::chain
