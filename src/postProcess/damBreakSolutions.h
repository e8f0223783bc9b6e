#pragma once
// Shallow-water solutions of the ideal dam break (instantaneous release of a reservoir of depth
// h0 at x0, horizontal frictionless bed): the references waveFront draws.
//
// Ritter (1892), dry bed: the front runs at 2 sqrt(g h0).
// Stoker (1957), wet bed of depth h1: a rarefaction upstream, a constant state (h2, u2) and a
// bore (shock) running into the still layer. h2 follows from the rarefaction's Riemann invariant
//   u2 + 2 sqrt(g h2) = 2 sqrt(g h0)
// and the bore's mass and momentum balance
//   u2 = (h2 - h1) sqrt(g (h2 + h1) / (2 h1 h2)),   bore speed S = u2 h2 / (h2 - h1).
namespace sph::postProcess {

struct StokerState {
  double h2 = 0.0;          // depth between the rarefaction and the bore (m)
  double u2 = 0.0;          // velocity there (m/s)
  double boreSpeed = 0.0;   // speed of the bore (m/s)
};

// Solved by bisection on h2 in (h1, h0) to round-off. Requires 0 < h1 < h0, g > 0.
StokerState stoker(double h0, double h1, double g);

// Speed of Ritter's dry-bed front, 2 sqrt(g h0).
double ritterFrontSpeed(double h0, double g);

}  // namespace sph::postProcess
