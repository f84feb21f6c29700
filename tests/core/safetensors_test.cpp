// The safetensors container: bit-exact round trips, and one hand-made bad file per reader rule.
#include "core/safetensors.h"

#include "core/base/files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <ctime>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

namespace sdnav::core {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A file from raw parts, so each test states exactly the bytes it feeds the reader.
std::string file_bytes(const std::string& header, const std::string& buffer = "") {
  std::string out;
  const uint64_t n = header.size();
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((n >> (8 * i)) & 0xff));
  return out + header + buffer;
}

std::string floats(std::initializer_list<float> values) {
  std::string out(values.size() * sizeof(float), '\0');
  std::memcpy(out.data(), std::data(values), out.size());
  return out;
}

// One F32 tensor "w" of shape [2] holding 8 bytes, plus whatever metadata JSON is given.
std::string one_tensor_header(const std::string& metadata = R"({"k":"v"})") {
  return R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"__metadata__":)" + metadata + "}";
}

void expect_rejected(const std::string& bytes, const std::string& message_part) {
  EXPECT_THAT([&] { parse_safetensors(bytes); }, ThrowsMessage<FormatError>(HasSubstr(message_part)));
}

TensorFile sample_file() {
  TensorFile f;
  f.metadata = {{"format", "test"}, {"unicode", "Δθ ω → ✓"}, {"json", R"({"a":[1,2]})"}};
  f.tensors.push_back({"layer.0.weight", {2, 3}, {1.5f, -0.0f, 3.4028235e38f, 1.17549435e-38f, 1e-45f, -7.25f}});
  f.tensors.push_back({"layer.0.bias", {3}, {0.1f, 0.2f, 0.3f}});
  f.tensors.push_back({"scalar", {}, {42.0f}});
  f.tensors.push_back({"empty", {0, 4}, {}});
  return f;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(Safetensors, RoundTripIsBitExact) {
  const TensorFile original = sample_file();
  const std::string bytes = serialize_safetensors(original);
  const TensorFile back = parse_safetensors(bytes);
  ASSERT_EQ(back.tensors.size(), original.tensors.size());
  for (size_t i = 0; i < original.tensors.size(); ++i) {
    EXPECT_EQ(back.tensors[i].name, original.tensors[i].name);
    EXPECT_EQ(back.tensors[i].shape, original.tensors[i].shape);
    EXPECT_TRUE(same_bits(back.tensors[i].data, original.tensors[i].data)) << original.tensors[i].name;
  }
  for (const auto& [key, value] : original.metadata) EXPECT_EQ(back.meta(key), value);
  EXPECT_TRUE(back.metadata.count(std::string(kChecksumKey)));
  // Serialising what was read reproduces the same bytes.
  EXPECT_EQ(serialize_safetensors(back), bytes);
}

TEST(Safetensors, HeaderIsPaddedSoTheBufferIsEightByteAligned) {
  const std::string bytes = serialize_safetensors(sample_file());
  uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  EXPECT_EQ((8 + n) % 8, 0u);
  EXPECT_EQ(bytes[8], '{');
}

TEST(Safetensors, AcceptsHeaderOrderDifferentFromOffsetOrder) {
  const std::string header =
      R"({"b":{"dtype":"F32","shape":[1],"data_offsets":[4,8]},"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},"__metadata__":{}})";
  const TensorFile f = parse_safetensors(file_bytes(header, floats({1.0f, 2.0f})));
  ASSERT_EQ(f.tensors.size(), 2u);
  EXPECT_EQ(f.at("a").data, std::vector<float>{1.0f});
  EXPECT_EQ(f.at("b").data, std::vector<float>{2.0f});
}

TEST(Safetensors, AcceptsFileWithoutChecksumFromAnotherWriter) {
  const TensorFile f = parse_safetensors(file_bytes(one_tensor_header() + "   ", floats({1, 2})));
  EXPECT_EQ(f.at("w").data, (std::vector<float>{1, 2}));
  EXPECT_EQ(f.meta("k"), "v");
}

TEST(Safetensors, LookupErrorsNameTheMissingThing) {
  const TensorFile f = sample_file();
  EXPECT_THAT([&] { f.at("nope"); }, ThrowsMessage<FormatError>(HasSubstr("missing tensor 'nope'")));
  EXPECT_THAT([&] { f.meta("nokey"); }, ThrowsMessage<FormatError>(HasSubstr("missing metadata key 'nokey'")));
}

TEST(Safetensors, ChecksumDetectsAFlippedDataBit) {
  std::string bytes = serialize_safetensors(sample_file());
  bytes[bytes.size() - 5] ^= 0x01;  // inside the scalar / bias floats, not the header
  expect_rejected(bytes, "checksum mismatch");
}

TEST(Safetensors, MalformedChecksumIsRejected) {
  expect_rejected(file_bytes(one_tensor_header(R"({"data_checksum":"crc32:1234"})"), floats({1, 2})),
                  "data_checksum must be");
}

TEST(Safetensors, ChecksumMatchesFnv1aReferenceValues) {
  // Published FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(SafetensorsRules, FileShorterThanEightBytes) {
  expect_rejected("", "file shorter than 8 bytes: 0 bytes");
  expect_rejected(std::string(7, '\0'), "file shorter than 8 bytes: 7 bytes");
}

TEST(SafetensorsRules, HeaderLengthOverLimit) {
  std::string bytes = file_bytes("{}");
  const uint64_t n = kMaxHeaderBytes + 1;
  std::memcpy(bytes.data(), &n, 8);
  expect_rejected(bytes, "header length 100000001 exceeds the 100 MB limit");
  const uint64_t huge = std::numeric_limits<uint64_t>::max();
  std::memcpy(bytes.data(), &huge, 8);
  expect_rejected(bytes, "exceeds the 100 MB limit");
}

TEST(SafetensorsRules, HeaderLengthPastEndOfFile) {
  std::string bytes = file_bytes(one_tensor_header(), floats({1, 2}));
  const uint64_t n = bytes.size();  // 8 more than what follows the length field
  std::memcpy(bytes.data(), &n, 8);
  expect_rejected(bytes, "runs past the end of the file");
}

TEST(SafetensorsRules, HeaderNotStartingWithBrace) {
  std::string spaced = " ";  // appended, not " " + header: GCC 12's false -Wrestrict
  spaced += one_tensor_header();
  expect_rejected(file_bytes(spaced, floats({1, 2})), "first byte is 0x20");
  expect_rejected(file_bytes("[1,2]"), "header is not JSON starting with '{'");
  expect_rejected(file_bytes(""), "header is empty");
}

TEST(SafetensorsRules, HeaderNotUtf8) {
  expect_rejected(file_bytes("{\"w\xff\":{}}"), "header is not valid UTF-8: bad byte at header offset 3");
  expect_rejected(file_bytes("{\"\xc0\xaf\":{}}"), "not valid UTF-8");      // overlong '/'
  expect_rejected(file_bytes("{\"\xed\xa0\x80\":{}}"), "not valid UTF-8");  // surrogate
}

TEST(SafetensorsRules, HeaderNotJson) {
  expect_rejected(file_bytes(R"({"w":)"), "header is not valid JSON");
  expect_rejected(file_bytes(one_tensor_header() + "x", floats({1, 2})), "header is not valid JSON");
}

TEST(SafetensorsRules, HeaderNestedTooDeep) {
  expect_rejected(file_bytes(R"({"__metadata__":{},"w":{"shape":[[1]]}})"), "nests deeper than 3 levels");
}

TEST(SafetensorsRules, UnknownDtype) {
  expect_rejected(file_bytes(R"({"w":{"dtype":"F33","shape":[2],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "unknown dtype 'F33' of tensor 'w'");
  expect_rejected(file_bytes(R"({"w":{"dtype":7,"shape":[2],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "dtype must be a string");
}

TEST(SafetensorsRules, KnownButUnsupportedDtype) {
  expect_rejected(file_bytes(R"({"w":{"dtype":"F16","shape":[4],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "unsupported dtype 'F16' of tensor 'w' (only F32 is read)");
}

TEST(SafetensorsRules, SpanNotNumelTimesDtypeSize) {
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[3],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "span mismatch: tensor 'w' spans 8 bytes but shape [3] of F32 needs 12");
}

TEST(SafetensorsRules, OffsetsUnsorted) {
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[8,0]},"__metadata__":{}})", floats({1, 2})),
                  "offsets unsorted: tensor 'w' has data_offsets [8, 0] with begin > end");
}

TEST(SafetensorsRules, OffsetsOverlapping) {
  const std::string header =
      R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"b":{"dtype":"F32","shape":[2],"data_offsets":[4,12]},"__metadata__":{}})";
  expect_rejected(file_bytes(header, floats({1, 2, 3})), "overlapping offsets: tensor 'b' begins at 4, inside tensor 'a'");
}

TEST(SafetensorsRules, OffsetsWithHole) {
  const std::string header =
      R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},"b":{"dtype":"F32","shape":[1],"data_offsets":[8,12]},"__metadata__":{}})";
  expect_rejected(file_bytes(header, floats({1, 2, 3})), "hole in buffer: bytes [4, 8) before tensor 'b'");
  const std::string late_start = R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[4,8]},"__metadata__":{}})";
  expect_rejected(file_bytes(late_start, floats({1, 2})), "hole in buffer: bytes [0, 4)");
}

TEST(SafetensorsRules, OffsetsNotCoveringTheBuffer) {
  expect_rejected(file_bytes(one_tensor_header(), floats({1, 2, 3})),
                  "offsets do not cover the buffer exactly: tensors end at byte 8 but the buffer holds 12 bytes");
  // A span past the end of the file is the same rule seen from the other side.
  expect_rejected(file_bytes(one_tensor_header(), floats({1})), "tensors end at byte 8 but the buffer holds 4 bytes");
}

TEST(SafetensorsRules, DuplicateTensorNames) {
  const std::string header =
      R"({"w":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},"w":{"dtype":"F32","shape":[1],"data_offsets":[4,8]},"__metadata__":{}})";
  expect_rejected(file_bytes(header, floats({1, 2})), "duplicate name 'w' in header");
}

TEST(SafetensorsRules, DuplicateMetadataKeysAndFields) {
  expect_rejected(file_bytes(one_tensor_header(R"({"k":"v","k":"u"})"), floats({1, 2})), "duplicate name 'k'");
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","dtype":"F32","shape":[2],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "duplicate name 'dtype'");
}

// A header of 80,000 one-float tensors is 5 MB of JSON, well inside the 100 MB limit; its parse
// took 72 s with nlohmann's parse callback (quadratic in the entries). It is read in well under a
// second of CPU time now (a generous ceiling: the read takes 0.3-0.4 s on a loaded 2-vCPU machine).
TEST(Safetensors, AFiveMegabyteHeaderOfEightyThousandTensorsIsReadInWellUnderASecond) {
  TensorFile f;
  for (int i = 0; i < 80000; ++i) f.tensors.push_back({"layer." + std::to_string(i) + ".weight", {1}, {float(i)}});
  const std::string bytes = serialize_safetensors(f);
  ASSERT_GT(bytes.size() - 8 - 4 * 80000, 5'000'000u);
  const std::clock_t start = std::clock();  // CPU time: what other work on the machine takes does not count
  const TensorFile back = parse_safetensors(bytes);
  const double seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
  ASSERT_EQ(back.tensors.size(), 80000u);
  EXPECT_EQ(back.tensors.back().data[0], 79999.0f);
  EXPECT_LT(seconds, 1.0);
}

TEST(SafetensorsRules, HeadersOfTooManyValuesAreRefused) {
  std::string shape = "[";
  for (int i = 0; i < 2'100'000; ++i) shape += i ? ",1" : "1";
  expect_rejected(file_bytes(R"({"__metadata__":{},"w":{"dtype":"F32","shape":)" + shape + R"(],"data_offsets":[0,4]}})"),
                  "header is not valid JSON: holds more than 2000000 values");
}

TEST(SafetensorsRules, MetadataMissing) {
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", floats({1, 2})),
                  "metadata missing");
}

TEST(SafetensorsRules, MetadataMalformed) {
  expect_rejected(file_bytes(one_tensor_header(R"(["k","v"])"), floats({1, 2})),
                  "metadata malformed: \"__metadata__\" must be an object, got array");
  expect_rejected(file_bytes(one_tensor_header(R"({"seed":7})"), floats({1, 2})),
                  "metadata malformed: value of 'seed' must be a string, got number");
}

TEST(SafetensorsRules, NonFiniteValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  expect_rejected(file_bytes(one_tensor_header(), floats({1, nan})), "non-finite value nan at element 1 of tensor 'w'");
  expect_rejected(file_bytes(one_tensor_header(), floats({-inf, 1})), "non-finite value -inf at element 0");
  SafetensorsOptions lenient;
  lenient.allow_non_finite = true;
  const TensorFile f = parse_safetensors(file_bytes(one_tensor_header(), floats({1, nan})), lenient);
  EXPECT_TRUE(std::isnan(f.at("w").data[1]));
}

TEST(SafetensorsRules, NegativeDimension) {
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[-2],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "tensor 'w': negative dimension -2");
}

TEST(SafetensorsRules, OverflowingShape) {
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "shape [4294967296, 4294967296] overflows");
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[18446744073709551615],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "dimension 18446744073709551615 overflows int64");
  // A zero anywhere makes the product 0, however large the other dimensions.
  const TensorFile f = parse_safetensors(
      file_bytes(R"({"w":{"dtype":"F32","shape":[0,9223372036854775807],"data_offsets":[0,0]},"__metadata__":{}})"));
  EXPECT_TRUE(f.at("w").data.empty());
}

TEST(SafetensorsRules, MalformedEntries) {
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[1.5],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "dimension must be an integer, got 1.5");
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0]},"__metadata__":{}})", floats({1, 2})),
                  "data_offsets must be [begin, end]");
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[2]},"__metadata__":{}})", floats({1, 2})),
                  "missing field 'data_offsets'");
  expect_rejected(file_bytes(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8],"x":1},"__metadata__":{}})", floats({1, 2})),
                  "unknown field 'x'");
  expect_rejected(file_bytes(R"({"w":[],"__metadata__":{}})"), "tensor 'w': entry must be an object");
  expect_rejected(file_bytes(R"({"":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"__metadata__":{}})", floats({1, 2})),
                  "empty tensor name");
}

TEST(SafetensorsWriter, RefusesWhatTheReaderWouldReject) {
  TensorFile f;
  f.tensors.push_back({"w", {2}, {1, 2}});
  f.tensors.push_back({"w", {1}, {3}});
  EXPECT_THAT([&] { serialize_safetensors(f); }, ThrowsMessage<FormatError>(HasSubstr("duplicate name 'w'")));
  f.tensors = {{"w", {2, 2}, {1, 2}}};
  EXPECT_THAT([&] { serialize_safetensors(f); }, ThrowsMessage<FormatError>(HasSubstr("holds 4 values but data has 2")));
  f.tensors = {{"w", {-1}, {}}};
  EXPECT_THAT([&] { serialize_safetensors(f); }, ThrowsMessage<FormatError>(HasSubstr("negative dimension -1")));
  f.tensors = {{"__metadata__", {1}, {1}}};
  EXPECT_THAT([&] { serialize_safetensors(f); }, ThrowsMessage<FormatError>(HasSubstr("is reserved")));
  f.tensors = {{"w", {1}, {std::numeric_limits<float>::quiet_NaN()}}};
  EXPECT_THAT([&] { serialize_safetensors(f); }, ThrowsMessage<FormatError>(HasSubstr("non-finite value")));
  SafetensorsOptions lenient;
  lenient.allow_non_finite = true;
  EXPECT_TRUE(std::isnan(parse_safetensors(serialize_safetensors(f, lenient), lenient).at("w").data[0]));
}

class SafetensorsFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           // pid: other build trees may run the same test at the same time.
           ("sdnav_safetensors_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(SafetensorsFiles, WriteThenReadLeavesOnlyTheTargetFile) {
  const std::string path = (dir_ / "m.safetensors").string();
  write_safetensors_atomic(path, sample_file());
  TensorFile second = sample_file();
  second.tensors[1].data = {9, 8, 7};
  write_safetensors_atomic(path, second);  // replaces the first file
  EXPECT_EQ(read_safetensors(path).at("layer.0.bias").data, (std::vector<float>{9, 8, 7}));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
}

TEST_F(SafetensorsFiles, ErrorsNameThePath) {
  const std::string missing = (dir_ / "absent.safetensors").string();
  EXPECT_THAT([&] { read_safetensors(missing); },
              ThrowsMessage<std::runtime_error>(HasSubstr("cannot open '" + missing + "'")));
  const std::string broken = (dir_ / "broken.safetensors").string();
  base::write_file_atomic(broken, "1234");
  EXPECT_THAT([&] { read_safetensors(broken); },
              ThrowsMessage<FormatError>(HasSubstr(broken + ": file shorter than 8 bytes")));
  EXPECT_THAT([&] { read_safetensors(dir_.string()); },
              ThrowsMessage<std::runtime_error>(HasSubstr("not a regular file")));
  EXPECT_THAT([&] { base::write_file_atomic((dir_ / "no" / "such" / "dir").string(), "x"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("cannot create a file beside")));
}

// A file written by tests/data/models/make_fixtures.py (Python's struct + json, no C++ involved):
// the two implementations of the layout agree, checksum included.
TEST(SafetensorsFixtures, ReadsTheFileWrittenByThePythonGenerator) {
  const TensorFile f = read_safetensors(std::string(SDNAV_TEST_DATA_DIR) + "/models/container_sample.safetensors");
  EXPECT_EQ(f.meta("written_by"), "tests/data/models/make_fixtures.py");
  const TensorRecord& m = f.at("matrix");
  EXPECT_EQ(m.shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(m.data, (std::vector<float>{0.0f, 0.5f, -1.0f, 2.25f, 1e-3f, -3e4f}));
  EXPECT_EQ(f.at("vector").data, (std::vector<float>{1.0f, 2.0f, 3.0f}));
}

}  // namespace
}  // namespace sdnav::core
