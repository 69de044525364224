#pragma once
// Hull-lift roll damping at forward speed: Ikeda, Himeno & Tanaka (1978), as given by
// Himeno (1981) and ITTC 7.5-02-07-04.5 (docs/theory/roll-damping.md §7).
namespace seasweep::engine {

struct LiftParticulars {
  double length = 0.0;               // m, L
  double beam = 0.0;                 // m, B
  double draft = 0.0;                // m, d
  double midship_coefficient = 0.0;  // C_M
  double og = 0.0;                   // m, positive down
};

// Ikeda's stepwise kappa(C_M) of the lift slope: 0 for C_M <= 0.92, 0.1 for C_M <= 0.97,
// 0.3 above (docs/theory/roll-damping.md §7).
double ikeda_lift_kappa(double midship_coefficient);

// docs/theory/roll-damping.md §7:
// B_L = (rho/2) S_L V k_N l0 lR [1 - 1.4 OG/lR + 0.7 OG^2/(l0 lR)], S_L = L d, l0 = 0.3 d,
// lR = 0.5 d, k_N = 2 pi d/L + kappa (4.1 B/L - 0.045).  N m s/rad.
double ikeda_hull_lift_damping(const LiftParticulars& p, double speed, double density);

}  // namespace seasweep::engine
