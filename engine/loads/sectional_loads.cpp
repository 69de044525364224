#include "engine/loads/sectional_loads.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "engine/errors.hpp"
#include "engine/hull/section_shape.hpp"
#include "engine/loads/sectional_excitation.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// A lever function l(xi) = c0 + c1 xi of docs/theory/sea-loads.md §4.
struct Lever {
  double c0 = 0.0, c1 = 0.0;
  double at(double x) const { return c0 + c1 * x; }
};

// A sectional quantity linear in xi along a strip, g0 + g1 xi (G_J of docs/theory/sea-loads.md §3).
struct Linear {
  cd g0, g1;
  cd at(double x) const { return g0 + g1 * x; }
};

// int_strip l(xi) (g0 + g1 xi) dxi, exact for the uniform cylinder.
cd lever_integral(const Lever& l, const Linear& g, const StripSpan& s) {
  return l.c0 * g.g0 * s.moment0() + (l.c0 * g.g1 + l.c1 * g.g0) * s.moment1() + l.c1 * g.g1 * s.moment2();
}

// Everything of one strip that does not depend on the cut.
struct StripTerms {
  StripSpan span;
  double station_x = 0.0;  // program frame: where the strip's section lies
  Linear g2, g3, g4;  // G_J = sum_k Pi_JK p_k eta_k (docs/theory/sea-loads.md §3), J = sway, heave, roll
  cd d2, d3, d4;      // D_J at x = 0 (times exp(-i k_x x))
  cd e2, e3, e4;      // f^FK_J + D_J at x = 0
  WavePhaseIntegrals phase;  // int xi^n exp(-i k_x xi) dxi over the strip, once per wavelength (issue #17)
  Linear restoring3;         // -f^S_3 = rho g B (eta3 - xi eta5)
  cd restoring4;             // -f^S_4 from the buoyancy: rho g (B^3/12 + A z_b) eta4
  cd restoring5;             // buoyancy part of -f^S_5,extra: rho g A z_b eta5
  cd viscous4;               // + i omega b44v(strip) eta4: minus the viscous roll moment
};

struct Context {
  const StripModel& model;
  const WavelengthState& state;
  const std::vector<SectionMass>& masses;
  std::vector<StripTerms> strips;
  cd iw;
  double kx = 0.0;
  double diffraction_speed =
      1.0;  // 1: STF's diffraction speed terms, 0: none (ModelOptions::diffraction_speed_terms)
  double volume_term = 0.0;  // 1: C55 has rho g V zB - M g zG (ModelOptions)
  // Prefix sums over the strips 0..s of strip_share at x0 = 0 and of its x0-derivative.
  std::vector<LoadVector> sum_constant, sum_slope;
};

// One strip's share of the integrals of the loads at a cut (docs/theory/sea-loads.md §4, boxed), with the
// bending levers b5 and b6 and, where `constant` is 1, the terms that hold no lever. The share is
// linear in the levers' coefficients, and the levers at a cut x0 are {x0, -1} and {-x0, 1}: so the
// share is share({0, -1}, {0, 1}, 1) + x0 share({1, 0}, {-1, 0}, 0), and the strips' sums are prefix
// sums, one pass over the strips per wavelength instead of one per cut (issue #17).
LoadVector strip_share(const Context& c, const StripTerms& t, const Lever& bending5, const Lever& bending6,
                       double constant) {
  const double inflow = c.state.speed;  // W_x = +V in the program frame (docs/theory/strip-theory.md §1)
  const cd iw = c.iw;
  const Lever shear{constant, 0.0};
  const WavePhaseIntegrals& e = t.phase;
  const auto phase = [&](const Lever& l) { return l.c0 * e.e0 + l.c1 * e.e1; };  // int l exp(-i k_x xi)
  LoadVector v = LoadVector::Zero();
  // STF70 eqs. 65-66, 70-74: vertical shear and bending from the heave force density.
  v(kVerticalShear) = -iw * lever_integral(shear, t.g3, t.span) +
                      lever_integral(shear, t.restoring3, t.span) - t.e3 * phase(shear);
  v(kVerticalBending) =
      -iw * lever_integral(bending5, t.g3, t.span) + lever_integral(bending5, t.restoring3, t.span) -
      t.e3 * phase(bending5) +
      inflow * bending5.c1 *
          (t.g3.g0 * t.span.moment0() + t.g3.g1 * t.span.moment1() + c.diffraction_speed * t.d3 * e.e0 / iw);
  // The tilted buoyancy, only where C55 has the volume term (ModelOptions), so that the loads close. STF's V5
  // has no moments of longitudinal forces (STF70 eq. 68, docs/theory/sea-loads.md §2).
  v(kVerticalBending) += constant * c.volume_term * t.restoring5 * t.span.length();
  // STF70 eqs. 67-69: horizontal shear, torsion and horizontal bending.
  v(kHorizontalShear) = -iw * lever_integral(shear, t.g2, t.span) - t.e2 * phase(shear);
  v(kTorsion) = -iw * lever_integral(shear, t.g4, t.span) - t.e4 * phase(shear) +
                constant * (t.restoring4 * t.span.length() + t.viscous4);
  v(kHorizontalBending) =
      -iw * lever_integral(bending6, t.g2, t.span) - t.e2 * phase(bending6) +
      inflow * bending6.c1 *
          (t.g2.g0 * t.span.moment0() + t.g2.g1 * t.span.moment1() + c.diffraction_speed * t.d2 * e.e0 / iw);
  return v;
}

// The loads on the strips [0, last] and the masses forward of x0 (all of them for the whole ship),
// moments about (x0, 0, 0) (docs/theory/sea-loads.md §4, boxed):
//   V = int l [inertia - i w G - f^S - f^FK - D] + W int l' Q - W l(x0) Q(x0) - S l(x_T) Q_T(x_T),
// Q = G + D / (i w) (G alone in the first two speed terms for DiffractionSpeedTerms::none,
// docs/theory/sea-loads.md §9). The cut-end term is taken at an interior cut; the transom term where the
// equations of motion have it and it lies forward of the cut (at the cut it is the cut-end term).
LoadVector forward_part(const Context& c, std::size_t last, double x0, bool whole_ship) {
  const Vector6cd& eta = c.state.eta;
  const double omega = c.state.wave.encounter_frequency, w2 = omega * omega, g = c.model.gravity;
  const double inflow = c.state.speed;  // W_x = +V in the program frame (docs/theory/strip-theory.md §1)
  const cd iw = c.iw;
  const Lever shear{1.0, 0.0}, bending5{x0, -1.0}, bending6{-x0, 1.0};
  LoadVector v = c.sum_constant[last] + x0 * c.sum_slope[last];

  // Q_J = G_J + D_J / (i omega) of strip s evaluated at x (docs/theory/sea-loads.md §7).
  struct Momentum {
    cd q2, q3, q4;
  };
  const auto momentum = [&](std::size_t s, double x, double diffraction = 1.0) {
    const StripTerms& t = c.strips[s];
    const cd ph = diffraction * std::exp(cd(0.0, -c.kx * x)) / iw;
    return Momentum{t.g2.at(x) + t.d2 * ph, t.g3.at(x) + t.d3 * ph, t.g4.at(x) + t.d4 * ph};
  };
  // End terms -W l(x_e) Q(x_e); l(x_e) = 0 for the moments at the cut.
  const auto end_term = [&](const Momentum& q, double xe, double speed) {
    v(kVerticalShear) -= speed * shear.at(xe) * q.q3;
    v(kVerticalBending) -= speed * bending5.at(xe) * q.q3;
    v(kHorizontalShear) -= speed * shear.at(xe) * q.q2;
    v(kTorsion) -= speed * shear.at(xe) * q.q4;
    v(kHorizontalBending) -= speed * bending6.at(xe) * q.q2;
  };
  const auto& ts = c.model.transom_strip;
  if (!whole_ship) {
    // STF70 eqs. 73-74: (U / i omega) h_j at xi = x, with Q at the cut interpolated linearly between the
    // stations of the two strips that meet there (docs/theory/sea-loads.md §7); each strip's explicit
    // xi-dependence (the p_k factors and the wave phase) is evaluated at the cut. A cut at the transom takes
    // the transom strip's own value, as the equations of motion do.
    if (ts && *ts == last) {
      end_term(momentum(last, x0, c.diffraction_speed), x0, inflow);
    } else {
      const double xa = c.strips[last].station_x, xb = c.strips[last + 1].station_x;
      const double w = (x0 - xa) / (xb - xa);
      const Momentum a = momentum(last, x0, c.diffraction_speed),
                     b = momentum(last + 1, x0, c.diffraction_speed);
      end_term({(1.0 - w) * a.q2 + w * b.q2, (1.0 - w) * a.q3 + w * b.q3, (1.0 - w) * a.q4 + w * b.q4}, x0,
               inflow);
    }
  }
  if (ts && *ts <= last && (whole_ship || *ts < last)) {
    end_term(momentum(*ts, c.model.transom_x), c.model.transom_x, std::abs(inflow));  // IEND = 1
  }

  // Inertia and weight of the point masses (docs/theory/sea-loads.md §3); moments about (x0, 0, 0).
  const double origin = c.model.hydrostatics.origin_from_fp;
  for (const SectionMass& m : c.masses) {
    const double xi = m.x_from_fp - origin, z = m.z;
    if (!whole_ship && !(xi < x0)) continue;
    const double rr2 = m.roll_radius * m.roll_radius, ry2 = m.yaw_radius * m.yaw_radius;
    const cd u2 = -w2 * (eta(1) + xi * eta(5) - z * eta(3));
    const cd u3 = -w2 * (eta(2) - xi * eta(4));
    v(kVerticalShear) += m.mass * u3;
    v(kVerticalBending) += bending5.at(xi) * m.mass * u3 - w2 * m.mass * (rr2 - ry2) * eta(4) -
                           c.volume_term * m.mass * g * z * eta(4);
    v(kHorizontalShear) += m.mass * u2;
    v(kTorsion) += -z * m.mass * u2 - w2 * m.mass * rr2 * eta(3) - m.mass * g * z * eta(3);
    v(kHorizontalBending) += bending6.at(xi) * m.mass * u2 - w2 * m.mass * ry2 * eta(5);
  }
  return v;
}

cd sectional_force(double a, double b, double omega) { return cd(-b, -omega * a); }  // Pi = -i omega a - b

}  // namespace

double diffraction_speed_factor(const IncidentWave& wave) {
  return std::abs(wave.wave_frequency / wave.encounter_frequency);
}

const std::vector<SectionMass>& require_sectional_mass(const ShipModel& ship) {
  const auto* masses = std::get_if<std::vector<SectionMass>>(&ship.mass);
  if (!masses || masses->empty()) {
    throw ModelError(
        "sectional mass",
        "the sea loads (ML = 2) need the sectional mass distribution (Data Card Sets 10-14, IT = 0); "
        "this ship gives its mass for the whole ship only (Data Card Set 9)");
  }
  return *masses;
}

SectionalLoads sectional_loads(const StripModel& model, const Hull& hull, const SectionTable& table,
                               const std::vector<SectionMass>& masses, const WavelengthState& state,
                               const LoadOptions& options) {
  if (masses.empty())
    throw ModelError("sectional mass", "the sea loads need at least one sectional mass point");
  if (hull.strips().size() != model.spans.size())
    throw ModelError("strips", "the hull and the strip model have different strips");
  SectionalLoads out;
  const double origin = model.hydrostatics.origin_from_fp;
  for (double x : hull.cuts_from_fp()) out.cut_x.push_back(x - origin);
  const std::size_t ns = model.spans.size();
  if (!state.computed) {
    const cd nan(std::nan(""), std::nan(""));
    out.cuts.assign(out.cut_x.size(), LoadVector::Constant(nan));
    out.aft_end.setConstant(nan);
    return out;
  }
  if (state.sections.size() != ns) throw ModelError("section states", "one per strip is needed");

  const double omega = state.wave.encounter_frequency, rho_g = model.density * model.gravity;
  const cd iw(0.0, omega), speed_term = state.speed / iw;  // W_x / (i omega)
  const Vector6cd& eta = state.eta;
  // The forces the equations of motion integrated; a state assembled elsewhere gets them computed.
  std::vector<SectionalExcitation> computed;
  if (state.excitation.sections.size() != ns)
    computed = sectional_excitation(table, state.sections, state.wave, model.density, model.gravity);
  const std::vector<SectionalExcitation>& excitation =
      computed.empty() ? state.excitation.sections : computed;
  // Viscous roll damping per strip; a total without a split (SMP's option 2) is spread by length.
  std::vector<double> viscous = state.viscous_roll_damping_per_strip;
  if (viscous.size() != ns) {
    double length = 0.0;
    for (const StripSpan& s : model.spans) length += s.length();
    viscous.assign(ns, 0.0);
    for (std::size_t s = 0; s < ns; ++s)
      viscous[s] = state.viscous_roll_damping * model.spans[s].length() / length;
  }

  Context c{model,
            state,
            masses,
            std::vector<StripTerms>(ns),
            iw,
            state.wave.kx,
            model.options.diffraction_speed_terms == DiffractionSpeedTerms::stf ? 1.0 : 0.0,
            model.options.pitch_restoring_volume_term ? 1.0 : 0.0,
            {},
            {}};
  for (std::size_t s = 0; s < ns; ++s) {
    const SectionCoefficients& k = state.sections[s].coefficients;
    const Station& station = hull.stations()[hull.strips()[s].station];
    const SectionProperties p = section_properties(station.offsets, station.kind);
    const double beam = 2.0 * p.half_beam;
    const cd pi22 = sectional_force(k.a22, k.b22, omega), pi24 = sectional_force(k.a24, k.b24, omega);
    const cd pi42 = sectional_force(k.a42, k.b42, omega), pi44 = sectional_force(k.a44, k.b44, omega);
    const cd pi33 = sectional_force(k.a33, k.b33, omega);
    StripTerms& t = c.strips[s];
    t.span = model.spans[s];
    t.station_x = station.x_from_fp - origin;
    t.phase = wave_phase_integrals(t.span, c.kx);
    // p5 = -xi - W/(i w), p6 = xi + W/(i w) (docs/theory/strip-theory.md §3).
    t.g3 = {pi33 * (eta(2) - speed_term * eta(4)), -pi33 * eta(4)};
    t.g2 = {pi22 * (eta(1) + speed_term * eta(5)) + pi24 * eta(3), pi22 * eta(5)};
    t.g4 = {pi42 * (eta(1) + speed_term * eta(5)) + pi44 * eta(3), pi42 * eta(5)};
    const SectionalExcitation& x = excitation[s];
    t.d2 = x.diffraction_sway, t.d3 = x.diffraction_heave, t.d4 = x.diffraction_roll;
    t.e2 = x.froude_krylov_sway + t.d2, t.e3 = x.froude_krylov_heave + t.d3,
    t.e4 = x.froude_krylov_roll + t.d4;
    // docs/theory/sea-loads.md §3: restoring densities that sum to C33, C35, C44 and C55 of the model.
    t.restoring3 = {rho_g * beam * eta(2), -rho_g * beam * eta(4)};
    t.restoring4 = rho_g * (beam * beam * beam / 12.0 + p.area * p.centroid_z) * eta(3);
    t.restoring5 = rho_g * p.area * p.centroid_z * eta(4);
    t.viscous4 = iw * viscous[s] * eta(3);
  }

  LoadVector constant = LoadVector::Zero(), slope = LoadVector::Zero();
  for (std::size_t s = 0; s < ns; ++s) {
    constant += strip_share(c, c.strips[s], {0.0, -1.0}, {0.0, 1.0}, 1.0);
    slope += strip_share(c, c.strips[s], {1.0, 0.0}, {-1.0, 0.0}, 0.0);
    c.sum_constant.push_back(constant);
    c.sum_slope.push_back(slope);
  }
  for (std::size_t i = 0; i < out.cut_x.size(); ++i)
    out.cuts.push_back(forward_part(c, i, out.cut_x[i], false));
  out.aft_end = forward_part(c, ns - 1, model.spans.back().x_end, true);
  if (options.torsion_axis_z != 0.0) {
    for (LoadVector& v : out.cuts) v(kTorsion) += options.torsion_axis_z * v(kHorizontalShear);
    out.aft_end(kTorsion) += options.torsion_axis_z * out.aft_end(kHorizontalShear);
  }
  return out;
}

double closure_residual(const SectionalLoads& loads) {
  double shear = 0.0, moment = 0.0;
  for (const LoadVector& v : loads.cuts) {
    shear = std::max({shear, std::abs(v(kHorizontalShear)), std::abs(v(kVerticalShear))});
    moment = std::max(
        {moment, std::abs(v(kTorsion)), std::abs(v(kVerticalBending)), std::abs(v(kHorizontalBending))});
  }
  const LoadVector& a = loads.aft_end;
  const double shear_residual = std::max(std::abs(a(kHorizontalShear)), std::abs(a(kVerticalShear)));
  const double moment_residual =
      std::max({std::abs(a(kTorsion)), std::abs(a(kVerticalBending)), std::abs(a(kHorizontalBending))});
  return std::max(shear > 0.0 ? shear_residual / shear : shear_residual,
                  moment > 0.0 ? moment_residual / moment : moment_residual);
}

}  // namespace seasweep::engine
