// GruCell: one step of a gated recurrent unit with torch.nn.GRUCell's equations, parameters and
// initialisation (Cho et al. 2014), the recurrent actor's memory (nets/agent/network.h):
//   r = σ(x W_ir^T + b_ir + h W_hr^T + b_hr)
//   z = σ(x W_iz^T + b_iz + h W_hz^T + b_hz)
//   n = tanh(x W_in^T + b_in + r ⊙ (h W_hn^T + b_hn))
//   h' = (1 - z) ⊙ n + z ⊙ h
// Parameters "weight_ih" [3H, in], "weight_hh" [3H, H], "bias_ih" and "bias_hh" [3H], the gates'
// rows stacked r, z, n as PyTorch stacks them, so a state dict moves between the two unchanged.
#pragma once

#include <memory>

#include "core/base/rng.h"
#include "core/module.h"

namespace sdnav::core {

class GruCell : public Cloneable<GruCell> {
 public:
  // Every parameter from U(-1/sqrt(H), 1/sqrt(H)) as torch.nn.GRUCell draws them, in registration
  // order (weight_ih, weight_hh, bias_ih, bias_hh), each row-major, as floats from rng.uniform(lo, hi).
  GruCell(Index in, Index hidden, base::Rng& rng);
  // The same shape with every parameter zero, for a loader or clone() to fill.
  static std::shared_ptr<GruCell> zeros(Index in, Index hidden);

  // x: batch x in, h: batch x hidden (the previous state) -> the next state, batch x hidden.
  // Written with the graph's own ops, so its gradient is theirs (one gradient path).
  Tensor forward(const Tensor& x, const Tensor& h) const;
  std::shared_ptr<Module> empty_like() const override { return zeros(in_features(), hidden_size()); }

  Index in_features() const { return weight_ih_.cols(); }
  Index hidden_size() const { return weight_hh_.cols(); }

 private:
  GruCell(Index in, Index hidden, base::Rng* rng);  // drawn from rng, or zeros without one
  Tensor weight_ih_, weight_hh_, bias_ih_, bias_hh_;
};

}  // namespace sdnav::core
