//! \brief The KHI diagnostics over a run: the first frame fixes the reference (colours,
//! layer densities and velocities), each frame adds a row, and write() leaves one CSV per
//! diagnostic plus a summary (growth rates with their window, mean erf-fit viscosity).
//! Used at each snapshot of a run (analysis.khi) and by `billow analyse OUTDIR`.
#pragma once

#include "analysis/KhiDiagnostics.hpp"

#include <optional>
#include <string>
#include <vector>

namespace billow::analysis {

//! One frame's diagnostics.
struct KhiRow {
    double time = 0.0;            //!< snapshot time
    double height = 0.0;          //!< billow height
    double mode = 0.0;            //!< mode amplitude M
    KhiEnergies energy;           //!< energies and entropy
    double width = 0.0;           //!< interface width
    double mixed = 0.0;           //!< mixed fraction
    double nu = 0.0;              //!< erf-fit viscosity (NaN at t = 0 or on failure)
    double nu_rms = 0.0;          //!< the fit's rms residual
    double diffusion_bound = 0.0; //!< fraction of steps set by the diffusion limit
};

//! The run-level numbers.
struct KhiSummary {
    double growth_from = 0.0, growth_to = 0.0; //!< fit window
    double mode_growth = 0.0;                  //!< d ln M / dt
    double energy_growth = 0.0; //!< (1/2) d ln E_y / dt: the growth rate sigma of v_y
    double nu_mean = 0.0;       //!< mean erf-fit nu over 0 < t <= erf_until
    int nu_fits = 0;            //!< fits averaged
};

//! Accumulates frames of one run.
class KhiAnalysis {
public:
    //! Diagnostics with `params` for a gas of adiabatic index `gamma`.
    KhiAnalysis(const KhiOptions& params, double gamma);

    //! The snapshot datasets a frame needs besides positions, velocities, masses and u.
    static const std::vector<std::string>& snapshotDatasets() {
        static const std::vector<std::string> names{"Density", "Pressure", "TimeStepLimit",
                                                    "ViscousDiffusionTimeStep"};
        return names;
    }

    //! Adds a frame (the first one is the reference); `source` names it in errors.
    void add(const ParticleData& frame, const std::string& source);
    //! The rows so far.
    const std::vector<KhiRow>& rows() const { return _rows; }
    //! Growth rates and the mean viscosity over the rows so far.
    KhiSummary summary() const;
    //! Writes khi_height.csv, khi_mode.csv, khi_energy.csv, khi_width.csv, khi_mixing.csv,
    //! khi_viscosity.csv and khi_summary.csv into `directory` (each atomically).
    void write(const std::string& directory) const;

private:
    KhiOptions _params;
    double _gamma;
    std::optional<KhiReference> _reference;
    std::vector<KhiRow> _rows;
};

} // namespace billow::analysis
