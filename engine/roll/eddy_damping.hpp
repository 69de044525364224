#pragma once
// Eddy-making roll damping of the naked hull: Ikeda (1978), with the speed correction of Ikeda,
// Himeno & Tanaka (1978). Used for Tanaka's (1960) correlation too, which could not be found
// (docs/theory/roll-damping.md §5).
namespace seasweep::engine {

// The particulars of one section that Ikeda's section-based formulas need.
struct RollSectionShape {
  double beam = 0.0;                                                // m, waterline breadth B (both sides)
  double draft = 0.0;                                               // m, d
  double area_coefficient = 0.0;                                    // sigma = A / (B d)
  double bilge_radius = 0.0;                                        // m, R
  double half_beam_to_draft() const { return 0.5 * beam / draft; }  // H0
};

// Lewis-form coefficients of a section (docs/theory/roll-damping.md §5.1).
struct LewisForm {
  double a1 = 0.0;
  double a3 = 0.0;
};

// docs/theory/roll-damping.md §5.1: c1 = (3 + 4 sigma/pi) + (1 - 4 sigma/pi) ((H0-1)/(H0+1))^2,
// a3 = (-c1 + 3 + sqrt(9 - 2 c1)) / c1, a1 = (1 + a3)(H0-1)/(H0+1). Outside the Lewis range
// (9 - 2 c1 < 0) the root is taken as 0, the nearest valid Lewis form.
LewisForm lewis_form(double half_beam_to_draft, double area_coefficient);

// docs/theory/roll-damping.md §5.1: Ikeda's bilge radius of a section of the given fullness,
// R = 2 d sqrt(H0 (sigma - 1) / (pi - 4)), limited to R <= d (H0 >= 1) or R <= B/2 (H0 < 1).
double ikeda_estimated_bilge_radius(double beam, double draft, double area_coefficient);

// Ikeda (1978) eddy-making coefficient C_R of a section rolling about a point OG below the
// waterline (OG positive down; docs/theory/roll-damping.md §5.1). Negative values of the empirical
// bracket are taken as 0 (a damping cannot feed energy).
double ikeda_eddy_coefficient(const RollSectionShape& section, double og);

// Ikeda (1978), zero speed, per unit length (docs/theory/roll-damping.md §5.1):
// B'_E0 = (4/(3 pi)) rho d^4 omega phi_a C_R.  N m s/rad per m.
double ikeda_eddy_damping_per_length(const RollSectionShape& section, double og, double omega,
                                     double amplitude, double density);

// Ikeda, Himeno & Tanaka (1978) speed reduction B_E / B_E0 = (0.04 K)^2 / (1 + (0.04 K)^2),
// K = omega L / V; 1 at zero speed (docs/theory/roll-damping.md §5.1).
double ikeda_eddy_speed_factor(double speed, double omega, double length);

}  // namespace seasweep::engine
