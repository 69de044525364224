#include "engine/section/exp_e1.hpp"

#include <cmath>
#include <numbers>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

// Region boundaries of frank-close-fit.md §3.
// Rule 1 of §3 widened: the continued fraction needs 100-2000 iterations for |w| < 6 and near the
// negative axis (measured), while the series loses at most e^{|w| + Re w} to cancellation, which
// these regions keep below about 400 (relative error < 1e-13).
constexpr double kSeriesRadius = 6.0;         // series everywhere inside |w| < 6
constexpr double kQuadrantRadius = 20.0;      // series within 45 degrees of the negative axis, |w| < 20
constexpr double kNegativeAxisRadius = 40.0;  // series within |Im w| < |Re w|/2, |w| < 40 (rule 1)
constexpr double kTermTolerance = 1e-17;      // stop when a term is below this relative to the sum
constexpr int kMaxSeriesTerms = 400;          // |w| < 40 needs about 120 terms
constexpr int kMaxFractionTerms = 5000;       // Lentz iterations; rule 1 keeps the slow region out
constexpr double kLentzTiny = 1e-300;         // guard against a zero denominator (modified Lentz)

// Complex arithmetic is written out in real parts: std::complex multiplication and division
// go through the NaN-checking library routines (__muldc3, __divdc3) and cost ten times more.
struct Pair {
  double re;
  double im;
};

Pair reciprocal(Pair a) {
  const double scale = 1.0 / (a.re * a.re + a.im * a.im);
  return {a.re * scale, -a.im * scale};
}

// Rule 1: E1(w) = -gamma - ln w - sum_{n>=1} (-w)^n / (n n!), times e^w.
std::complex<double> series(std::complex<double> w, std::complex<double> exp_w) {
  const double wr = -w.real();
  const double wi = -w.imag();
  double tr = 1.0, ti = 0.0;  // (-w)^n / n!
  double sr = 0.0, si = 0.0;
  for (int n = 1; n <= kMaxSeriesTerms; ++n) {
    const double inv = 1.0 / n;
    const double nr = (tr * wr - ti * wi) * inv;
    ti = (tr * wi + ti * wr) * inv;
    tr = nr;
    const double cr = tr * inv;
    const double ci = ti * inv;
    sr += cr;
    si += ci;
    if (cr * cr + ci * ci <= kTermTolerance * kTermTolerance * (sr * sr + si * si)) break;
  }
  const double er = -std::numbers::egamma - 0.5 * std::log(w.real() * w.real() + w.imag() * w.imag()) - sr;
  const double ei = -std::atan2(w.imag(), w.real()) - si;
  const double c = exp_w.real();
  const double s = exp_w.imag();
  return {c * er - s * ei, c * ei + s * er};
}

// Rule 2: 1/(w+1- 1^2/(w+3- 2^2/(w+5- ...))) by the modified Lentz method.
std::complex<double> continued_fraction(std::complex<double> w) {
  Pair f{w.real() + 1.0, w.imag()};
  if (std::abs(f.re) + std::abs(f.im) < kLentzTiny) f = {kLentzTiny, 0.0};
  Pair c = f;
  Pair d{0.0, 0.0};
  for (int n = 1; n <= kMaxFractionTerms; ++n) {
    const double a = -static_cast<double>(n) * static_cast<double>(n);
    const Pair b{w.real() + static_cast<double>(2 * n + 1), w.imag()};
    d = {b.re + a * d.re, b.im + a * d.im};
    if (std::abs(d.re) + std::abs(d.im) < kLentzTiny) d = {kLentzTiny, 0.0};
    d = reciprocal(d);
    const Pair ic = reciprocal(c);
    c = {b.re + a * ic.re, b.im + a * ic.im};
    if (std::abs(c.re) + std::abs(c.im) < kLentzTiny) c = {kLentzTiny, 0.0};
    const Pair delta{c.re * d.re - c.im * d.im, c.re * d.im + c.im * d.re};
    f = {f.re * delta.re - f.im * delta.im, f.re * delta.im + f.im * delta.re};
    if (std::abs(delta.re - 1.0) + std::abs(delta.im) < 1e-16) {
      const Pair out = reciprocal(f);
      return {out.re, out.im};
    }
  }
  throw NumericalError("exp_e1: continued fraction did not converge");
}

// Rule 3: e^w E1(w) ~ sum (-1)^n n! / w^(n+1), truncated at its smallest term. Used only for
// |w| >= 40 near the negative axis, where the truncation error is below e^-40 relative.
std::complex<double> asymptotic(std::complex<double> w) {
  std::complex<double> term = 1.0 / w;
  std::complex<double> sum = term;
  double previous = std::abs(term);
  for (int n = 1; n < kMaxSeriesTerms; ++n) {
    const std::complex<double> next = -term * static_cast<double>(n) / w;
    const double size = std::abs(next);
    if (size >= previous || size <= kTermTolerance * std::abs(sum)) break;
    sum += next;
    term = next;
    previous = size;
  }
  return sum;
}

}  // namespace

std::complex<double> exp_e1(std::complex<double> w) { return exp_e1(w, std::exp(w)); }

std::complex<double> exp_e1(std::complex<double> w, std::complex<double> exp_w) {
  if (w.imag() == 0.0) w = {w.real(), 0.0};  // -0.0 -> +0.0: the upper side of the cut
  const double radius = std::abs(w);
  const bool left = w.real() < 0.0;
  const bool near_negative_axis = left && std::abs(w.imag()) < 0.5 * std::abs(w.real());
  const bool in_left_quadrant = left && std::abs(w.imag()) < std::abs(w.real());
  if (radius < kSeriesRadius || (in_left_quadrant && radius < kQuadrantRadius)) return series(w, exp_w);
  if (near_negative_axis) {
    if (radius < kNegativeAxisRadius) return series(w, exp_w);
    // Past the Stokes line the exponentially small part -/+ i pi e^w of E1's continuation
    // (E1(-x +/- i0) = -Ei(x) -/+ i pi) is not in the asymptotic series; at |w| = 40 and Re w = -36 it
    // is 3e-14 relative, so it is added (NIST DLMF 6.2.4, 6.12.1).
    const std::complex<double> branch(0.0, w.imag() >= 0.0 ? -std::numbers::pi : std::numbers::pi);
    return asymptotic(w) + branch * exp_w;
  }
  return continued_fraction(w);
}

}  // namespace seasweep::engine
