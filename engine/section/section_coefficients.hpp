#pragma once
// Sectional added mass and damping of one section at one frequency (docs/theory/frank-close-fit.md §5).
namespace seasweep::engine {

// Force per unit length F_j = -a_jk d2eta_k/dt2 - b_jk deta_k/dt (SI: kg/m, kg/(m s), and the
// roll terms per radian, lever arms in m). Roll is about O, the waterline point on the centreplane.
// a24 is the sway force due to roll, a42 the roll moment due to sway (equal by reciprocity).
struct SectionCoefficients {
  double a22 = 0.0, a33 = 0.0, a44 = 0.0, a24 = 0.0, a42 = 0.0;
  double b22 = 0.0, b33 = 0.0, b44 = 0.0, b24 = 0.0, b42 = 0.0;
};

// The same coefficients for roll about the axis at height z_axis above O (m; negative below the
// waterline): a24' = a24 + z a22, a44' = a44 + 2 z a24 + z^2 a22, likewise b
// (docs/theory/frank-close-fit.md §5). a42' uses a42, a44' uses the mean of a24 and a42 so that the result
// stays symmetric.
SectionCoefficients shift_roll_axis(const SectionCoefficients& about_o, double z_axis);

}  // namespace seasweep::engine
