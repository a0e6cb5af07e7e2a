// numpy -> Eigen conversion of the Python bindings (python/converters): every
// layout numpy produces, every dtype it may hand over, and the rejections.
// References are the element values written into the buffers by hand.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "python/converters/array_conversion.hpp"

namespace qp = qsddre::python;

namespace {

// A 2 x 3 float64 matrix [[1, 2, 3], [4, 5, 6]] in C order.
const std::vector<double> kRowMajor{1, 2, 3, 4, 5, 6};

Eigen::MatrixXd expected_2x3() {
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  return m;
}

qp::ArrayDescription float64_2d(const void* data, std::int64_t rows, std::int64_t cols, std::int64_t row_stride,
                                std::int64_t col_stride) {
  qp::ArrayDescription d;
  d.data = data;
  d.shape = {rows, cols};
  d.strides_bytes = {row_stride, col_stride};
  return d;
}

std::string message_of(const qp::ArrayDescription& d, bool matrix = true) {
  try {
    if (matrix)
      (void)qp::to_matrix(d, "A");
    else
      (void)qp::to_vector(d, "x", 13, "13 = the quaternion plant's state");
  } catch (const qp::ArrayConversionError& e) {
    return e.what();
  }
  return "";
}

TEST(ArrayConversion, COrder) {
  EXPECT_EQ(qp::to_matrix(float64_2d(kRowMajor.data(), 2, 3, 24, 8), "A"), expected_2x3());
}

TEST(ArrayConversion, FortranOrder) {
  const std::vector<double> column_major{1, 4, 2, 5, 3, 6};
  EXPECT_EQ(qp::to_matrix(float64_2d(column_major.data(), 2, 3, 8, 16), "A"), expected_2x3());
}

TEST(ArrayConversion, StridedSliceAndNegativeStrides) {
  // a[:, ::2] of the 2 x 3 matrix: columns 0 and 2.
  Eigen::MatrixXd sliced(2, 2);
  sliced << 1, 3, 4, 6;
  EXPECT_EQ(qp::to_matrix(float64_2d(kRowMajor.data(), 2, 2, 24, 16), "A"), sliced);
  // a[::-1, ::-1]: starts at the last element, both strides negative.
  Eigen::MatrixXd reversed(2, 3);
  reversed << 6, 5, 4, 3, 2, 1;
  EXPECT_EQ(qp::to_matrix(float64_2d(kRowMajor.data() + 5, 2, 3, -24, -8), "A"), reversed);
}

TEST(ArrayConversion, ZeroStrideBroadcast) {
  const double one = 7.0;
  EXPECT_EQ(qp::to_matrix(float64_2d(&one, 3, 3, 0, 0), "A"), Eigen::MatrixXd::Constant(3, 3, 7.0));
}

TEST(ArrayConversion, UnalignedData) {
  std::vector<unsigned char> bytes(6 * sizeof(double) + 1);
  std::memcpy(bytes.data() + 1, kRowMajor.data(), 6 * sizeof(double));
  EXPECT_EQ(qp::to_matrix(float64_2d(bytes.data() + 1, 2, 3, 24, 8), "A"), expected_2x3());
}

TEST(ArrayConversion, NonFiniteValuesPassThroughForTheLibraryToName) {
  const std::vector<double> values{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  const Eigen::MatrixXd m = qp::to_matrix(float64_2d(values.data(), 1, 2, 16, 8), "A");
  EXPECT_TRUE(std::isnan(m(0, 0)));
  EXPECT_TRUE(std::isinf(m(0, 1)));
  try {
    qp::require_finite(m, "x");
    FAIL() << "NaN accepted";
  } catch (const qp::ArrayConversionError& e) {
    EXPECT_STREQ(e.what(), "x: entry 0, 0 is nan (must be finite)");
  }
}

TEST(ArrayConversion, Float32AndIntegersAreExact) {
  const std::vector<float> f{0.1f, 2.5f};
  qp::ArrayDescription d = float64_2d(f.data(), 1, 2, 8, 4);
  d.item_size_bytes = 4;
  d.dtype_name = "float32";
  const Eigen::MatrixXd m = qp::to_matrix(d, "A");
  EXPECT_EQ(m(0, 0), static_cast<double>(0.1f));
  EXPECT_EQ(m(0, 1), 2.5);

  const std::vector<std::int16_t> i16{-3, 7};
  d = float64_2d(i16.data(), 2, 1, 2, 2);
  d.kind = qp::ElementKind::SignedInteger;
  d.item_size_bytes = 2;
  EXPECT_EQ(qp::to_matrix(d, "A"), (Eigen::MatrixXd(2, 1) << -3, 7).finished());

  const std::vector<std::int64_t> exact{9007199254740992LL, -9007199254740992LL};  // +-2^53: exact doubles
  d = float64_2d(exact.data(), 1, 2, 16, 8);
  d.kind = qp::ElementKind::SignedInteger;
  EXPECT_EQ(qp::to_matrix(d, "A")(0, 0), 9007199254740992.0);

  const std::vector<std::uint8_t> u8{255, 0};
  d = float64_2d(u8.data(), 1, 2, 2, 1);
  d.kind = qp::ElementKind::UnsignedInteger;
  d.item_size_bytes = 1;
  EXPECT_EQ(qp::to_matrix(d, "A")(0, 0), 255.0);
}

TEST(ArrayConversion, IntegersBeyondTwoToThe53AreRejected) {
  const std::vector<std::int64_t> big{9007199254740993LL};
  qp::ArrayDescription d = float64_2d(big.data(), 1, 1, 8, 8);
  d.kind = qp::ElementKind::SignedInteger;
  d.dtype_name = "int64";
  EXPECT_EQ(message_of(d), "A: integer entry 9007199254740993 is beyond 2^53 and has no exact double");
  const std::vector<std::uint64_t> ubig{18446744073709551615ULL};
  d.data = ubig.data();
  d.kind = qp::ElementKind::UnsignedInteger;
  EXPECT_EQ(message_of(d), "A: integer entry 18446744073709551615 is beyond 2^53 and has no exact double");
}

TEST(ArrayConversion, UnsupportedDtypesNameTheValidOnes) {
  const bool flags[2] = {true, false};
  qp::ArrayDescription d = float64_2d(flags, 1, 2, 2, 1);
  d.kind = qp::ElementKind::Bool;
  d.item_size_bytes = 1;
  d.dtype_name = "bool";
  EXPECT_EQ(message_of(d),
            "A: dtype bool is not supported; valid dtypes: float64, float32, (unsigned) integers up to 2^53 in "
            "magnitude");
  d.kind = qp::ElementKind::Complex;
  d.item_size_bytes = 16;
  d.dtype_name = "complex128";
  EXPECT_NE(message_of(d).find("dtype complex128 is not supported"), std::string::npos);
  d.kind = qp::ElementKind::Float;
  d.item_size_bytes = 2;
  d.dtype_name = "float16";
  EXPECT_NE(message_of(d).find("dtype float16 is not supported"), std::string::npos);
  d.item_size_bytes = 8;
  d.dtype_name = ">f8";
  d.native_byte_order = false;
  EXPECT_EQ(message_of(d), "A: dtype >f8 is not in the machine's byte order");
}

TEST(ArrayConversion, WrongDimensionsAndLengths) {
  qp::ArrayDescription d = float64_2d(kRowMajor.data(), 6, 0, 8, 0);
  d.dimensions = 1;
  EXPECT_EQ(message_of(d), "A: must be a 2-D array, got 1-D with shape (6,)");
  d.dimensions = 3;
  EXPECT_EQ(message_of(d), "A: must be a 2-D array, got 3-D");
  d.dimensions = 1;
  EXPECT_EQ(message_of(d, false), "x: has 6 entries, must have 13 (13 = the quaternion plant's state)");
  d.dimensions = 2;
  d.shape = {2, 3};
  EXPECT_EQ(message_of(d, false), "x: must be a 1-D array, got 2-D with shape (2, 3)");
}

TEST(ArrayConversion, EmptyArraysConvertToEmptyMatrices) {
  // Shapes are the library's to judge (validate_problem names n = 0).
  EXPECT_EQ(qp::to_matrix(float64_2d(nullptr, 0, 0, 8, 8), "A").size(), 0);
}

}  // namespace
