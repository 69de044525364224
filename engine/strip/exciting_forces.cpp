#include "engine/strip/exciting_forces.hpp"

#include <cmath>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// Sectional Froude-Krylov integrals over both sides of the contour, per unit rho g zeta_a, and the
// section's area integral of exp(kz) cos(k_y y) for the surge force.
struct SectionalFroudeKrylov {
  cd sway, heave, roll;
  double area_weight = 0.0;        // int e^{kz} cos(k_y y) dA
  double area_height_weight = 0.0;  // int z e^{kz} cos(k_y y) dA
};

SectionalFroudeKrylov froude_krylov_section(const std::vector<Panel>& panels, double k, double ky) {
  SectionalFroudeKrylov f;
  for (const Panel& p : panels) {
    for (double node : {-kPanelGaussNode, kPanelGaussNode}) {
      const double y = p.mid.y + 0.5 * node * p.length * p.tangent.y;
      const double z = p.mid.z + 0.5 * node * p.length * p.tangent.z;
      const double dl = 0.5 * p.length, decay = std::exp(k * z);
      const double c = std::cos(ky * y), s = std::sin(ky * y);
      const double n4 = y * p.normal.z - z * p.normal.y;  // n4 = y n3 - z n2 (roll about O)
      // Starboard plus the mirrored port point (-y, z) with normal (-n_y, n_z).
      f.heave += 2.0 * p.normal.z * c * decay * dl;
      f.sway += cd(0.0, -2.0) * p.normal.y * s * decay * dl;
      f.roll += cd(0.0, -2.0) * n4 * s * decay * dl;
      // Gauss's theorem with F = cos(k_y y) (e^{kz} - 1)/k, which vanishes on the waterline (docs/theory/strip-theory.md §7).
      const double f_z = k > 0.0 ? std::expm1(k * z) / k : z;
      f.area_weight += 2.0 * c * f_z * p.normal.z * dl;
      // Likewise with F = z^2 (e^{kz}(kz - 1) + 1)/(kz)^2, whose z-derivative is z e^{kz}.
      f.area_height_weight += 2.0 * c * z * z * height_kernel(k * z) * p.normal.z * dl;
    }
  }
  return f;
}

// Sectional diffraction integrals per unit rho omega omega_0 zeta_a: both sides of
// int psi_J (n3 - i (k_y/k) n2) e^{kz} e^{-i k_y y} dl, with psi(port) = eps psi(starboard).
void diffraction_section(const StripWaveSection& s, double k, double ky, cd& sway, cd& heave, cd& roll) {
  const std::vector<Panel>& panels = *s.panels;
  const double ratio = k > 0.0 ? ky / k : 0.0;
  sway = heave = roll = 0.0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    const double w = std::exp(k * p.mid.z) * p.length;
    const double c = std::cos(ky * p.mid.y), sn = std::sin(ky * p.mid.y);
    heave += (*s.psi_heave)(i) * (2.0 * p.normal.z * c - 2.0 * ratio * p.normal.y * sn) * w;
    const cd odd = cd(0.0, -2.0) * (p.normal.z * sn + ratio * p.normal.y * c) * w;
    sway += (*s.psi_sway)(i) * odd;
    roll += (*s.psi_roll)(i) * odd;
  }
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
  if (wave.encounter_frequency == 0.0) throw NumericalError("wave_excitation: the encounter frequency is zero");
  const cd iw(0.0, wave.encounter_frequency);
  const double rho_g = in.density * in.gravity;
  const double diffraction_scale = in.density * wave.encounter_frequency * wave.wave_frequency;

  WaveExcitation out;
  cd transom_d[6] = {};
  for (std::size_t s = 0; s < in.strips.size(); ++s) {
    const StripWaveSection& strip = in.strips[s];
    const SectionalFroudeKrylov fk = froude_krylov_section(*strip.panels, wave.wavenumber, wave.ky);
    cd d_sway, d_heave, d_roll;
    diffraction_section(strip, wave.wavenumber, wave.ky, d_sway, d_heave, d_roll);
    // f^FK_J = -rho g zeta_a int n_J e^{kz} e^{-i k_y y} dl; D_J = rho omega omega_0 zeta_a int psi_J (...) dl.
    const cd fk_mode[5] = {cd(0.0, wave.kx) * rho_g * fk.area_weight, -rho_g * fk.sway, -rho_g * fk.heave, -rho_g * fk.roll, 0.0};
    // The pitch moment z n1 of the surge pressure, i k_x rho g int z p_I dV (Gauss's theorem, as for
    // F1), a model switch (docs/theory/model-switches.md): STF70 eq. 19 leaves it out; with it the
    // surge-pitch inertia M15 = M zG does not break wave following in long waves (docs/theory/strip-theory.md).
    const cd fk_pitch_surge =
        in.surge_pressure_pitch_moment ? cd(0.0, wave.kx) * rho_g * fk.area_height_weight : cd(0.0);
    const cd d_mode[5] = {0.0, diffraction_scale * d_sway, diffraction_scale * d_heave, diffraction_scale * d_roll, 0.0};
    const WavePhaseIntegrals e = wave_phase_integrals(strip.span, wave.kx);
    for (int j = 0; j < 6; ++j) {
      const int jj = kSectionMode[j];
      const Lever& w = kLever[j];
      const cd lever_integral = w.c0 * e.e0 + w.c1 * e.e1;  // int w_j exp(-i k_x x) dx
      out.froude_krylov(j) += fk_mode[jj - 1] * lever_integral;
      if (j == 4) out.froude_krylov(j) += fk_pitch_surge * e.e0;
      if (j == 0) continue;
      // F^D_j = int w_j D_J dx - W_x int w_j' D_J/(i omega) dx + |W_x| [w_j D_J/(i omega)]_{x_A} (docs/theory/strip-theory.md §4)
      out.diffraction(j) += d_mode[jj - 1] * (lever_integral - in.inflow_speed * w.c1 * e.e0 / iw);
      if (in.transom_strip && *in.transom_strip == s) transom_d[j] = d_mode[jj - 1];
    }
  }
  if (in.transom_strip) {
    const cd phase = std::exp(cd(0.0, -wave.kx * in.transom_x));
    for (int j = 1; j < 6; ++j) {
      out.diffraction(j) += std::abs(in.inflow_speed) * kLever[j].at(in.transom_x) * transom_d[j] * phase / iw;
    }
  }
  return out;
}

double height_kernel(double u) {
  if (std::abs(u) < 0.1) {  // 8 terms: error below 1e-17
    double sum = 0.0, power = 1.0, factorial = 2.0;
    for (int m = 2; m < 10; ++m) {
      sum += (m - 1) * power / factorial;
      power *= u;
      factorial *= m + 1;
    }
    return sum;
  }
  return (std::exp(u) * (u - 1.0) + 1.0) / (u * u);
}

}  // namespace seasweep::engine
