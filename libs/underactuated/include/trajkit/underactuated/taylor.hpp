#pragma once
// Exact derivatives for the Lie derivatives of spec/60 §6: a dual number (one directional
// derivative, the L_g part) and a truncated Taylor series in time (the L_f^k part), so that
//   L_g L_f^k h(x) = k! · ε-part of [t^k] h(Φ_t(x + ε g(x)))
// where Φ_t is the flow of ẋ = f(x). Both work with any scalar that has + − * / sin cos, and
// the space-robot templates of space_robot.hpp run on them unchanged. No finite differences.
#include <array>
#include <cmath>

namespace trajkit::underactuated {

/// a + b ε with ε² = 0.
template <class T>
struct Dual {
  T v{}, d{};
  Dual() = default;
  Dual(double x) : v(x), d(0) {}  // NOLINT: constants mix freely
  Dual(T value, T derivative) : v(value), d(derivative) {}
};
template <class T> Dual<T> operator+(const Dual<T>& a, const Dual<T>& b) { return {a.v + b.v, a.d + b.d}; }
template <class T> Dual<T> operator-(const Dual<T>& a, const Dual<T>& b) { return {a.v - b.v, a.d - b.d}; }
template <class T> Dual<T> operator-(const Dual<T>& a) { return {-a.v, -a.d}; }
template <class T> Dual<T> operator*(const Dual<T>& a, const Dual<T>& b) { return {a.v * b.v, a.v * b.d + a.d * b.v}; }
template <class T> Dual<T> operator/(const Dual<T>& a, const Dual<T>& b) {
  return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
}
template <class T> Dual<T> operator+(double a, const Dual<T>& b) { return Dual<T>(a) + b; }
template <class T> Dual<T> operator+(const Dual<T>& a, double b) { return a + Dual<T>(b); }
template <class T> Dual<T> operator-(double a, const Dual<T>& b) { return Dual<T>(a) - b; }
template <class T> Dual<T> operator-(const Dual<T>& a, double b) { return a - Dual<T>(b); }
template <class T> Dual<T> operator*(double a, const Dual<T>& b) { return {a * b.v, a * b.d}; }
template <class T> Dual<T> operator*(const Dual<T>& a, double b) { return {a.v * b, a.d * b}; }
template <class T> Dual<T> operator/(const Dual<T>& a, double b) { return {a.v / b, a.d / b}; }
template <class T> Dual<T> operator/(double a, const Dual<T>& b) { return Dual<T>(a) / b; }
template <class T> Dual<T> sin(const Dual<T>& a) {
  using std::cos;
  using std::sin;
  return {sin(a.v), a.d * cos(a.v)};
}
template <class T> Dual<T> cos(const Dual<T>& a) {
  using std::cos;
  using std::sin;
  return {cos(a.v), -(a.d * sin(a.v))};
}

/// A Taylor polynomial c[0] + c[1] t + … + c[N] t^N, truncated at degree N.
template <class T, int N>
struct Taylor {
  std::array<T, N + 1> c{};
  Taylor() { c.fill(T(0.0)); }
  Taylor(double x) { c.fill(T(0.0)); c[0] = T(x); }  // NOLINT
  Taylor(const T& x) { c.fill(T(0.0)); c[0] = x; }   // NOLINT
};
template <class T, int N> Taylor<T, N> operator+(const Taylor<T, N>& a, const Taylor<T, N>& b) {
  Taylor<T, N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = a.c[k] + b.c[k];
  return r;
}
template <class T, int N> Taylor<T, N> operator-(const Taylor<T, N>& a, const Taylor<T, N>& b) {
  Taylor<T, N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = a.c[k] - b.c[k];
  return r;
}
template <class T, int N> Taylor<T, N> operator-(const Taylor<T, N>& a) {
  Taylor<T, N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = -a.c[k];
  return r;
}
template <class T, int N> Taylor<T, N> operator*(const Taylor<T, N>& a, const Taylor<T, N>& b) {
  Taylor<T, N> r;
  for (int k = 0; k <= N; ++k)
    for (int j = 0; j <= k; ++j) r.c[k] = r.c[k] + a.c[j] * b.c[k - j];
  return r;
}
/// q = a / b: q_k = (a_k − Σ_{j<k} q_j b_{k−j}) / b_0.
template <class T, int N> Taylor<T, N> operator/(const Taylor<T, N>& a, const Taylor<T, N>& b) {
  Taylor<T, N> r;
  for (int k = 0; k <= N; ++k) {
    T s = a.c[k];
    for (int j = 0; j < k; ++j) s = s - r.c[j] * b.c[k - j];
    r.c[k] = s / b.c[0];
  }
  return r;
}
template <class T, int N> Taylor<T, N> operator*(double a, const Taylor<T, N>& b) {
  Taylor<T, N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = a * b.c[k];
  return r;
}
template <class T, int N> Taylor<T, N> operator*(const Taylor<T, N>& a, double b) { return b * a; }
template <class T, int N> Taylor<T, N> operator/(const Taylor<T, N>& a, double b) { return (1.0 / b) * a; }
template <class T, int N> Taylor<T, N> operator/(double a, const Taylor<T, N>& b) { return Taylor<T, N>(a) / b; }
template <class T, int N> Taylor<T, N> operator+(double a, const Taylor<T, N>& b) { return Taylor<T, N>(a) + b; }
template <class T, int N> Taylor<T, N> operator+(const Taylor<T, N>& a, double b) { return a + Taylor<T, N>(b); }
template <class T, int N> Taylor<T, N> operator-(double a, const Taylor<T, N>& b) { return Taylor<T, N>(a) - b; }
template <class T, int N> Taylor<T, N> operator-(const Taylor<T, N>& a, double b) { return a - Taylor<T, N>(b); }

/// sin and cos together: s' = c·a', c' = −s·a', so k s_k = Σ_{j=1..k} j a_j c_{k−j}.
template <class T, int N> void sinCos(const Taylor<T, N>& a, Taylor<T, N>& s, Taylor<T, N>& co) {
  using std::cos;
  using std::sin;
  s.c[0] = sin(a.c[0]);
  co.c[0] = cos(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    T ss(0.0), cc(0.0);
    for (int j = 1; j <= k; ++j) {
      ss = ss + (double(j) * a.c[j]) * co.c[k - j];
      cc = cc - (double(j) * a.c[j]) * s.c[k - j];
    }
    s.c[k] = ss / double(k);
    co.c[k] = cc / double(k);
  }
}
template <class T, int N> Taylor<T, N> sin(const Taylor<T, N>& a) {
  Taylor<T, N> s, c;
  sinCos(a, s, c);
  return s;
}
template <class T, int N> Taylor<T, N> cos(const Taylor<T, N>& a) {
  Taylor<T, N> s, c;
  sinCos(a, s, c);
  return c;
}

}  // namespace trajkit::underactuated
