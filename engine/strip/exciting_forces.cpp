#include "engine/strip/exciting_forces.hpp"

#include <cmath>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// Below |kz| = 1e-3, e^{kz} - 1 from e^{kz} keeps fewer than 13 digits: expm1 there.
constexpr double kExpm1Below = 1e-3;

// height_kernel(u) given e^u.
double height_kernel_with(double u, double exp_u) {
  if (std::abs(u) < 0.1) {  // 8 terms: error below 1e-17
    double sum = 0.0, power = 1.0, factorial = 2.0;
    for (int m = 2; m < 10; ++m) {
      sum += (m - 1) * power / factorial;
      power *= u;
      factorial *= m + 1;
    }
    return sum;
  }
  return (exp_u * (u - 1.0) + 1.0) / (u * u);
}

struct Lever {
  double c0, c1;
  double at(double x) const { return c0 + c1 * x; }
};
// w_j for modes 1..6: surge and the three sectional modes act as themselves; pitch -x, yaw x.
constexpr Lever kLever[6] = {{1, 0}, {1, 0}, {1, 0}, {1, 0}, {0, -1}, {0, 1}};
constexpr int kSectionMode[6] = {1, 2, 3, 4, 3, 2};

}  // namespace

WaveExcitation wave_excitation(const WaveExcitationInput& in) {
  const IncidentWave& wave = in.wave;
  if (wave.encounter_frequency == 0.0)
    throw NumericalError("wave_excitation: the encounter frequency is zero");
  const cd iw(0.0, wave.encounter_frequency);
  WaveExcitation out;
  out.sections.reserve(in.strips.size());
  cd transom_d[6] = {};
  for (std::size_t s = 0; s < in.strips.size(); ++s) {
    const StripWaveSection& strip = in.strips[s];
    const SectionalExcitation x = sectional_wave_force(strip, wave, in.density, in.gravity);
    out.sections.push_back(x);
    const cd fk_mode[5] = {x.froude_krylov_surge, x.froude_krylov_sway, x.froude_krylov_heave,
                           x.froude_krylov_roll, 0.0};
    // The pitch moment z n1 of the surge pressure, i k_x rho g int z p_I dV (Gauss's theorem, as for
    // F1), a model switch (docs/theory/model-switches.md): STF70 eq. 19 leaves it out; with it the
    // surge-pitch inertia M15 = M zG does not break wave following in long waves
    // (docs/theory/strip-theory.md).
    const cd fk_pitch_surge = in.surge_pressure_pitch_moment ? x.froude_krylov_pitch_surge : cd(0.0);
    const cd d_mode[5] = {0.0, x.diffraction_sway, x.diffraction_heave, x.diffraction_roll, 0.0};
    const WavePhaseIntegrals e = wave_phase_integrals(strip.span, wave.kx);
    for (int j = 0; j < 6; ++j) {
      const int jj = kSectionMode[j];
      const Lever& w = kLever[j];
      const cd lever_integral = w.c0 * e.e0 + w.c1 * e.e1;  // int w_j exp(-i k_x x) dx
      out.froude_krylov(j) += fk_mode[jj - 1] * lever_integral;
      if (j == 4) out.froude_krylov(j) += fk_pitch_surge * e.e0;
      if (j == 0) continue;
      // F^D_j = int w_j D_J dx - W_x int w_j' D_J/(i omega) dx + |W_x| [w_j D_J/(i omega)]_{x_A}
      // (docs/theory/strip-theory.md §4)
      out.diffraction(j) += d_mode[jj - 1] * (lever_integral - in.inflow_speed * w.c1 * e.e0 / iw);
      if (in.transom_strip && *in.transom_strip == s) transom_d[j] = d_mode[jj - 1];
    }
  }
  if (in.transom_strip) {
    const cd phase = std::exp(cd(0.0, -wave.kx * in.transom_x));
    for (int j = 1; j < 6; ++j) {
      out.diffraction(j) +=
          std::abs(in.inflow_speed) * kLever[j].at(in.transom_x) * transom_d[j] * phase / iw;
    }
  }
  return out;
}

double height_kernel(double u) { return height_kernel_with(u, std::exp(u)); }

SectionalExcitation sectional_wave_force(const StripWaveSection& strip, const IncidentWave& wave,
                                         double density, double gravity) {
  const std::vector<Panel>& panels = *strip.panels;
  const double k = wave.wavenumber, ky = wave.ky, rho_g = density * gravity;
  const double ratio = k > 0.0 ? ky / k : 0.0;
  const bool oblique = ky != 0.0;  // head and following seas: cos(k_y y) = 1, sin(k_y y) = 0
  cd sway, heave, roll, d_sway, d_heave, d_roll;
  double area_weight = 0.0, area_height_weight = 0.0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    // The incident-wave factors at the midpoint and of the Gauss nodes' offset from it: the nodes'
    // by the addition theorems, two exp and two sincos per panel (issue #17).
    const double offset = 0.5 * kPanelGaussNode * p.length;
    const double e_mid = std::exp(k * p.mid.z), e_step = std::exp(k * offset * p.tangent.z);
    double c_mid = 1.0, s_mid = 0.0, c_step = 1.0, s_step = 0.0;
    if (oblique) {
      c_mid = std::cos(ky * p.mid.y), s_mid = std::sin(ky * p.mid.y);
      c_step = std::cos(ky * offset * p.tangent.y), s_step = std::sin(ky * offset * p.tangent.y);
    }
    // docs/theory/strip-theory.md §4: f^FK_J = -rho g int_C n_J e^{kz} e^{-i k_y y} dl, both sides, by the
    // two-point Gauss rule.
    for (const double side : {-1.0, 1.0}) {
      const double y = p.mid.y + side * offset * p.tangent.y;
      const double z = p.mid.z + side * offset * p.tangent.z;
      const double dl = 0.5 * p.length, decay = side > 0.0 ? e_mid * e_step : e_mid / e_step;
      const double c = c_mid * c_step - side * s_mid * s_step, sn = s_mid * c_step + side * c_mid * s_step;
      const double n4 = y * p.normal.z - z * p.normal.y;  // n4 = y n3 - z n2 (roll about O)
      // Starboard plus the mirrored port point (-y, z) with normal (-n_y, n_z).
      heave += 2.0 * p.normal.z * c * decay * dl;
      sway += cd(0.0, -2.0) * p.normal.y * sn * decay * dl;
      roll += cd(0.0, -2.0) * n4 * sn * decay * dl;
      // Gauss's theorem with F = cos(k_y y) (e^{kz} - 1)/k, which vanishes on the waterline
      // (docs/theory/strip-theory.md §7).
      const double kz = k * z;
      const double f_z = k > 0.0 ? (std::abs(kz) < kExpm1Below ? std::expm1(kz) : decay - 1.0) / k : z;
      area_weight += 2.0 * c * f_z * p.normal.z * dl;
      // Likewise with F = z^2 (e^{kz}(kz - 1) + 1)/(kz)^2, whose z-derivative is z e^{kz}.
      area_height_weight += 2.0 * c * z * z * height_kernel_with(kz, decay) * p.normal.z * dl;
    }
    // docs/theory/strip-theory.md §4: D_J = rho omega omega_0 int psi_J (n3 - i (k_y/k) n2) e^{kz} e^{-i k_y
    // y} dl, both sides, with psi(port) = eps psi(starboard), at the panel midpoints.
    const double w = e_mid * p.length;
    const Eigen::Index ii = static_cast<Eigen::Index>(i);
    d_heave += (*strip.psi_heave)(ii) * (2.0 * p.normal.z * c_mid - 2.0 * ratio * p.normal.y * s_mid) * w;
    const cd odd = cd(0.0, -2.0) * (p.normal.z * s_mid + ratio * p.normal.y * c_mid) * w;
    d_sway += (*strip.psi_sway)(ii)*odd;
    d_roll += (*strip.psi_roll)(ii)*odd;
  }
  const double diffraction_scale = density * wave.encounter_frequency * wave.wave_frequency;
  SectionalExcitation e;
  e.froude_krylov_surge = cd(0.0, wave.kx) * rho_g * area_weight;
  e.froude_krylov_sway = -rho_g * sway;
  e.froude_krylov_heave = -rho_g * heave;
  e.froude_krylov_roll = -rho_g * roll;
  e.froude_krylov_pitch_surge = cd(0.0, wave.kx) * rho_g * area_height_weight;
  e.diffraction_sway = diffraction_scale * d_sway;
  e.diffraction_heave = diffraction_scale * d_heave;
  e.diffraction_roll = diffraction_scale * d_roll;
  return e;
}

}  // namespace seasweep::engine
