// What the tests that compare core/ with PyTorch's numbers share: a reference file written once by
// a script of tests/data/ (make_*_reference.py, torch from Debian), and its lists read as matrices.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/tensor.h"

namespace sdnav::core::testing {

// A list of rows, or one flat list as a single row (a torch vector: a bias, a LayerNorm gain).
inline Matrix matrix_from_json(const nlohmann::json& j) {
  const nlohmann::json rows = j.at(0).is_array() ? j : nlohmann::json::array({j});
  Matrix m(static_cast<Index>(rows.size()), static_cast<Index>(rows.at(0).size()));
  for (Index i = 0; i < m.rows(); ++i)
    for (Index k = 0; k < m.cols(); ++k) m(i, k) = rows.at(i).at(k).get<float>();
  return m;
}

// tests/data/<name>, parsed; a missing file fails the test that asked for it.
inline nlohmann::json load_torch_reference(const std::string& name) {
  std::ifstream in(std::string(SDNAV_TEST_DATA_DIR) + "/" + name);
  EXPECT_TRUE(in.good()) << "missing tests/data/" << name;
  return nlohmann::json::parse(in);
}

}  // namespace sdnav::core::testing
