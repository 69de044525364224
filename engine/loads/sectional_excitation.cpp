#include "engine/loads/sectional_excitation.hpp"

#include <cmath>

#include "engine/errors.hpp"

namespace seasweep::engine {
namespace {

using cd = std::complex<double>;

}  // namespace

std::vector<SectionalExcitation> sectional_excitation(const SectionTable& table,
                                                      const std::vector<SectionState>& sections,
                                                      const IncidentWave& wave, double density,
                                                      double gravity) {
  if (sections.size() != table.section_count())
    throw ModelError("sectional excitation", "one section state per strip is needed");
  const double k = wave.wavenumber, ky = wave.ky, rho_g = density * gravity;
  const double ratio = k > 0.0 ? ky / k : 0.0;
  const double diffraction_scale = density * wave.encounter_frequency * wave.wave_frequency;
  std::vector<SectionalExcitation> out(sections.size());
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const std::vector<Panel>& panels = table.panels(s);
    const SectionState& st = sections[s];
    cd sway, heave, roll, d_sway, d_heave, d_roll;
    double area_weight = 0.0, area_height_weight = 0.0;
    for (std::size_t i = 0; i < panels.size(); ++i) {
      const Panel& p = panels[i];
      // docs/theory/strip-theory.md §4: f^FK_J = -rho g int_C n_J e^{kz} e^{-i k_y y} dl, both sides.
      for (double node : {-kPanelGaussNode, kPanelGaussNode}) {
        const double y = p.mid.y + 0.5 * node * p.length * p.tangent.y;
        const double z = p.mid.z + 0.5 * node * p.length * p.tangent.z;
        const double dl = 0.5 * p.length, decay = std::exp(k * z);
        const double c = std::cos(ky * y), sn = std::sin(ky * y);
        const double n4 = y * p.normal.z - z * p.normal.y;
        heave += 2.0 * p.normal.z * c * decay * dl;
        sway += cd(0.0, -2.0) * p.normal.y * sn * decay * dl;
        roll += cd(0.0, -2.0) * n4 * sn * decay * dl;
        const double f_z = k > 0.0 ? std::expm1(k * z) / k : z;
        area_weight += 2.0 * c * f_z * p.normal.z * dl;
        area_height_weight += 2.0 * c * z * z * height_kernel(k * z) * p.normal.z * dl;
      }
      // docs/theory/strip-theory.md §4: D_J = rho omega omega_0 int psi_J (n3 - i (k_y/k) n2) e^{kz} e^{-i k_y y} dl.
      const double w = std::exp(k * p.mid.z) * p.length;
      const double c = std::cos(ky * p.mid.y), sn = std::sin(ky * p.mid.y);
      const Eigen::Index ii = static_cast<Eigen::Index>(i);
      d_heave += st.psi_heave(ii) * (2.0 * p.normal.z * c - 2.0 * ratio * p.normal.y * sn) * w;
      const cd odd = cd(0.0, -2.0) * (p.normal.z * sn + ratio * p.normal.y * c) * w;
      d_sway += st.psi_sway(ii) * odd;
      d_roll += st.psi_roll(ii) * odd;
    }
    SectionalExcitation& e = out[s];
    e.froude_krylov_surge = cd(0.0, wave.kx) * rho_g * area_weight;
    e.froude_krylov_sway = -rho_g * sway;
    e.froude_krylov_heave = -rho_g * heave;
    e.froude_krylov_roll = -rho_g * roll;
    e.froude_krylov_pitch_surge = cd(0.0, wave.kx) * rho_g * area_height_weight;
    e.diffraction_sway = diffraction_scale * d_sway;
    e.diffraction_heave = diffraction_scale * d_heave;
    e.diffraction_roll = diffraction_scale * d_roll;
  }
  return out;
}

}  // namespace seasweep::engine
