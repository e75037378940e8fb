//! \brief The foundation's placeholder scheme: a density pass on freely streaming particles.
//!
//! No forces act, so particles move on straight lines (x += v dt) and only the density and the
//! ideal-gas pressure are evaluated. It exercises the full pipeline (halo, cell sort, neighbour
//! list, generic pass, snapshots) and is checked against exact lattice sums.
#pragma once

#include "hydro/HydroDriver.hpp"
#include "sph/DensitySum.hpp"

namespace billow {

//! Density-only scheme for smoothing kernel `Kernel` (a kernels::SmoothingKernel).
template <class Kernel>
struct DensityScheme {
    //! The smoothing kernel.
    using KernelType = Kernel;
    //! Spatial dimension.
    static constexpr int dim = Kernel::dim;
    //! Name used by `hydro.scheme`.
    static constexpr const char* name = "density";
    //! The density sum needs j inside i's own support only.
    static constexpr NeighborCriterion criterion = NeighborCriterion::Gather;

    //! Fields this scheme allocates.
    static FieldMask fields() {
        return kCoreFields | Field::InternalEnergy | Field::Density | Field::Pressure;
    }

    //! Evaluates the passes for the current positions.
    static void computeHydro(HydroDriver<dim>& driver, double gamma) {
        auto& p = driver.particles();
        const kernels::DensitySumPass<Kernel, MemSpace> density{p.m,
                                                                p.h,
                                                                p.scalar(Field::InternalEnergy),
                                                                p.scalar(Field::Density),
                                                                p.scalar(Field::Pressure),
                                                                gamma};
        driver.pass("billow::DensityScheme::density", FieldBit::Mass, density);
    }

    //! Free streaming: the Courant-like limit dt = C min h / max |v| (infinite at rest).
    static double timeStep(const HydroDriver<dim>& driver, double courant) {
        const auto [h_min, v_max] = driver.minHMaxSpeed();
        return v_max > 0.0 ? courant * h_min / v_max : 1e300;
    }
};

} // namespace billow
