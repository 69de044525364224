#pragma once
// Skin-friction roll damping: Kato (1957, 1958) and Ikeda, Himeno & Tanaka (1978).
#include "engine/roll/roll_damping_input.hpp"

namespace seasweep::engine {

// What Kato's formula needs of the whole hull.
struct FrictionParticulars {
  double wetted_surface = 0.0;  // m^2, S_f
  double length = 0.0;          // m, L (used for the mean girth S_f / L)
  double block_coefficient = 0.0;
  double og = 0.0;  // m, still waterline to roll axis, positive DOWN (docs/theory/roll-damping.md §1)
};

// Kato's approximation of the wetted surface, S_f = L (1.7 d + C_B B) (docs/theory/roll-damping.md §4).
double kato_wetted_surface(double length, double beam, double draft, double block_coefficient);

// Kato's mean radius of the wetted surface about the roll axis,
// r_f = [(0.887 + 0.145 C_B) S_f / L - 2 OG] / pi (docs/theory/roll-damping.md §4).
double kato_friction_radius(const FrictionParticulars& p);

// Kato's skin-friction coefficient of rolling: C_f = 1.328 Rn^-1/2 (laminar, MOD = 1) plus
// 0.014 Rn^-0.114 (turbulent, MOD = 2), with Rn = 0.512 r_f^2 phi_a^2 omega / nu
// (docs/theory/roll-damping.md §4; the 0.014 is fixed by the identity with Ikeda's form,
// docs/theory/roll-damping.md).
double kato_friction_coefficient(double radius, double omega, double amplitude, double viscosity,
                                 FlowRegime flow);

// Kato's equivalent linear friction damping of a wetted area S rolling with the radius r_f:
// B_F = (4/(3 pi)) rho S r_f^3 phi_a omega C_f (docs/theory/roll-damping.md §4). N m s/rad.
double kato_friction_damping(double area, double radius, double omega, double amplitude, double viscosity,
                             FlowRegime flow, double density);

// Ikeda's zero-speed friction damping (docs/theory/roll-damping.md §4):
// B_F0 = 0.787 rho S r_f^2 sqrt(omega nu) [1 + 0.00814 (r_f^2 phi_a^2 omega / nu)^0.386].
double ikeda_friction_damping(double area, double radius, double omega, double amplitude, double viscosity,
                              double density);

// Ikeda, Himeno & Tanaka (1978) forward-speed factor of friction, 1 + 4.1 V / (omega L)
// (docs/theory/roll-damping.md §4).
double ikeda_friction_speed_factor(double speed, double omega, double length);

}  // namespace seasweep::engine
