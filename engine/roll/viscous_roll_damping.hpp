#pragma once
// The viscous roll damping the motion solver adds to the potential B44: SMP Option 1
// (IDAMP = 1), Option 2 (IDAMP = 2, Methods 1 and 2) and Ikeda's component method, as
// equivalent linear coefficients per strip and in total (docs/theory/roll-damping.md).
#include <cstddef>
#include <string>
#include <vector>

#include "engine/hull/hull.hpp"
#include "engine/roll/roll_damping_input.hpp"
#include "engine/roll/roll_sections.hpp"

namespace seasweep::engine {

// One evaluation point of a condition.
struct RollDampingCondition {
  double speed = 0.0;            // m/s, ship speed V
  double omega = 0.0;            // rad/s, encounter frequency
  double amplitude = 0.0;        // rad, roll amplitude phi_a used for the quadratic parts
  std::size_t froude_index = 0;  // column of Set 32/33 (IDAMP = 2 only)
};

// One named part of the damping, N m s/rad, equivalent linear at the condition.
struct RollDampingComponent {
  std::string name;
  std::vector<double> per_strip;  // one value per Hull::strips() entry
  double total = 0.0;             // the sum of per_strip
};

// The equivalent linear viscous roll damping about the roll axis (the x axis at the CG height)
// and its split B_eq = linear + (8/(3 pi)) omega phi_a quadratic (SMP Set 32's B2, B3). The split is
// exact for Option 2; for the other models it is the local one, linear = B_eq - phi_a dB_eq/dphi_a.
struct ViscousRollDamping {
  std::vector<RollDampingComponent> components;
  std::vector<double> per_strip;            // N m s/rad, the sum of the components per strip
  double total = 0.0;                       // N m s/rad, B44_eq
  std::vector<double> linear_per_strip;     // N m s/rad
  std::vector<double> quadratic_per_strip;  // N m s^2/rad^2
  double linear = 0.0;
  double quadratic = 0.0;
};

class ViscousRollDampingModel {
 public:
  // `roll_axis_z`: height of the roll axis above the waterline (the CG, zG; SMP's RKCD is
  // measured from the same axis). Density and gravity come from the hull. Validates the
  // inputs the chosen model needs and throws ModelError naming the field.
  ViscousRollDampingModel(const Hull& hull, const RollDampingInput& input, double roll_axis_z);

  ViscousRollDamping evaluate(const RollDampingCondition& condition) const;

  RollDampingModel model() const { return input_.model; }
  const std::vector<RollSection>& sections() const { return sections_; }

 private:
  std::vector<RollDampingComponent> option1_components(const RollDampingCondition& c) const;
  std::vector<RollDampingComponent> ikeda_components(const RollDampingCondition& c) const;
  std::vector<RollDampingComponent> modelled_components(const RollDampingCondition& c) const;
  ViscousRollDamping option2(const RollDampingCondition& c) const;

  RollDampingInput input_;
  std::vector<RollSection> sections_;
  double og_ = 0.0;  // m, positive down (docs/theory/roll-damping.md §1)
  double density_ = 0.0;
  double lpp_ = 0.0;
  double beam_ = 0.0;
  double draft_ = 0.0;
  double block_coefficient_ = 0.0;
  double midship_coefficient_ = 0.0;
  double friction_radius_ = 0.0;  // m, Kato's r_f
};

}  // namespace seasweep::engine
