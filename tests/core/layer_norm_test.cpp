// core::LayerNorm against torch.nn.LayerNorm's numbers (tests/data/layer_norm_reference.json, written
// by tests/data/make_layer_norm_reference.py) and its input gradient against central differences.
#include <gtest/gtest.h>

#include <string>

#include "core/layer_norm.h"
#include "core/safetensors.h"
#include "core/state_dict.h"
#include "gradcheck.h"
#include "torch_reference.h"

namespace sdnav::core {
namespace {

using testing::matrix_from_json;

nlohmann::json reference() { return testing::load_torch_reference("layer_norm_reference.json"); }

void expect_close(const Matrix& got, const Matrix& want, float tolerance, const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  for (Index i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got.data()[i], want.data()[i], tolerance * std::max(1.0f, std::abs(want.data()[i])))
        << what << " element " << i;
}

std::shared_ptr<LayerNorm> with_parameters(const nlohmann::json& ref) {
  auto norm = std::make_shared<LayerNorm>(static_cast<Index>(ref.at("weight").size()), ref.at("eps").get<float>());
  auto params = norm->named_parameters();
  params[0].second.mutable_value() = matrix_from_json(ref.at("weight"));
  params[1].second.mutable_value() = matrix_from_json(ref.at("bias"));
  return norm;
}

TEST(LayerNorm, OutputAndGradientsEqualTorch) {
  const nlohmann::json ref = reference();
  const auto norm = with_parameters(ref);
  Tensor x(matrix_from_json(ref.at("x")), true);
  const Tensor y = norm->forward(x);
  expect_close(y.value(), matrix_from_json(ref.at("y")), 1e-5f, "y");
  sum(y * Tensor(matrix_from_json(ref.at("w_out")))).backward();
  // The third row is 1 +- 0.01: centring it in float leaves two digits fewer, and torch's fused
  // kernel sums in another order, so its input gradients (~7) agree to 2e-4, the others to 1e-5.
  expect_close(x.grad(), matrix_from_json(ref.at("grad_x")), 5e-4f, "grad x");
  const auto params = norm->named_parameters();
  expect_close(params[0].second.grad(), matrix_from_json(ref.at("grad_weight")), 1e-5f, "grad weight");
  expect_close(params[1].second.grad(), matrix_from_json(ref.at("grad_bias")), 1e-5f, "grad bias");
}

TEST(LayerNorm, InputGradientMatchesFiniteDifferences) {
  base::Rng rng(3);
  auto norm = std::make_shared<LayerNorm>(5);
  norm->named_parameters()[0].second.mutable_value() = testing::random_matrix(1, 5, rng, 0.5, 1.5);
  testing::expect_gradients_match([norm](const std::vector<Tensor>& in) { return norm->forward(in[0]); },
                                  {testing::random_matrix(3, 5, rng, -2.0, 2.0)});
}

TEST(LayerNorm, NewOneIsTheIdentityNormalisationAndZerosIsZero) {
  LayerNorm norm(4);
  const Tensor y = norm.forward(Tensor(Matrix{{1, 2, 3, 4}}));
  EXPECT_NEAR(y.value().sum(), 0.0f, 1e-6f);
  EXPECT_NEAR(y.value().squaredNorm() / 4.0f, 1.0f, 1e-4f);
  EXPECT_EQ(LayerNorm::zeros(4)->forward(Tensor(Matrix{{1, 2, 3, 4}})).value(), Matrix::Zero(1, 4));
}

TEST(LayerNorm, StoredAsPyTorchVectorsAndRestored) {
  const auto norm = with_parameters(reference());
  TensorFile file;
  save_state_dict(*norm, file, "n.");
  ASSERT_EQ(file.tensors.size(), 2u);
  EXPECT_EQ(file.tensors[0].name, "n.weight");
  EXPECT_EQ(file.tensors[0].shape, std::vector<int64_t>{6});
  EXPECT_EQ(file.tensors[1].shape, std::vector<int64_t>{6});
  auto restored = LayerNorm::zeros(6);
  load_state_dict(*restored, file, "n.");
  EXPECT_EQ(restored->named_parameters()[0].second.value(), norm->named_parameters()[0].second.value());
  EXPECT_EQ(norm->clone()->named_parameters()[1].second.value(), norm->named_parameters()[1].second.value());
}

TEST(LayerNorm, RefusesAWrongWidthAndABadEps) {
  LayerNorm norm(4);
  EXPECT_THROW(norm.forward(Tensor(Matrix::Zero(2, 3))), std::invalid_argument);
  EXPECT_THROW(LayerNorm(0), std::invalid_argument);
  EXPECT_THROW(LayerNorm(3, 0.0f), std::invalid_argument);
}

}  // namespace
}  // namespace sdnav::core
