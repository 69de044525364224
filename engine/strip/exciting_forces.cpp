#include "engine/strip/exciting_forces.hpp"

#include <algorithm>
#include <cmath>

#include "engine/errors.hpp"
#include "engine/strip/batch_math.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

// Below |kz| = 1e-3, e^{kz} - 1 from e^{kz} keeps fewer than 13 digits: expm1 there.
constexpr double kExpm1Below = 1e-3;

// Below this |u| height_kernel sums its series; the closed form cancels.
constexpr double kHeightSeriesBelow = 0.1;

// height_kernel(u) given e^u.
double height_kernel_with(double u, double exp_u) {
  if (std::abs(u) < kHeightSeriesBelow) {  // sum_{j<8} (j+1) u^j / (j+2)!: error below 1e-17
    return (
        (((((((1.0 / 45360.0) * u + 1.0 / 5760.0) * u + 1.0 / 840.0) * u + 1.0 / 144.0) * u + 1.0 / 30.0) *
              u +
          1.0 / 8.0) *
             u +
         1.0 / 3.0) *
            u +
        0.5);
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
  const std::size_t np = panels.size();
  const double k = wave.wavenumber, ky = wave.ky, rho_g = density * gravity;
  const double ratio = k > 0.0 ? ky / k : 0.0;
  const bool oblique = ky != 0.0;  // head and following seas: cos(k_y y) = 1, sin(k_y y) = 0
  // The incident-wave factors at the panel midpoints and of the Gauss nodes' offset from them, for the
  // nodes by the addition theorems: two exponentials and two cos-sin pairs per panel, of whole arrays
  // (engine/strip/batch_math.hpp, issue #17). Layout: [midpoints | offsets] in each array.
  // Layout: [midpoints | offsets | -offsets] for the exponentials, [midpoints | offsets] for cos, sin.
  constexpr std::size_t kStackPanels = 128;
  double local[13 * kStackPanels];
  std::vector<double> heap(np > kStackPanels ? 13 * np : 0);
  double* const buffer = np > kStackPanels ? heap.data() : local;
  double *exp_argument = buffer, *decay = exp_argument + 3 * np, *trig_argument = decay + 3 * np,
         *cosine = trig_argument + 2 * np, *sine = cosine + 2 * np;
  for (std::size_t i = 0; i < np; ++i) {
    const Panel& p = panels[i];
    const double offset = 0.5 * kPanelGaussNode * p.length;
    exp_argument[i] = k * p.mid.z;
    exp_argument[np + i] = k * (offset * p.tangent.z);
    exp_argument[2 * np + i] = -exp_argument[np + i];
    trig_argument[i] = ky * p.mid.y;
    trig_argument[np + i] = ky * (offset * p.tangent.y);
  }
  exp_batch(exp_argument, decay, 3 * np);
  if (oblique) {
    cos_sin_batch(trig_argument, cosine, sine, 2 * np);
  } else {
    std::fill(cosine, cosine + 2 * np, 1.0);
    std::fill(sine, sine + 2 * np, 0.0);
  }
  const double inverse_k = k > 0.0 ? 1.0 / k : 0.0, inverse_k2 = inverse_k * inverse_k;
  double heave = 0.0, sway = 0.0, roll = 0.0, area_weight = 0.0, area_height_weight = 0.0;
  cd d_heave, d_sway, d_roll;
  for (std::size_t i = 0; i < np; ++i) {
    const Panel& p = panels[i];
    const double offset = 0.5 * kPanelGaussNode * p.length;
    const double e_mid = decay[i], e_step = decay[np + i], e_back = decay[2 * np + i];
    const double c_mid = cosine[i], s_mid = sine[i], c_step = cosine[np + i], s_step = sine[np + i];
    const double dl = 0.5 * p.length;
    // docs/theory/strip-theory.md §4: f^FK_J = -rho g int_C n_J e^{kz} e^{-i k_y y} dl, both sides, by the
    // two-point Gauss rule; starboard plus the mirrored port point (-y, z) with normal (-n_y, n_z).
    for (const double side : {-1.0, 1.0}) {
      const double y = p.mid.y + side * offset * p.tangent.y;
      const double z = p.mid.z + side * offset * p.tangent.z;
      const double node_decay = e_mid * (side > 0.0 ? e_step : e_back);
      const double c = c_mid * c_step - side * s_mid * s_step, sn = s_mid * c_step + side * c_mid * s_step;
      const double n4 = y * p.normal.z - z * p.normal.y;  // n4 = y n3 - z n2 (roll about O)
      const double weight = 2.0 * node_decay * dl;
      heave += p.normal.z * c * weight;
      sway += p.normal.y * sn * weight;  // times -i
      roll += n4 * sn * weight;          // times -i
      // Gauss's theorem with F = cos(k_y y) (e^{kz} - 1)/k, which vanishes on the waterline
      // (docs/theory/strip-theory.md §7).
      const double kz = k * z;
      const double f_z =
          k > 0.0 ? (std::abs(kz) < kExpm1Below ? std::expm1(kz) : node_decay - 1.0) * inverse_k : z;
      area_weight += 2.0 * c * f_z * p.normal.z * dl;
      // Likewise with F = z^2 (e^{kz}(kz - 1) + 1)/(kz)^2, whose z-derivative is z e^{kz}.
      const double z2_kernel = std::abs(kz) < kHeightSeriesBelow || !(k > 0.0)
                                   ? z * z * height_kernel_with(kz, node_decay)
                                   : (node_decay * (kz - 1.0) + 1.0) * inverse_k2;
      area_height_weight += 2.0 * c * z2_kernel * p.normal.z * dl;
    }
    // docs/theory/strip-theory.md §4: D_J = rho omega omega_0 int psi_J (n3 - i (k_y/k) n2) e^{kz} e^{-i k_y
    // y} dl, both sides, with psi(port) = eps psi(starboard), at the panel midpoints.
    const double w = e_mid * p.length;
    const Eigen::Index ii = static_cast<Eigen::Index>(i);
    d_heave += (*strip.psi_heave)(ii) * ((2.0 * p.normal.z * c_mid - 2.0 * ratio * p.normal.y * s_mid) * w);
    const double odd = 2.0 * (p.normal.z * s_mid + ratio * p.normal.y * c_mid) * w;  // times -i
    d_sway += (*strip.psi_sway)(ii)*odd;
    d_roll += (*strip.psi_roll)(ii)*odd;
  }
  const double diffraction_scale = density * wave.encounter_frequency * wave.wave_frequency;
  const cd minus_i(0.0, -1.0);
  SectionalExcitation e;
  e.froude_krylov_surge = cd(0.0, wave.kx) * rho_g * area_weight;
  e.froude_krylov_sway = -rho_g * (minus_i * sway);
  e.froude_krylov_heave = -rho_g * heave;
  e.froude_krylov_roll = -rho_g * (minus_i * roll);
  e.froude_krylov_pitch_surge = cd(0.0, wave.kx) * rho_g * area_height_weight;
  e.diffraction_sway = diffraction_scale * (minus_i * d_sway);
  e.diffraction_heave = diffraction_scale * d_heave;
  e.diffraction_roll = diffraction_scale * (minus_i * d_roll);
  return e;
}

}  // namespace seasweep::engine
