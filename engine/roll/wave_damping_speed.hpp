#pragma once
// Ikeda's forward-speed factor of the wave (potential) roll damping. The strip theory already
// computes B44 with its own speed terms, so this factor is NOT applied by the viscous models;
// it is exposed for comparisons (docs/theory/roll-damping.md §8).
namespace seasweep::engine {

// docs/theory/roll-damping.md §8 with (A2 + 1) in the first term, the variant that gives 1 at zero speed:
// B_W/B_W0 = [(A2+1) + (A2-1) tanh(20(tau-0.3)) + (2A1-A2-1) exp(-150 (tau-0.25)^2)] / 2,
// tau = omega V / g, xi = omega^2 d / g, A1 = 1 + xi^-1.2 e^-2xi, A2 = 0.5 + xi^-1 e^-2xi.
double ikeda_wave_speed_factor(double omega, double speed, double draft, double gravity);

}  // namespace seasweep::engine
