// The staging transposes of the batched kernels (generated/cpp/cgaprt/kernels, from
// templates/cpp_staging.hpp.j2; AVX versions when compiled with AVX) against plain loops: every
// column count (ragged tails take masked loads/stores), full and short blocks, float and double,
// and no write outside the rows and columns asked for.
#include <gtest/gtest.h>

#include <cgaprt/kernels/detail/staging.hpp>

#include <cstdio>
#include <vector>

namespace {

using cgaprt::kernels::staging::kRows;

template <class T, class Load, class Store>
void check_staging(Load load_rows, Store store_rows) {
  for (std::size_t rows = 1; rows <= kRows; ++rows)
    for (int count = 1; count <= 37; ++count) {
      const std::size_t stride = std::size_t(count) + 3;  // padding after each row must stay untouched
      std::vector<T> src(kRows * stride + 5);
      for (std::size_t i = 0; i < src.size(); ++i) src[i] = T(i) + T(0.25);
      T stage[37][kRows];
      load_rows(src.data(), stride, rows, count, stage);
      for (int k = 0; k < count; ++k)
        for (std::size_t j = 0; j < kRows; ++j)
          ASSERT_EQ(stage[k][j], src[std::min(j, rows - 1) * stride + k]) << "load rows=" << rows << " count=" << count;

      for (int k = 0; k < count; ++k)
        for (std::size_t j = 0; j < kRows; ++j) stage[k][j] = T(-1000) - T(k * 8 + j);
      std::vector<T> dst(kRows * stride + 5, T(7));
      store_rows(stage, count, dst.data(), stride, rows);
      for (std::size_t j = 0; j < kRows; ++j)
        for (std::size_t e = 0; e < stride; ++e) {
          const T expect = j < rows && e < std::size_t(count) ? stage[e][j] : T(7);
          ASSERT_EQ(dst[j * stride + e], expect) << "store rows=" << rows << " count=" << count << " row " << j;
        }
      for (std::size_t i = kRows * stride; i < dst.size(); ++i) ASSERT_EQ(dst[i], T(7));
    }
}

namespace staging = cgaprt::kernels::staging;

TEST(Staging, PlainLoops) {
  check_staging<float>(staging::load_rows_plain<float>, staging::store_rows_plain<float>);
  check_staging<double>(staging::load_rows_plain<double>, staging::store_rows_plain<double>);
}

// The versions the kernels call: AVX where this file is compiled with it (CGAPRT_NATIVE on x86).
TEST(Staging, KernelVersions) {
#if defined(__AVX__)
  std::printf("staging: AVX versions\n");
#endif
  check_staging<float>(staging::load_rows<float>, staging::store_rows<float>);
  check_staging<double>(staging::load_rows<double>, staging::store_rows<double>);
}

}  // namespace
