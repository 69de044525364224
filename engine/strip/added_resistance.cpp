#include "engine/strip/added_resistance.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "engine/errors.hpp"
#include "engine/hull/section_shape.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

cd velocity_at(const StripRelativeVelocity& v, double kappa, double x) {
  return v.wave * std::exp(cd(0.0, -kappa * x)) + v.constant + v.slope * x;
}

// int |v|^2 dx over the strip, exact: |C|^2 l + int |D + E x|^2 + 2 Re{C int e^{-i kappa x} conj(D + E x)}.
double squared_integral(const StripRelativeVelocity& v, const StripSpan& span, double kappa) {
  const WavePhaseIntegrals e = wave_phase_integrals(span, kappa);
  const double polynomial = std::norm(v.constant) * span.moment0() +
                            2.0 * std::real(v.constant * std::conj(v.slope)) * span.moment1() +
                            std::norm(v.slope) * span.moment2();
  const double cross = 2.0 * std::real(v.wave * (std::conj(v.constant) * e.e0 + std::conj(v.slope) * e.e1));
  return std::norm(v.wave) * span.length() + polynomial + cross;
}

}  // namespace

double sectional_damping_power(const SectionalDampingInput& in,
                               const std::vector<StripRelativeVelocity>& velocity) {
  const std::size_t n = in.spans.size();
  if (in.a33.size() != n || in.b33.size() != n || velocity.size() != n) {
    throw ModelError("added resistance", "needs a33, b33 and the relative velocity for each of the " +
                                             std::to_string(n) + " strips");
  }
  double sum = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    const StripSpan& span = in.spans[s];
    sum += in.b33[s] * squared_integral(velocity[s], span, in.kappa);
    // V int (da33/dx) |v|^2 dx: a33 rises by a33[s] at the strip's forward end and falls by it at
    // its aft end, except at a transom, where the flow separates (docs/theory/added-resistance.md §2).
    sum += in.speed * in.a33[s] * std::norm(velocity_at(velocity[s], in.kappa, span.x_begin));
    if (!(in.transom_strip && *in.transom_strip == s)) {
      sum -= in.speed * in.a33[s] * std::norm(velocity_at(velocity[s], in.kappa, span.x_end));
    }
  }
  return 0.5 * sum;
}

std::vector<StripRelativeVelocity> relative_vertical_velocity(const WavelengthState& state,
                                                              const StripModel& model,
                                                              const std::vector<double>& mean_drafts) {
  if (mean_drafts.size() != model.spans.size()) {
    throw ModelError("added resistance",
                     "needs a mean draft for each of the " + std::to_string(model.spans.size()) + " strips");
  }
  const double w = state.wave.encounter_frequency, k = state.wave.wavenumber;
  const cd heave = state.eta(2), pitch = state.eta(4);
  // Body: (i omega_e + V d/dx)(eta3 - x eta5) = i omega_e eta3 - V eta5 - i omega_e eta5 x.
  const cd constant = -(cd(0.0, w) * heave - state.speed * pitch);
  const cd slope = cd(0.0, w) * pitch;
  std::vector<StripRelativeVelocity> out;
  for (std::size_t s = 0; s < model.spans.size(); ++s) {
    // Water: (i omega_e + V d/dx) zeta* = i omega_0 zeta* (the orbital velocity, absolute frequency).
    const cd wave = cd(0.0, state.wave.wave_frequency) * std::exp(-k * mean_drafts[s]);
    out.push_back({wave, constant, slope});
  }
  return out;
}

std::vector<double> sectional_mean_drafts(const Hull& hull) {
  std::vector<double> out;
  for (const Strip& s : hull.strips()) {
    const Station& st = hull.stations()[s.station];
    const SectionProperties p = section_properties(st.offsets, st.kind);
    out.push_back(p.half_beam > 0.0 ? p.area / (2.0 * p.half_beam) : -p.centroid_z);
  }
  return out;
}

AddedResistance gerritsma_beukelman(const WavelengthState& state, const StripModel& model,
                                    const std::vector<double>& mean_drafts) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  // k_x = -k cos(mu) >= 0 from head to beam seas; the method does not cover following seas.
  const double kappa = state.wave.kx;
  // Only heave and pitch enter: a condition whose roll iteration failed keeps them (roll_not_converged).
  const bool vertical_finite = std::isfinite(std::abs(state.eta(2))) && std::isfinite(std::abs(state.eta(4)));
  if (!state.computed || !vertical_finite || kappa < 0.0) return {nan, nan, nan};
  SectionalDampingInput in{model.spans, {}, {}, state.speed, kappa, model.transom_strip};
  for (const SectionState& sec : state.sections) {
    in.a33.push_back(sec.coefficients.a33);
    in.b33.push_back(sec.coefficients.b33);
  }
  const double power = sectional_damping_power(in, relative_vertical_velocity(state, model, mean_drafts));
  // Energy radiated per encounter period 2 pi P / omega_e = work R_aw lambda / (-cos mu).
  const double force = kappa * power / state.wave.encounter_frequency;
  const double scale = model.density * model.gravity * model.beam * model.beam / model.lpp;
  return {force, force / scale, power};
}

}  // namespace seasweep::engine
