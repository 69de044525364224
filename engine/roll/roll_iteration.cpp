#include "engine/roll/roll_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>

#include "engine/strip/message_number.hpp"

namespace seasweep::engine {
namespace {

std::string degrees(double rad) { return message_number(rad * 180.0 / std::numbers::pi, 3) + " deg"; }

struct RootResult {
  double x = 0.0;   // the last argument of f: the states are solved there
  double fx = 0.0;  // f(x), the computed maximum there
  int evaluations = 0;
  bool converged = false;
  bool above_bound = false;   // g(upper) > 0: the fixed point lies above the bound
  double lo = 0.0, hi = 0.0;  // the last bracket
};

// Solves g(x) = f(x) - x = 0 on [0, upper] for a non-increasing f >= 0, from the estimate x0
// (docs/theory/roll-damping.md §11). g falls with slope <= -1, so the root is unique and |g(x)| < tolerance
// puts both x and f(x) within `tolerance` of it. The bracket [lo, hi] (g(lo) > 0 > g(hi)) is
// formed from x0 by fixed-point steps, each of which lands on the far side of the root, capped
// at `upper` so that f is never evaluated above it; the Illinois variant of regula falsi then
// closes it, with every evaluation of the budget. Every call of f leaves the states solved at its
// argument, and the solver returns right after the evaluation that converged: the last call is
// at the returned root.
RootResult fixed_point(const std::function<double(double)>& f, double x0, double upper, double tolerance,
                       int max_evaluations) {
  RootResult r;
  auto g = [&](double x) {
    ++r.evaluations;
    r.x = x;
    r.fx = f(x);
    return r.fx - x;
  };
  double lo = 0.0, hi = upper, glo = std::nan(""), ghi = std::nan("");
  double x = std::clamp(x0, 0.0, upper), gx = g(x);
  // Bracketing: f(x) bounds the root from above where x is below it, and from below where x is above.
  while (true) {
    if (std::abs(gx) < tolerance) {
      r.converged = true;
      return r;
    }
    if (gx > 0.0) {
      lo = x, glo = gx;
    } else {
      hi = x, ghi = gx;
    }
    r.lo = lo, r.hi = hi;
    if (gx > 0.0 && x >= upper) {
      r.above_bound = true;
      return r;
    }
    if (!std::isnan(glo) && !std::isnan(ghi)) break;
    if (r.evaluations >= max_evaluations) return r;
    x = std::isnan(ghi) ? std::min(r.fx, upper) : std::max(r.fx, 0.0);
    gx = g(x);
  }
  int side = 0;
  while (r.evaluations < max_evaluations) {
    x = (lo * ghi - hi * glo) / (ghi - glo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    if (!(x > lo && x < hi)) return r;  // the bracket is down to adjacent doubles
    gx = g(x);
    if (std::abs(gx) < tolerance) {
      r.converged = true;
      return r;
    }
    if (gx > 0.0) {
      lo = x, glo = gx;
      if (side == 1) ghi *= 0.5;  // Illinois: halve the retained end's value
      side = 1;
    } else {
      hi = x, ghi = gx;
      if (side == -1) glo *= 0.5;
      side = -1;
    }
    r.lo = lo, r.hi = hi;
  }
  return r;
}

std::string failure(const RootResult& root, const RollIterationOptions& options) {
  if (root.above_bound) {
    return "the roll amplitude exceeds " + degrees(options.upper_bound) +
           ", the bound of validity of the damping models (kMaxRollAmplitudeRad): linearised there, the "
           "computed maximum is " +
           degrees(root.fx);
  }
  return "did not converge in " + std::to_string(root.evaluations) + " evaluations: bracket [" +
         degrees(root.lo) + ", " + degrees(root.hi) + "], last estimate " + degrees(root.x) +
         ", computed maximum " + degrees(root.fx) + " (tolerance " + degrees(options.tolerance) + ")";
}

}  // namespace

double refined_maximum(const std::vector<double>& x, const std::vector<double>& y, std::size_t& at) {
  at = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::isfinite(y[i]) && y[i] > best) best = y[i], at = i;
  }
  if (!std::isfinite(best)) return 0.0;
  if (at == 0 || at + 1 >= y.size() || !std::isfinite(y[at - 1]) || !std::isfinite(y[at + 1])) return best;
  // Vertex of the parabola through three points with unequal spacing.
  const double x0 = x[at - 1], x1 = x[at], x2 = x[at + 1], y0 = y[at - 1], y1 = y[at], y2 = y[at + 1];
  const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1), a = (d12 - d01) / (x2 - x0);
  if (!(a < 0.0)) return best;
  const double b = d01 - a * (x0 + x1), vertex = -b / (2.0 * a);
  if (!(vertex > std::min(x0, x2) && vertex < std::max(x0, x2))) return best;
  const double peak = y1 + (vertex - x1) * (b + a * (vertex + x1));
  return std::max(best, peak);
}

RollIterationRecord iterate_roll(std::vector<WavelengthState>& states, const ViscousRollDampingModel* damping,
                                 double wave_slope, std::size_t froude_index,
                                 const RollIterationOptions& options, std::vector<std::string>& warnings) {
  RollIterationRecord record;
  std::vector<double> x, amplitude(states.size(), std::nan(""));
  // The peak is refined over the wave frequency, which is monotonic in the wavelength; the signed
  // encounter frequency is not (it turns at omega = g / (2 V cos mu) in following and quartering seas).
  for (const WavelengthState& s : states) x.push_back(s.wave.wave_frequency);

  auto damp = [&](WavelengthState& s, double phi) {
    if (!damping) {
      solve_lateral(s, 0.0);
      return;
    }
    const ViscousRollDamping d =
        damping->evaluate({s.speed, std::abs(s.wave.encounter_frequency), phi, froude_index});
    solve_lateral(s, d.total);
    s.viscous_roll_damping_per_strip = d.per_strip;
  };

  if (!damping || damping->model() == RollDampingModel::none) {
    for (std::size_t w = 0; w < states.size(); ++w) {
      if (!states[w].computed) continue;
      solve_lateral(states[w], 0.0);
      amplitude[w] = roll_amplitude(states[w], wave_slope);
    }
    std::size_t at = 0;
    record.max_roll_amplitude = refined_maximum(x, amplitude, at);
    return record;
  }

  const double start = options.initial_estimate.value_or(wave_slope);
  if (options.linearisation == RollLinearisation::smp_maximum) {
    std::size_t at = 0;
    // f(phi): the maximum actual roll amplitude with every wavelength linearised at phi.
    auto f = [&](double phi) {
      for (std::size_t w = 0; w < states.size(); ++w) {
        if (!states[w].computed) continue;
        damp(states[w], phi);
        amplitude[w] = roll_amplitude(states[w], wave_slope);
      }
      return refined_maximum(x, amplitude, at);
    };
    const RootResult root =
        fixed_point(f, start, options.upper_bound, options.tolerance, options.max_iterations);
    record.iterations = root.evaluations;
    record.converged = root.converged;
    record.max_roll_amplitude = root.fx;
    record.b44_equivalent = states.empty() ? 0.0 : states[at].viscous_roll_damping;
    if (!root.converged) warnings.push_back("roll iteration: " + failure(root, options));
    return record;
  }

  record.converged = true;
  for (std::size_t w = 0; w < states.size(); ++w) {
    if (!states[w].computed) continue;
    auto f = [&](double phi) {
      damp(states[w], phi);
      return roll_amplitude(states[w], wave_slope);
    };
    const RootResult root =
        fixed_point(f, start, options.upper_bound, options.tolerance, options.max_iterations);
    amplitude[w] = roll_amplitude(states[w], wave_slope);
    record.iterations = std::max(record.iterations, root.evaluations);
    if (!root.converged) {
      record.converged = false;
      std::ostringstream where;
      where << "per-frequency roll iteration at lambda/L = " << states[w].wavelength_ratio << ": ";
      warnings.push_back(where.str() + failure(root, options));
    }
  }
  std::size_t at = 0;
  record.max_roll_amplitude = refined_maximum(x, amplitude, at);
  record.b44_equivalent = states.empty() ? 0.0 : states[at].viscous_roll_damping;
  return record;
}

}  // namespace seasweep::engine
