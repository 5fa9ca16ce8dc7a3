#pragma once
// One vector of eight doubles (`Lanes`: one AVX-512 register, or pieces of narrower ones on other
// targets) as a value, with the few operations the kernels need beyond GCC's built-in arithmetic
// and comparisons: splat, load, store, absolute, select, anyLane, squareRoot. Every operation on
// Lanes is then one SIMD instruction, whatever the auto-vectoriser decides. (Written as loops over
// lanes, GCC 12 left square roots (std::sqrt's errno) and loads through per-lane pointers scalar,
// and passed lanes between scalar and vector loops through memory.)
// Header only; the project builds with GCC (a reference to a vector element is a GCC extension).

#include <cstring>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace periSlide::lanes {

constexpr int width = 8; // doubles in one vector
using Lanes = double __attribute__((vector_size(width * sizeof(double))));
using LaneMask = decltype(Lanes{} < Lanes{}); // 64-bit integer lanes, all bits set: true

inline Lanes splat(double x) { return Lanes{} + x; }
inline Lanes load(const double* x)
{
    Lanes v;
    std::memcpy(&v, x, sizeof v);
    return v;
}
inline void store(const Lanes& v, double* x) { std::memcpy(x, &v, sizeof v); }
inline Lanes absolute(Lanes x) { return (Lanes)((LaneMask)x & 0x7fffffffffffffffLL); } // clears the sign bit
/// Lane-wise m ? a : b with an explicit mask (the vector ?: of GCC's C++).
inline Lanes select(LaneMask m, Lanes a, Lanes b) { return m ? a : b; }
inline bool anyLane(LaneMask m)
{
#if defined(__AVX512F__)
    // One test into a mask register (a loop over the lanes became a chain of extracts and ORs).
    __m512i v;
    std::memcpy(&v, &m, sizeof v);
    return _mm512_test_epi64_mask(v, v) != 0;
#else
    long long bits = 0;
    for (int l = 0; l < width; ++l) bits |= m[l];
    return bits != 0;
#endif
}
/// The correctly rounded square root of every lane (the same as std::sqrt, without its errno).
inline Lanes squareRoot(Lanes x)
{
#if defined(__AVX512F__)
    static_assert(width == 8);
    __m512d r;
    std::memcpy(&r, &x, sizeof r);
    r = _mm512_mask_sqrt_pd(r, 0xff, r); // (the masked form: the plain one trips GCC 12's -Wuninitialized in its own header)
    std::memcpy(&x, &r, sizeof r);
#else
    for (int l = 0; l < width; ++l) x[l] = __builtin_sqrt(x[l]); // (scalar; -fno-math-errno not assumed)
#endif
    return x;
}

} // namespace periSlide::lanes
