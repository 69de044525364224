#include "engine/loads/sectional_excitation.hpp"

#include "engine/errors.hpp"

namespace seasweep::engine {

std::vector<SectionalExcitation> sectional_excitation(const SectionTable& table,
                                                      const std::vector<SectionState>& sections,
                                                      const IncidentWave& wave, double density,
                                                      double gravity) {
  if (sections.size() != table.section_count())
    throw ModelError("sectional excitation", "one section state per strip is needed");
  std::vector<SectionalExcitation> out;
  out.reserve(sections.size());
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const SectionState& st = sections[s];
    out.push_back(sectional_wave_force({{}, &table.panels(s), &st.psi_sway, &st.psi_heave, &st.psi_roll},
                                       wave, density, gravity));
  }
  return out;
}

}  // namespace seasweep::engine
