#include "service/serving/team_state.h"

#include <algorithm>
#include <utility>

namespace ss2d::serving {

void TeamState::Join() {
  absl::MutexLock lock(&mu_);
  ++sessions_;
  ++sessions_joined_;
}

int TeamState::Leave() {
  absl::MutexLock lock(&mu_);
  sessions_ = std::max(0, sessions_ - 1);
  return sessions_;
}

int TeamState::sessions() const {
  absl::MutexLock lock(&mu_);
  return sessions_;
}

void TeamState::FinishLocked(const Slot& slot) {
  const size_t bucket = std::min<uint64_t>(slot.decisions, kDecisionBuckets - 1);
  ++cycles_by_decisions_[bucket];
}

std::shared_ptr<TeamState::Slot> TeamState::SlotLocked(const TeamCycle& cycle) {
  for (const std::shared_ptr<Slot>& slot : slots_) {
    if (slot->cycle == cycle) return slot;
  }
  auto slot = std::make_shared<Slot>();
  slot->cycle = cycle;
  slots_.push_back(slot);
  ++cycles_;
  while (slots_.size() > kKeptCycles) {
    FinishLocked(*slots_.front());
    slots_.pop_front();
  }
  return slot;
}

void TeamState::AwaitComputedLocked(Slot* slot) {
  mu_.Await(absl::Condition(
      +[](Slot* s) { return !s->computing; }, slot));
}

void TeamState::CountDecision(const TeamCycle& cycle) {
  absl::MutexLock lock(&mu_);
  ++SlotLocked(cycle)->decisions;
  ++decisions_;
}

TeamDecisions::MarkingPtr TeamState::Marking(const TeamCycle& cycle,
                                             absl::FunctionRef<TeamMarking()> compute) {
  std::shared_ptr<Slot> slot;
  {
    absl::MutexLock lock(&mu_);
    slot = SlotLocked(cycle);
    if (slot->computing) {
      AwaitComputedLocked(slot.get());
      ++marking_waited_;
    }
    if (slot->marking != nullptr) {
      ++marking_reused_;
      return slot->marking;
    }
    slot->computing = true;
  }
  // Outside the lock: the team's other sessions read and count meanwhile;
  // those for this cycle wait in AwaitComputedLocked.
  TeamMarking computed = compute();
  computed.cycle = cycle;
  auto marking = std::make_shared<const TeamMarking>(std::move(computed));
  absl::MutexLock lock(&mu_);
  slot->marking = marking;
  slot->computing = false;
  ++marking_computed_;
  return marking;
}

TeamDecisions::MarkingPtr TeamState::PublishMarking(TeamMarking marking) {
  absl::MutexLock lock(&mu_);
  std::shared_ptr<Slot> slot = SlotLocked(marking.cycle);
  if (slot->computing) AwaitComputedLocked(slot.get());
  if (slot->marking == nullptr) {
    slot->marking = std::make_shared<const TeamMarking>(std::move(marking));
    ++marking_published_;
  }
  return slot->marking;
}

TeamDecisions::MarkingPtr TeamState::FindMarking(const TeamCycle& cycle) const {
  absl::MutexLock lock(&mu_);
  for (const std::shared_ptr<Slot>& slot : slots_) {
    if (slot->cycle == cycle) return slot->computing ? nullptr : slot->marking;
  }
  return nullptr;
}

TeamState::Snapshot TeamState::Take() const {
  absl::MutexLock lock(&mu_);
  Snapshot s;
  s.key = key_;
  s.sessions = sessions_;
  s.sessions_joined = sessions_joined_;
  s.decisions = decisions_;
  s.cycles = cycles_;
  s.cycles_by_decisions = cycles_by_decisions_;
  s.marking_computed = marking_computed_;
  s.marking_reused = marking_reused_;
  s.marking_waited = marking_waited_;
  s.marking_published = marking_published_;
  return s;
}

}  // namespace ss2d::serving
