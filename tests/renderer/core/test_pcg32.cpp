#include "renderer/core/pcg32.h"
#include "renderer/core/sampler.h"
#include "renderer/core/simd_isa.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

using namespace wb;

TEST(PCG32, MatchesTheReferenceSequence) {
    // pcg32-demo of the reference implementation (O'Neill), seeded with
    // initstate 42, initseq 54: its first outputs.
    PCG32 rng(42u, 54u);
    const uint32_t expected[] = {0xa15c02b7, 0x7b47f409, 0xba1d3330, 0x83d2f293, 0xbfa4784b, 0xcbed606e};
    for (uint32_t e : expected) EXPECT_EQ(rng.next_uint(), e);
}

TEST(PCG32, AdvanceJumpsLikeRepeatedSteps) {
    PCG32 a(7, 3), b(7, 3);
    for (int i = 0; i < 1000; ++i) a.next_uint();
    b.advance(1000);
    EXPECT_EQ(a, b);
    EXPECT_EQ(a.next_uint(), b.next_uint());
}

TEST(PCG32, FloatColumnsAreTheOneAtATimeSequenceOnEveryInstructionSet) {
    // Every length around the lanes' group sizes (4 to 16), every column
    // count the checks use and one past the kernel's (the scalar fallback),
    // and the state after them.
    for (simd::Isa isa : simd::available_isas()) {
        simd::ScopedIsa scoped(isa);
        for (size_t columns : {1, 2, 3, 4, 5})
            for (size_t n : {0, 1, 3, 4, 7, 8, 15, 16, 17, 33, 1000}) {
                PCG32 one(9, 5), batch(9, 5);
                std::vector<std::vector<float>> out(columns, std::vector<float>(n));
                std::vector<float*> pointers;
                for (auto& column : out) pointers.push_back(column.data());
                batch.next_float_columns(n, columns, pointers.data());
                for (size_t s = 0; s < n; ++s)
                    for (size_t c = 0; c < columns; ++c)
                        ASSERT_EQ(out[c][s], one.next_float())
                            << simd::to_string(isa) << ": sample " << s << " column " << c << " of " << n << "x" << columns;
                EXPECT_EQ(batch, one) << simd::to_string(isa) << " " << n << "x" << columns;
            }
    }
}

TEST(IndependentSampler, BatchedVariatesAreTheOneAtATimeSequence) {
    IndependentSampler one(1, 4), batch(1, 4);
    one.start_stream(2);
    batch.start_stream(2);
    std::vector<float> out(700);  // crosses next_1d_n's 256-value blocks
    batch.next_1d_n(out.size(), out.data());
    for (size_t i = 0; i < out.size(); ++i) ASSERT_EQ(out[i], one.next_1d()) << i;
    EXPECT_EQ(batch.next_1d(), one.next_1d());
}

TEST(PCG32, FloatsAreInUnitIntervalWithTheRightMean) {
    PCG32 rng;
    double sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const float f = rng.next_float();
        ASSERT_GE(f, 0.0f);
        ASSERT_LT(f, 1.0f);
        sum += f;
    }
    // Standard error of the mean of U(0,1) over 1e5 draws is 9.1e-4.
    EXPECT_NEAR(sum / n, 0.5, 5e-3);
}

TEST(PCG32, BoundedIntegersStayInRangeAndCoverIt) {
    PCG32 rng(1, 2);
    std::set<uint32_t> seen;
    for (int i = 0; i < 1000; ++i) {
        const uint32_t v = rng.next_uint(7);
        ASSERT_LT(v, 7u);
        seen.insert(v);
    }
    EXPECT_EQ(seen.size(), 7u);
}

TEST(IndependentSampler, SameTripleSameNumbersDifferentTripleDifferentNumbers) {
    IndependentSampler a(16, 5), b(16, 5), c(16, 6);
    a.start_pixel_sample({3, 4}, 2);
    b.start_pixel_sample({3, 4}, 2);
    c.start_pixel_sample({3, 4}, 2);
    const float a1 = a.next_1d(), b1 = b.next_1d(), c1 = c.next_1d();
    EXPECT_EQ(a1, b1);
    EXPECT_NE(a1, c1);
    b.start_pixel_sample({4, 3}, 2);
    EXPECT_NE(a1, b.next_1d());
    // Restarting reproduces the stream regardless of what came before.
    a.start_pixel_sample({3, 4}, 2);
    EXPECT_EQ(a.next_1d(), a1);
}
