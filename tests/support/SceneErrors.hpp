//! \brief Errors of the smooth validation scenes against their exact references: the Gresho
//! vortex and the Sedov blast. Shared by the validation tests and the accuracy-cost report
//! (perf/Pareto.cpp); the shock tubes have theirs in ShockTubeErrors.hpp.
#pragma once

#include "analysis/SedovSolution.hpp"
#include "support/SceneRun.hpp"

namespace billow::test {

//! Volume-weighted L1 of v_phi about the box centre (0.5, 0.5) against the Gresho & Chan
//! (1990) profile (the vortex is stationary, so this is pure numerical error).
double greshoL1(const SnapshotData& s);

//! The Sedov shock radius about (0.5, 0.5, 0.5) as the R whose exact profile rho(r; R) (the
//! similarity solution at the time its shock reaches R) fits the particles' densities best in
//! L1, scanned in steps of 0.0005 over [0.2, 0.45). Fitting the whole profile, rather than taking
//! the smoothed peak (which SPH puts about h inside the shock), leaves the kernel's smoothing out
//! of the estimate.
double sedovShockRadius(const SnapshotData& s, const analysis::SedovSolution& exact);

//! Volume-weighted L1 of rho against the similarity solution at the snapshot's time over
//! r < 0.45 about the box centre, over the ambient density rho0 = 1: the whole profile's error,
//! shock position and smoothing included.
double sedovDensityL1(const SnapshotData& s, const analysis::SedovSolution& exact);

} // namespace billow::test
