// core::GruCell against torch.nn.GRUCell's numbers over three steps (tests/data/gru_reference.json,
// written by tests/data/make_gru_reference.py), and its gradients against central differences.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/gru.h"
#include "gradcheck.h"
#include "torch_reference.h"

namespace sdnav::core {
namespace {

using testing::matrix_from_json;

void expect_close(const Matrix& got, const Matrix& want, float tolerance, const std::string& what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  for (Index i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got.data()[i], want.data()[i], tolerance * std::max(1.0f, std::abs(want.data()[i])))
        << what << " element " << i;
}

Tensor& parameter(GruCell& cell, const std::string& name) {
  for (auto& [n, t] : cell.named_parameters())
    if (n == name) return t;
  throw std::logic_error("no parameter " + name);
}

const char* const kParameters[] = {"weight_ih", "weight_hh", "bias_ih", "bias_hh"};

TEST(GruCell, StatesAndGradientsOverThreeStepsEqualTorch) {
  const nlohmann::json ref = testing::load_torch_reference("gru_reference.json");
  const Matrix h0 = matrix_from_json(ref.at("h0"));
  auto cell = GruCell::zeros(matrix_from_json(ref.at("x").at(0)).cols(), h0.cols());
  for (const char* name : kParameters) parameter(*cell, name).mutable_value() = matrix_from_json(ref.at(name));

  Tensor h(h0, true);
  const Tensor first = h;
  std::vector<Tensor> xs;
  Tensor loss;
  for (size_t t = 0; t < ref.at("x").size(); ++t) {
    xs.emplace_back(matrix_from_json(ref.at("x").at(t)), true);
    h = cell->forward(xs.back(), h);
    expect_close(h.value(), matrix_from_json(ref.at("h").at(t)), 1e-5f, "h" + std::to_string(t + 1));
    const Tensor term = sum(h * Tensor(matrix_from_json(ref.at("w_out").at(t))));
    loss = loss.defined() ? loss + term : term;
  }
  loss.backward();
  for (size_t t = 0; t < xs.size(); ++t)
    expect_close(xs[t].grad(), matrix_from_json(ref.at("grad_x").at(t)), 1e-5f, "grad x" + std::to_string(t));
  expect_close(first.grad(), matrix_from_json(ref.at("grad_h0")), 1e-5f, "grad h0");
  for (const char* name : kParameters)
    expect_close(parameter(*cell, name).grad(), matrix_from_json(ref.at(std::string("grad_") + name)), 1e-5f,
                 std::string("grad ") + name);
}

TEST(GruCell, InputAndStateGradientsMatchFiniteDifferences) {
  base::Rng rng(5);
  auto cell = std::make_shared<GruCell>(4, 3, rng);
  testing::expect_gradients_match(
      [cell](const std::vector<Tensor>& in) { return cell->forward(in[0], cell->forward(in[0], in[1])); },
      {testing::random_matrix(2, 4, rng, -2.0, 2.0), testing::random_matrix(2, 3, rng)});
}

// Every parameter's gradient through two steps (the second reads the first's state) against
// central differences of the same weighted sum.
TEST(GruCell, ParameterGradientsMatchFiniteDifferences) {
  base::Rng rng(6);
  GruCell cell(3, 2, rng);
  const Matrix x1 = testing::random_matrix(2, 3, rng), x2 = testing::random_matrix(2, 3, rng);
  const Matrix h0 = testing::random_matrix(2, 2, rng), w = testing::random_matrix(2, 2, rng, 0.5, 1.5);
  const auto loss = [&] { return sum(cell.forward(Tensor(x2), cell.forward(Tensor(x1), Tensor(h0))) * Tensor(w)); };
  loss().backward();
  for (const char* name : kParameters) {
    Tensor& p = parameter(cell, name);
    const Matrix analytic = p.grad();
    for (Index i = 0; i < p.value().size(); ++i) {
      const float kept = p.value().data()[i], step = 1e-2f;
      NoGradGuard no_grad;
      p.mutable_value().data()[i] = kept + step;
      const double up = loss().item();
      p.mutable_value().data()[i] = kept - step;
      const double down = loss().item();
      p.mutable_value().data()[i] = kept;
      EXPECT_NEAR(analytic.data()[i], (up - down) / (2.0 * step), 2e-3) << name << " element " << i;
    }
  }
}

TEST(GruCell, DrawsTorchsBoundAndRefusesWrongShapes) {
  base::Rng rng(7);
  GruCell cell(6, 4, rng);
  ASSERT_EQ(cell.named_parameters().size(), 4u);
  EXPECT_EQ(cell.file_shape("weight_ih"), (std::vector<int64_t>{12, 6}));
  EXPECT_EQ(cell.file_shape("weight_hh"), (std::vector<int64_t>{12, 4}));
  EXPECT_EQ(cell.file_shape("bias_hh"), (std::vector<int64_t>{12}));
  for (const auto& [name, t] : cell.named_parameters())
    EXPECT_LE(t.value().cwiseAbs().maxCoeff(), 0.5f) << name;  // 1 / sqrt(4)
  EXPECT_GT(cell.named_parameters()[0].second.value().cwiseAbs().maxCoeff(), 0.3f);
  EXPECT_THROW(cell.forward(Tensor(Matrix::Zero(2, 5)), Tensor(Matrix::Zero(2, 4))), std::invalid_argument);
  EXPECT_THROW(cell.forward(Tensor(Matrix::Zero(2, 6)), Tensor(Matrix::Zero(3, 4))), std::invalid_argument);
  EXPECT_THROW(GruCell::zeros(0, 4), std::invalid_argument);
}

}  // namespace
}  // namespace sdnav::core
