#include "engine/roll/roll_iteration.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace seasweep::engine {
namespace {

std::string degrees(double rad) {
  std::ostringstream s;
  s.precision(3);
  s << rad * 180.0 / M_PI << " deg";
  return s.str();
}

struct RootResult {
  double x = 0.0;
  int evaluations = 0;
  bool converged = false;
};

// Solves g(x) = f(x) - x = 0 for a non-increasing f >= 0, from the estimate x0. Every call of f
// leaves the states solved at its argument, so the last call must be at the returned root.
RootResult fixed_point(const std::function<double(double)>& f, double x0, double tolerance, int max_evaluations) {
  RootResult r;
  auto g = [&](double x) {
    ++r.evaluations;
    return f(x) - x;
  };
  double x = std::max(x0, 0.0), gx = g(x);
  if (std::abs(gx) < tolerance) return {x, r.evaluations, true};
  // f non-increasing: f(x0) lies on the other side of the root from x0.
  double lo, glo, hi, ghi;
  if (gx > 0.0) {
    lo = x, glo = gx, hi = gx + x;
    ghi = g(hi);
  } else {
    hi = x, ghi = gx, lo = gx + x;
    glo = g(lo);
  }
  if (!(glo >= 0.0 && ghi <= 0.0)) return {x, r.evaluations, false};
  int side = 0;
  while (r.evaluations < max_evaluations) {
    if (std::abs(glo) < tolerance && std::abs(glo) <= std::abs(ghi)) {
      x = lo;
    } else if (std::abs(ghi) < tolerance) {
      x = hi;
    } else {
      x = (lo * ghi - hi * glo) / (ghi - glo);
      if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    }
    gx = g(x);
    if (std::abs(gx) < tolerance) return {x, r.evaluations, true};
    if (gx > 0.0) {
      lo = x, glo = gx;
      if (side == 1) ghi *= 0.5;  // Illinois: halve the retained end's value
      side = 1;
    } else {
      hi = x, ghi = gx;
      if (side == -1) glo *= 0.5;
      side = -1;
    }
  }
  return {x, r.evaluations, false};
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

RollIterationRecord iterate_roll(std::vector<WavelengthState>& states, const ViscousRollDampingModel* damping, double wave_slope,
                                 std::size_t froude_index, const RollIterationOptions& options, std::vector<std::string>& warnings) {
  RollIterationRecord record;
  std::vector<double> x, amplitude(states.size(), std::nan(""));
  for (const WavelengthState& s : states) x.push_back(s.wave.encounter_frequency);

  auto damp = [&](WavelengthState& s, double phi) {
    if (!damping) {
      solve_lateral(s, 0.0);
      return;
    }
    const ViscousRollDamping d = damping->evaluate({s.speed, std::abs(s.wave.encounter_frequency), phi, froude_index});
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
    const RootResult root = fixed_point(f, start, options.tolerance, options.max_iterations);
    record.iterations = root.evaluations;
    record.converged = root.converged;
    record.max_roll_amplitude = refined_maximum(x, amplitude, at);
    record.b44_equivalent = states.empty() ? 0.0 : states[at].viscous_roll_damping;
    if (!root.converged) {
      warnings.push_back("roll iteration did not converge in " + std::to_string(root.evaluations) +
                         " evaluations: last estimate " + degrees(root.x) + ", computed maximum " +
                         degrees(record.max_roll_amplitude) + " (tolerance " + degrees(options.tolerance) + ")");
    }
    return record;
  }

  record.converged = true;
  for (std::size_t w = 0; w < states.size(); ++w) {
    if (!states[w].computed) continue;
    auto f = [&](double phi) {
      damp(states[w], phi);
      return roll_amplitude(states[w], wave_slope);
    };
    const RootResult root = fixed_point(f, start, options.tolerance, options.max_iterations);
    amplitude[w] = roll_amplitude(states[w], wave_slope);
    record.iterations = std::max(record.iterations, root.evaluations);
    if (!root.converged) {
      record.converged = false;
      warnings.push_back("per-frequency roll iteration did not converge at lambda/L = " + std::to_string(states[w].wavelength_ratio));
    }
  }
  std::size_t at = 0;
  record.max_roll_amplitude = refined_maximum(x, amplitude, at);
  record.b44_equivalent = states.empty() ? 0.0 : states[at].viscous_roll_damping;
  return record;
}

}  // namespace seasweep::engine
