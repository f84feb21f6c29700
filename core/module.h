// Module: the LibTorch-style container of parameters and sub-modules.
//
// A concrete module registers its parameters and children in its constructor and keeps the
// returned handles as members, and says how to make an empty one of its kind and shape
// (empty_like()); clone(), the deep copy, is that module with this one's values copied in.
// Deriving from Cloneable<Derived> (LibTorch's name) types clone() as Derived.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/tensor.h"

namespace sdnav::core {

class Module {
 public:
  Module() = default;
  virtual ~Module();
  // Copying a module would share its parameter handles; clone() is the deep copy.
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;

  // How a parameter is stored in a file: a matrix [rows, cols], or, for a one-row parameter such
  // as a bias or a LayerNorm gain, PyTorch's vector [cols] (core/state_dict.h).
  enum class FileShape { matrix, vector };
  // Adds a requires-grad leaf. Names are non-empty, contain no '.', and are unique among this
  // module's parameters and children; else std::invalid_argument. The reference stays valid.
  // A FileShape::vector parameter must have one row.
  Tensor& register_parameter(const std::string& name, Matrix init, FileShape shape = FileShape::matrix);
  // The stored shape of a parameter by its dotted name (named_parameters()), as registered.
  std::vector<int64_t> file_shape(const std::string& dotted_name) const;

  template <class M>
  std::shared_ptr<M> register_module(const std::string& name, std::shared_ptr<M> module) {
    add_child(name, module);
    return module;
  }

  // Own parameters in registration order, then each child's, recursively (torch's order).
  std::vector<Tensor> parameters() const;
  // Dotted names: "sub_obstacle.0.weight".
  std::vector<std::pair<std::string, Tensor>> named_parameters() const;
  const std::vector<std::pair<std::string, std::shared_ptr<Module>>>& named_children() const { return children_; }

  void zero_grad();  // sets every allocated parameter grad to zero (keeps the storage)
  // Freezes (false) or unfreezes every parameter, recursively; see Tensor::set_requires_grad.
  // For a freeze that ends with a scope, use FrozenParameters.
  void set_requires_grad(bool on);
  // A module of this one's kind and shape whose parameters are zero: what clone() and a loader fill.
  virtual std::shared_ptr<Module> empty_like() const = 0;
  // An independent deep copy: empty_like() with this module's values.
  std::shared_ptr<Module> clone() const;

 private:
  void add_child(const std::string& name, std::shared_ptr<Module> module);
  void check_new_name(const std::string& name) const;
  void collect(const std::string& prefix, std::vector<std::pair<std::string, Tensor>>& out) const;

  std::deque<std::pair<std::string, Tensor>> parameters_;  // deque: references survive push_back
  std::vector<std::string> vector_parameters_;             // the names registered FileShape::vector
  std::vector<std::pair<std::string, std::shared_ptr<Module>>> children_;
};

// clone() typed as the module's own class, as torch::nn::Cloneable<Derived> gives it: `Derived`
// derives from Cloneable<Derived> (or Cloneable<Derived, UnaryModule>) and defines empty_like().
template <class Derived, class Base = Module>
class Cloneable : public Base {
 public:
  std::shared_ptr<Derived> clone() const { return std::static_pointer_cast<Derived>(Module::clone()); }
};

// A module with one input and one output: the element type of Sequential.
class UnaryModule : public Module {
 public:
  virtual Tensor forward(const Tensor& x) = 0;
};

// Freezes every parameter of a module while it lives and gives each its previous setting back on
// destruction, also when the scope is left by an exception. The DDPG actor step backpropagates
// through a frozen critic: the gradient reaching the actor is the same (the input gradients do not
// read the weight gradients), and the critic's weight-gradient GEMMs, whose results the critic's
// next zero_grad() would discard, are skipped.
class FrozenParameters {
 public:
  explicit FrozenParameters(const Module& module);
  ~FrozenParameters();
  FrozenParameters(const FrozenParameters&) = delete;
  FrozenParameters& operator=(const FrozenParameters&) = delete;

 private:
  std::vector<std::pair<Tensor, bool>> previous_;  // each parameter and its requires_grad before
};

// target's parameters <- source's (a hard update). The two must have the same parameter names
// and shapes in the same order, else std::invalid_argument naming the first mismatch.
void copy_parameters(const Module& source, Module& target);

// Polyak averaging: target <- tau * source + (1 - tau) * target, parameter by parameter.
// Same checks as copy_parameters; tau must be in [0, 1].
void soft_update(const Module& source, Module& target, float tau);

}  // namespace sdnav::core
