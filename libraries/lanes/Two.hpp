#pragma once
// Two<V>: two vectors side by side as one value (Wide = two Lanes, sixteen doubles), every
// operation issued for both halves, so that their dependency chains (a square root, a division)
// overlap where one vector at a time would wait on them. (A GCC vector of sixteen doubles instead
// was lowered to scalar code in places.) The operators take a Two and a Two, a vector or a scalar.

#include "lanes/Lanes.hpp"

namespace periSlide::lanes {

template <class V> struct Two {
    V h[2];
    // (A reference to a vector element: GCC takes it, Clang does not; the project builds with GCC.)
    auto& operator[](int l) { return h[l / width][l % width]; }
    auto operator[](int l) const { return h[l / width][l % width]; }
};

template <class T> inline constexpr bool isTwo = false;
template <class V> inline constexpr bool isTwo<Two<V>> = true;
template <class X> auto halfOf(const X& x, int i)
{
    if constexpr (isTwo<X>) return x.h[i];
    else return x;
}
template <class A, class B, class F> auto byHalves(const A& a, const B& b, F f)
{
    using Half = decltype(f(halfOf(a, 0), halfOf(b, 0)));
    return Two<Half>{{f(halfOf(a, 0), halfOf(b, 0)), f(halfOf(a, 1), halfOf(b, 1))}};
}
template <class A, class B> concept EitherTwo = isTwo<A> || isTwo<B>;
template <class A, class B> requires EitherTwo<A, B> auto operator+(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x + y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator-(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x - y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator*(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x * y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator/(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x / y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator<(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x < y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator<=(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x <= y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator>(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x > y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator==(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x == y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator&(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x & y; }); }
template <class A, class B> requires EitherTwo<A, B> auto operator|(const A& a, const B& b) { return byHalves(a, b, [](auto x, auto y) { return x | y; }); }
template <class V> Two<V> operator~(const Two<V>& a) { return {{~a.h[0], ~a.h[1]}}; }
template <class V, class B> Two<V>& operator+=(Two<V>& a, const B& b) { return a = a + b; }

using Wide = Two<Lanes>;
using WideMask = Two<LaneMask>;
constexpr int wideWidth = 2 * width; // doubles in a Wide

inline Wide wideOf(double x) { return {{splat(x), splat(x)}}; }
inline WideMask allLanes(bool on) { return {{on ? ~LaneMask{} : LaneMask{}, on ? ~LaneMask{} : LaneMask{}}}; }
inline Wide loadWide(const double* x) { return {{load(x), load(x + width)}}; }
inline void store(const Wide& v, double* x)
{
    store(v.h[0], x);
    store(v.h[1], x + width);
}
inline Wide absolute(const Wide& x) { return {{absolute(x.h[0]), absolute(x.h[1])}}; }
inline Wide select(const WideMask& m, const Wide& a, const Wide& b) { return {{select(m.h[0], a.h[0], b.h[0]), select(m.h[1], a.h[1], b.h[1])}}; }
inline bool anyLane(const WideMask& m) { return anyLane(m.h[0] | m.h[1]); }
inline Wide squareRoot(const Wide& x) { return {{squareRoot(x.h[0]), squareRoot(x.h[1])}}; }

} // namespace periSlide::lanes
