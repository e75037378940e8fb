//! \brief The thesis' Kelvin-Helmholtz diagnostics (chapters 3 and 4) on host particle data:
//! billow height (3.1), mode amplitude M (eq. 3.1-3.4, or McNally et al. 2012's sum over both
//! interfaces), mean energies per unit mass and the mean entropic function per volume (3.4),
//! interface width (3.5.1), mixed fraction (3.5.2), the erf-fit viscosity (eq. 3.5, 3.6), and
//! the growth rate of ln M. y is measured from the box centre, y' = y - L_y / 2; the inner
//! layer (dense in the thesis) is |y'| < y_int at t = 0, and the analysis uses y' >= 0.
#pragma once

#include "analysis/KhiOptions.hpp"
#include "core/ParticleData.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace billow::analysis {

//! A diagnostic without a value (no fit, too few particles): NaN, which the CSVs write as nan.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

//! One snapshot's particles with the fields the diagnostics read.
struct KhiFrame {
    int dimension = 3;                 //!< 1, 2 or 3
    std::vector<double> box;           //!< box lengths
    double time = 0.0;                 //!< snapshot time
    const double* x = nullptr;         //!< N x 3 coordinates
    const double* v = nullptr;         //!< N x 3 velocities
    const double* m = nullptr;         //!< masses
    const double* H = nullptr;         //!< support radii (any fixed multiple of h works)
    const double* rho = nullptr;       //!< densities
    const double* u = nullptr;         //!< specific internal energies
    const double* P = nullptr;         //!< pressures
    const std::int64_t* ids = nullptr; //!< particle IDs
    std::size_t n = 0;                 //!< number of particles
    const double* dt_nu = nullptr;     //!< viscous diffusion step limits (may be null)
    const double* dt = nullptr;        //!< time-step limits (null when dt_nu is)
};

//! A frame over host data with Density and Pressure datasets; throws std::runtime_error
//! naming `source` when one is missing.
KhiFrame frameOf(const ParticleData& p, const std::string& source);

//! What the initial state fixes: colours and the reference densities and velocities.
struct KhiReference {
    double wavelength = 0.0;                 //!< lambda
    double interface = 0.0;                  //!< y_int
    std::vector<std::int64_t> inner_ids;     //!< sorted IDs of the particles in |y'| < y_int
    double rho_inner = 0.0, rho_outer = 0.0; //!< mean densities of the two layers
    double rho_min = 0.0, rho_max = 0.0;     //!< initial density range
    double v_inner = 0.0, v_outer = 0.0;     //!< mean x-velocities of the two layers

    //! Whether particle `id` started in the inner layer.
    bool inner(std::int64_t id) const;
};

//! The reference of the initial frame `f` under `params`.
KhiReference referenceOf(const KhiFrame& f, const KhiOptions& params);

//! Billow height (thesis 3.1): in y' in [0, L_y / 2) cut into `bins`, the lower edge of the
//! lowest bin at least `purity` outer-coloured less the upper edge of the highest bin at
//! least `purity` inner-coloured (0 for a sharp interface on a bin edge).
double billowHeight(const KhiFrame& f, const KhiReference& ref, int bins, double purity);

//! Mode amplitude M (eq. 3.1-3.4) with h^d weights: over y' >= 0 about +y_int ("thesis"), or
//! over both halves, each about its own interface ("mcnally", McNally et al. 2012 eq. 10-13).
double modeAmplitude(const KhiFrame& f, const KhiReference& ref, bool both_halves);

//! Mass-weighted means per unit mass and the volume-weighted mean entropic function.
struct KhiEnergies {
    double kinetic = 0.0;   //!< <v^2 / 2>
    double kinetic_y = 0.0; //!< <v_y^2 / 2>
    double internal = 0.0;  //!< <u>
    double total = 0.0;     //!< kinetic + internal
    double entropy = 0.0;   //!< sum A_i V_i / sum V_i, A = P / rho^gamma, V = m / rho
    //! <ln A>, mass-weighted: the specific entropy s / c_v up to a constant. Unlike the mean
    //! of A, which falls as layers of equal pressure mix (A is convex in T at fixed P), it can
    //! only rise in an adiabatic, closed system.
    double log_entropy = 0.0;
};

//! The energies and entropy of `f` (thesis 3.4).
KhiEnergies energies(const KhiFrame& f, double gamma);

//! Interface width (thesis 3.5.1): "dense" bins have a mean density in the top of
//! `density_bins` bins of the initial range, "light" ones in the bottom; in y' in [0, L_y / 2)
//! cut into `bins`, the lower edge of the lowest light bin less the upper edge of the highest
//! dense bin.
double interfaceWidth(const KhiFrame& f, const KhiReference& ref, int density_bins, int bins);

//! Fraction of particles whose density moved more than `threshold` of the jump away from both
//! initial layer densities (thesis 3.5.2).
double mixedFraction(const KhiFrame& f, const KhiReference& ref, double threshold);

//! The mean v_x profile of y' in [0, L_y / 2) in `bins`, as points (y' - y_int, <v_x>) of the
//! non-empty bins: the data of the erf fit.
void shearProfile(const KhiFrame& f, const KhiReference& ref, int bins, std::vector<double>& y,
                  std::vector<double>& v_x);

//! Fraction of particles whose time step the viscous diffusion limit sets (NaN without it).
double diffusionBoundFraction(const KhiFrame& f);

//! Slope of the least-squares line through (t_k, y_k) for t in [from, to]; NaN with < 2 points.
double fittedSlope(const std::vector<double>& t, const std::vector<double>& y, double from,
                   double to);

} // namespace billow::analysis
