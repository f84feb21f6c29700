#include "nets/agent/n_step_returns.h"

#include <stdexcept>
#include <string>

namespace sdnav::nets {

NStepReturns::NStepReturns(int n, double gamma) : n_(n), gamma_(gamma) {
  if (n < 1) throw std::invalid_argument("n-step returns need n >= 1, got " + std::to_string(n));
}

void NStepReturns::push_oldest(const std::vector<float>& seen_next, bool terminated, ReplayBuffer& replay) {
  double discounted = 0, discount = 1;
  for (double r : rewards_) {
    discounted += discount * r;
    discount *= gamma_;
  }
  const Pending& oldest = pending_.front();
  replay.push({oldest.seen.data(), oldest.action.data(), static_cast<float>(discounted), seen_next.data(), terminated,
               static_cast<int>(rewards_.size()), !pushed_});
  pushed_ = true;
  pending_.pop_front();
  rewards_.pop_front();
}

void NStepReturns::step(const std::vector<float>& seen, const envs::Action& action, double reward,
                        const std::vector<float>& seen_next, bool terminated, bool episode_over,
                        ReplayBuffer& replay) {
  pending_.push_back({seen, action});
  rewards_.push_back(reward);
  if (terminated || episode_over) {
    while (!pending_.empty()) push_oldest(seen_next, terminated, replay);
    return;
  }
  if (static_cast<int>(pending_.size()) == n_) push_oldest(seen_next, false, replay);
}

}  // namespace sdnav::nets
