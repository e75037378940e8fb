//! \brief The deck's `analysis` section: the thesis' KHI diagnostics (chapters 3-4), computed at
//! every snapshot when `khi` is on and by `billow analyse`; bin counts and thresholds default
//! to the thesis' values.
#pragma once

namespace billow::analysis {

//! Which half of the box the mode amplitude sums over (analysis.mode_sum).
enum class ModeSum {
    Thesis, //!< the upper half (thesis eq. 3.1-3.4)
    McNally //!< both halves (McNally et al. 2012)
};

//! `analysis:` the KHI diagnostics and their bins.
struct KhiOptions {
    bool khi = false;                   //!< compute the KHI diagnostics during the run
    double wavelength = 0.0;            //!< lambda of eq. 3.1-3.3 (0: L_x / 2)
    double interface = 0.0;             //!< y_int, above the box centre (0: L_y / 4)
    ModeSum mode_sum = ModeSum::Thesis; //!< thesis | mcnally
    int height_bins = 100;              //!< y bins of the billow height (section 3.1)
    double purity = 0.95;               //!< colour purity of the billow's top and bottom bins
    int width_density_bins = 20;        //!< density bins of the interface thresholds (3.5.1)
    int width_bins = 115;               //!< y bins of the interface width (3.5.1)
    double mixed_threshold = 0.1;       //!< fraction of the density jump for "mixed" (3.5.2)
    int erf_bins = 127;                 //!< y bins of the erf fit (eq. 3.5, section 3.6)
    double erf_until = 4.0;             //!< last time averaged into the effective viscosity
    double growth_from = 0.0;           //!< start of the ln M and ln E_y fit window
    double growth_to = 0.0;             //!< end of the fit window (0: the last snapshot)
};

} // namespace billow::analysis
