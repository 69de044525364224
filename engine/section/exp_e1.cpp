#include "engine/section/exp_e1.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <vector>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

// Region boundaries of docs/theory/frank-close-fit.md §3.
// The rule of docs/theory/frank-close-fit.md §3 widened: the continued fraction needs 100-2000 iterations for
// |w| < 6 and near the negative axis (measured), while the series loses at most e^{|w| + Re w} to
// cancellation, which these regions keep below about 400 (relative error < 1e-13).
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

namespace {

// --- Fast evaluation in the closed second quadrant (docs/theory/frank-close-fit.md §3) ---

// Series region: max(|Re w|, Im w) < kTableStart, where the series needs at most 16 terms.
constexpr double kTableStart = 0.5;
// Table bands: band k covers kTableStart 2^k <= max(|Re w|, Im w) < kTableStart 2^{k+1} on a
// square grid of spacing kTableStart 2^{k+1} / kTableCells. The nearest node is then within
// |delta| <= 0.036 |w_c|, so the Taylor series gains a factor 28 per term (<= 10 terms to 1e-16).
constexpr int kTableBands = 9;  // up to 256
constexpr int kTableCells = 40;
constexpr int kTableNodes = kTableCells + 1;
// Beyond, the asymptotic series reaches 1e-15 in about 8 terms and the exponentially small
// Stokes term pi e^w is below 1e-100 wherever it is switched on (|arg w - pi| < 0.5).
constexpr double kAsymptoticStart = kTableStart * (1 << kTableBands);
// A series is stopped at a term below 1e-15 of the sum; the terms then fall by a factor 28 (Taylor)
// or 20 (series, |w| < 0.5) per step, so the tail is below 1e-16, far inside the stated 1e-12.
constexpr double kFastTermTolerance = 1e-15;
constexpr int kMaxTaylorTerms = 30;

// 1/n and (-1)^n/n for the series loops (a division per term would cost as much as the rest of the term).
constexpr std::array<double, kMaxTaylorTerms + 1> kReciprocal = [] {
  std::array<double, kMaxTaylorTerms + 1> r{};
  for (int n = 1; n <= kMaxTaylorTerms; ++n) r[static_cast<std::size_t>(n)] = 1.0 / n;
  return r;
}();
constexpr std::array<double, kMaxTaylorTerms + 1> kSignedReciprocal = [] {
  std::array<double, kMaxTaylorTerms + 1> r{};
  for (int n = 1; n <= kMaxTaylorTerms; ++n) r[static_cast<std::size_t>(n)] = (n % 2 == 0 ? 1.0 : -1.0) / n;
  return r;
}();

struct C {
  double re;
  double im;
};
inline C operator+(C a, C b) { return {a.re + b.re, a.im + b.im}; }
inline C operator-(C a, C b) { return {a.re - b.re, a.im - b.im}; }
inline C operator*(C a, C b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
inline C operator*(double s, C a) { return {s * a.re, s * a.im}; }
inline double norm2(C a) { return a.re * a.re + a.im * a.im; }
inline C inverse(C a) {
  const double scale = 1.0 / norm2(a);
  return {a.re * scale, -a.im * scale};
}

struct Band {
  std::once_flag once;
  std::vector<C> value;      // e^{w_c} E1(w_c) at the nodes, row-major in (Im, -Re)
  std::vector<C> minus_inv;  // -1/w_c
};

std::array<Band, kTableBands>& bands() {
  static std::array<Band, kTableBands> b;
  return b;
}

double band_spacing(int k) { return kTableStart * std::ldexp(2.0, k) / kTableCells; }

// band_spacing and its reciprocal per band, so that the lookup needs no libm call.
struct BandScale {
  std::array<double, kTableBands> spacing, inverse;
};
const BandScale& band_scale() {
  static const BandScale b = [] {
    BandScale out;
    for (int k = 0; k < kTableBands; ++k) {
      out.spacing[static_cast<std::size_t>(k)] = band_spacing(k);
      out.inverse[static_cast<std::size_t>(k)] = 1.0 / band_spacing(k);
    }
    return out;
  }();
  return b;
}

// floor(log2(x)) of a normal x > 0 from its exponent bits (std::frexp and std::ilogb are libm calls).
int floor_log2(double x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  return static_cast<int>((bits >> 52) & 0x7ff) - 1023;
}

const Band& band(int k) {
  Band& b = bands()[static_cast<std::size_t>(k)];
  std::call_once(b.once, [&b, k] {
    const double h = band_spacing(k);
    b.value.resize(kTableNodes * kTableNodes);
    b.minus_inv.resize(kTableNodes * kTableNodes);
    for (int iy = 0; iy < kTableNodes; ++iy) {
      for (int ix = 0; ix < kTableNodes; ++ix) {
        const std::complex<double> wc(-ix * h, iy * h);
        const std::size_t n = static_cast<std::size_t>(iy * kTableNodes + ix);
        if (ix == 0 && iy == 0) {  // never the nearest node of a point in the band
          b.value[n] = {0.0, 0.0};
          b.minus_inv[n] = {0.0, 0.0};
          continue;
        }
        const std::complex<double> f = exp_e1(wc);
        b.value[n] = {f.real(), f.imag()};
        b.minus_inv[n] = -1.0 * inverse({wc.real(), wc.imag()});
      }
    }
  });
  return b;
}

// Taylor series about the node: f^(n)/n! = (f^(n-1)/(n-1)! + (-1/w_c)^n)/n, from f' = f - 1/w.
C taylor(C w, double m) {
  const int k = floor_log2(m / kTableStart);  // m / kTableStart in [2^k, 2^(k+1))
  const Band& b = band(k);
  const double h = band_scale().spacing[static_cast<std::size_t>(k)];
  const double inverse_h = band_scale().inverse[static_cast<std::size_t>(k)];
  // Nearest node, rounding half up as std::lround does for these non-negative arguments.
  const int ix = static_cast<int>(-w.re * inverse_h + 0.5);
  const int iy = static_cast<int>(w.im * inverse_h + 0.5);
  const std::size_t node = static_cast<std::size_t>(iy * kTableNodes + ix);
  const C delta = w - C{-ix * h, iy * h};
  const C r = b.minus_inv[node];
  C a = b.value[node];
  C sum = a;
  C power{1.0, 0.0};  // r^n
  C d{1.0, 0.0};      // delta^n
  for (int n = 1; n <= kMaxTaylorTerms; ++n) {
    power = power * r;
    a = kReciprocal[static_cast<std::size_t>(n)] * (a + power);
    d = d * delta;
    const C term = a * d;
    sum = sum + term;
    if (norm2(term) <= kFastTermTolerance * kFastTermTolerance * norm2(sum)) break;
  }
  return sum;
}

C asymptotic_fast(C w) {
  const C inv = inverse(w);
  C term = inv;
  C sum = inv;
  for (int n = 1; n < kMaxTaylorTerms; ++n) {
    term = (-static_cast<double>(n)) * (term * inv);
    sum = sum + term;
    if (norm2(term) <= kFastTermTolerance * kFastTermTolerance * norm2(sum)) break;
  }
  return sum;
}

bool in_second_quadrant(std::complex<double> w) { return w.real() <= 0.0 && w.imag() >= 0.0; }

}  // namespace

std::complex<double> exp_e1_fast(std::complex<double> w) {
  if (!in_second_quadrant(w)) return exp_e1(w);
  const double m = std::max(-w.real(), w.imag());
  if (m < kTableStart) return exp_e1_parts(w, std::log(w)).f;
  const C c = m < kAsymptoticStart ? taylor({w.real(), w.imag()}, m) : asymptotic_fast({w.real(), w.imag()});
  return {c.re, c.im};
}

ExpE1Parts exp_e1_parts(std::complex<double> w, std::complex<double> log_w) {
  constexpr double kGamma = std::numbers::egamma;
  if (!in_second_quadrant(w)) {
    const std::complex<double> f = exp_e1(w);
    return {f, f + log_w + kGamma};
  }
  const double m = std::max(-w.real(), w.imag());
  if (m >= kTableStart) {
    const std::complex<double> f = exp_e1_fast(w);
    return {f, f + log_w + kGamma};
  }
  if (m == 0.0) return {{std::numeric_limits<double>::infinity(), 0.0}, {0.0, 0.0}};
  // g = -(e^w - 1)(gamma + ln w) - e^w S, S = sum_{n>=1} (-w)^n/(n n!), with e^w - 1 = sum w^n/n!
  // from the same powers (A&S 5.1.11): every term is O(w ln w), so g keeps its relative accuracy.
  const C z{w.real(), w.imag()};
  C t = z;  // w^n / n!
  C em1 = z;
  C s = -1.0 * z;
  const double tolerance = kFastTermTolerance * kFastTermTolerance * norm2(z);
  for (int n = 2; n <= kMaxTaylorTerms; ++n) {
    const double inv = kReciprocal[static_cast<std::size_t>(n)];
    t = inv * (t * z);
    em1 = em1 + t;
    s = s + kSignedReciprocal[static_cast<std::size_t>(n)] * t;
    if (norm2(t) <= tolerance) break;
  }
  const C lg{kGamma + log_w.real(), log_w.imag()};
  const C g = -1.0 * (em1 * lg) - (C{1.0 + em1.re, em1.im} * s);
  return {{g.re - lg.re, g.im - lg.im}, {g.re, g.im}};
}

}  // namespace seasweep::engine
