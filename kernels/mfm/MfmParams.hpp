//! \brief The meshless finite-mass options (Hopkins 2015; thesis section 1.3 and 2.4): the deck's
//! `mfm` section as the struct the MFM passes own, and MfmParams, the trivially copyable whole
//! that the pass functors carry to the device. The Riemann solver and the GIZMO limiter's
//! pairwise part change a pair body and are template parameters of the passes instead.
#pragma once

#include "TimeStepLimit.hpp"
#include "eos/IdealGas.hpp"
#include "viscosity/Braginskii.hpp"

namespace billow::kernels {

//! The slope limiter of the face reconstruction (mfm.limiter).
enum class SlopeLimiter {
    Springel, //!< eq. 2.22-2.24
    Gizmo     //!< eq. 2.25-2.26 and the pairwise limiter of Hopkins (2015) eq. B2
};

//! The Riemann solver at each face (mfm.riemann).
enum class RiemannSolverKind {
    Hllc, //!< kernels/riemann/Hllc.hpp
    Exact //!< kernels/riemann/Exact.hpp, the reference
};

//! The deck's `mfm` section.
struct MfmOptions {
    SlopeLimiter limiter = SlopeLimiter::Springel;       //!< springel | gizmo
    RiemannSolverKind riemann = RiemannSolverKind::Hllc; //!< hllc | exact
    double beta_min = 1.0;                               //!< beta_min of eq. 2.26
    double beta_max = 2.0;                               //!< beta_max of eq. 2.26
    double condition_critical = 100.0;                   //!< N_cond^crit of eq. 2.26
    double condition_danger = 1000.0; //!< N_cond above which E_i is replaced (isotropic B_i)
};

//! Everything the MFM passes read at run time (docs/schemes/mfm.md lists the keys).
struct MfmParams {
    IdealGas eos{5.0 / 3.0};              //!< equation of state (scene.gamma)
    double neighbours = 32.0;             //!< target kernel-weighted neighbour number
    double h_tolerance = 1e-4;            //!< relative tolerance on it
    int h_max_iterations = 50;            //!< h iterations before giving up (host)
    MfmOptions mfm;                       //!< mfm section
    double pairwise_psi1 = 0.5;           //!< psi_1 of Hopkins (2015) eq. B2: overshoot allowance
    double pairwise_psi2 = 0.25;          //!< psi_2 of Hopkins (2015) eq. B2: distance to the mean
    StepCriteria steps;                   //!< time.courant and the other criteria
    double energy_floor = 1e-10;          //!< u >= energy_floor e when u = e - v^2 / 2 (mfm.md)
    PhysicalViscosity physical_viscosity; //!< used when compiled in (chapter 4)

    //! Whether the GIZMO limiter is chosen (else Springel's).
    BILLOW_FUNCTION bool gizmoLimiter() const { return mfm.limiter == SlopeLimiter::Gizmo; }
};

} // namespace billow::kernels
