// NoGradGuard: while one is alive on this thread, ops compute values only and record no graph
// (TD targets, target networks, evaluation). Nests; restores the previous mode on destruction.
#pragma once

namespace sdnav::core {

bool grad_mode_enabled();

class NoGradGuard {
 public:
  NoGradGuard();
  ~NoGradGuard();
  NoGradGuard(const NoGradGuard&) = delete;
  NoGradGuard& operator=(const NoGradGuard&) = delete;

 private:
  bool previous_;
};

}  // namespace sdnav::core
