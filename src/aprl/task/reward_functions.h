// The shaping functions the walking reward is built from (spec §4): smooth bounds that are 1 at the goal
// and fall off with a chosen shape, so that every term has a gradient-like signal away from its optimum.
#pragma once

namespace aprl {

// 1 at `value` = `target`, 1 − |f|^power inside ±margin (f = (value − target) / margin), 0 at the margin and
// falling linearly outside, so overshooting and going backwards both stay penalised.
double NearQuadraticBound(double value, double target, double margin, double power);

// 1 while |deviation| ≤ margin; beyond it a Gaussian in (|deviation| − margin) / margin that is 0.6 one
// margin further out.
double PoseTolerance(double deviation, double margin);

// The heading-keeping score h of a yaw change (≥ 0): 1.1 at no change, down to 0.2 at `margin` and
// towards 0.1 beyond it (so a turning robot still gets part of the speed-dependent bonus).
double YawChangeScore(double change, double margin);

}  // namespace aprl
