#include "nets/memory/actor_memory.h"

#include <algorithm>
#include <stdexcept>

#include "core/base/registry.h"
#include "nets/memory/local_map_memory.h"

namespace sdnav::nets {
namespace {

// The actor's output at the previous step, zeros at a mission's first.
class PreviousAction final : public Memory {
 public:
  void reset() override { previous_ = {}; }
  void append_to(std::vector<float>& row) const override { row.insert(row.end(), previous_.begin(), previous_.end()); }
  void remember(const envs::Observation&, const envs::Action& action) override { previous_ = action; }
  std::unique_ptr<Memory> clone() const override { return std::make_unique<PreviousAction>(*this); }

 private:
  envs::Action previous_{};
};

base::Registry<MemoryKind>& registry() { return base::program_registry(builtin_memory_kinds, "memory kind"); }

const MemoryKind& known_kind(std::string_view name) {
  const MemoryKind* kind = find_memory_kind(name);
  if (!kind)
    throw std::invalid_argument("unknown actor_memory '" + std::string(name) + "' (known: " + memory_kind_choices() + ")");
  return *kind;
}

}  // namespace

std::vector<MemoryKind> builtin_memory_kinds() {
  return {{"none", 0, {}},
          {"previous_action", envs::kActionSize,
           [](const envs::EnvConfig&) { return std::make_unique<PreviousAction>(); }},
          local_map_kind(), wide_local_map_kind(), coarse_local_map_kind(), goal_local_map_kind()};
}

void register_memory_kind(MemoryKind kind) {
  if (kind.width <= 0 || !kind.make)
    throw std::invalid_argument("memory kind '" + kind.name + "' needs a width > 0 and a factory");
  registry().add(std::move(kind));
}

const MemoryKind* find_memory_kind(std::string_view name) { return registry().find(name); }

std::string memory_kind_choices() { return registry().choices(); }

int memory_width(std::string_view memory) { return known_kind(memory).width; }

int actor_input_width(std::string_view memory) { return envs::kObservationSize + memory_width(memory); }

FlightMemory::FlightMemory(std::string_view kind, const envs::EnvConfig& world, int state_width)
    : kind_(known_kind(kind)), memory_(kind_.make ? kind_.make(world) : nullptr) {
  if (state_width < 0) throw std::invalid_argument("a recurrent state needs a width >= 0, got " + std::to_string(state_width));
  state_.assign(static_cast<size_t>(state_width), 0.0f);
}

FlightMemory::FlightMemory(const FlightMemory& other)
    : kind_(other.kind_), memory_(other.memory_ ? other.memory_->clone() : nullptr), state_(other.state_) {}

FlightMemory& FlightMemory::operator=(const FlightMemory& other) {
  if (this != &other) *this = FlightMemory(other);
  return *this;
}

void FlightMemory::reset() {
  if (memory_) memory_->reset();
  std::fill(state_.begin(), state_.end(), 0.0f);
}

std::vector<float> FlightMemory::input_row(const envs::Observation& seen) const {
  std::vector<float> row(seen.begin(), seen.end());
  if (memory_) memory_->append_to(row);
  row.insert(row.end(), state_.begin(), state_.end());
  return row;
}

void FlightMemory::remember(const envs::Observation& observation, const envs::Action& action,
                            std::span<const float> state) {
  if (memory_) memory_->remember(observation, action);
  if (state_.empty()) return;
  if (state.size() != state_.size())
    throw std::invalid_argument("a recurrent state of " + std::to_string(state_.size()) + " values, got " +
                                std::to_string(state.size()));
  std::copy(state.begin(), state.end(), state_.begin());
}

}  // namespace sdnav::nets
