// Reads the metadata entries of saved training state (a checkpoint's TensorFile: an optimiser's
// step, an agent's update count and noise, a replay buffer's size, a trainer's step total) the
// one strict way: the whole text must be the value, counts are whole numbers >= 0 within their
// type, numbers are finite JSON numbers, lists are JSON lists of numbers. Every refusal names the
// entry by its full key:
//   checkpoint entry 'agent.updates' must be a whole number in [0, 9223372036854775807], got '12x'
// A missing entry is TensorFile::meta's "missing metadata key '...'". Written entries are plain
// decimal (std::to_string) and JSON text (nlohmann's dump), which this reads back exactly.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/safetensors.h"

namespace sdnav::core {

class StateReader {
 public:
  // `prefix` is prepended to every key ("agent.", "replay."), as the writers prefix them.
  explicit StateReader(const TensorFile& file, std::string prefix = "") : file_(file), prefix_(std::move(prefix)) {}

  // The reader of the entries under prefix + `sub` ("agent." then "actor_adam.").
  StateReader under(const std::string& sub) const { return StateReader(file_, prefix_ + sub); }

  void read(const std::string& key, int64_t& value) const;
  void read(const std::string& key, int& value) const;
  void read(const std::string& key, double& value) const;
  void read(const std::string& key, std::vector<double>& value) const;
  // Any JSON document (a config), read by the strict JSON reader (core/base/json_file.h).
  nlohmann::json json(const std::string& key) const;
  const std::string& text(const std::string& key) const { return file_.meta(prefix_ + key); }
  const TensorRecord& tensor(const std::string& name) const { return file_.at(prefix_ + name); }

  template <class T>
  T get(const std::string& key) const {
    T value{};
    read(key, value);
    return value;
  }

 private:
  [[noreturn]] void refuse(const std::string& key, const std::string& rule) const;
  template <class Int>
  void read_count(const std::string& key, Int& value) const;

  const TensorFile& file_;
  std::string prefix_;
};

}  // namespace sdnav::core
