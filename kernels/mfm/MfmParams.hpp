//! \brief The run-time options of the meshless finite-mass passes (Hopkins 2015; thesis
//! section 1.3 and 2.4), as one trivially copyable struct the pass functors carry to the device.
//! The Riemann solver changes the flux pass' pair body and is a template parameter instead.
#pragma once

#include "eos/IdealGas.hpp"
#include "viscosity/Braginskii.hpp"

namespace billow::kernels {

//! MFM options read from the deck (docs/schemes/mfm.md lists the keys).
struct MfmParams {
    IdealGas eos{5.0 / 3.0};           //!< equation of state
    double neighbours = 32.0;          //!< target kernel-weighted neighbour number
    double h_tolerance = 1e-4;         //!< relative tolerance on the neighbour number
    bool gizmo_limiter = false;        //!< GIZMO limiter (eq. 2.25-2.26 + pairwise), else Springel
    double beta_min = 1.0;             //!< beta_min of eq. 2.26
    double beta_max = 2.0;             //!< beta_max of eq. 2.26
    double condition_critical = 100.0; //!< N_cond^crit of eq. 2.26
    double condition_danger = 1000.0;  //!< N_cond above which E_i is replaced (isotropic B_i)
    double pairwise_psi1 = 0.5;        //!< psi_1 of Hopkins (2015) eq. B2: overshoot allowance
    double pairwise_psi2 = 0.25;       //!< psi_2 of Hopkins (2015) eq. B2: distance to the mean
    double courant = 0.15;             //!< C of dt = 2 C (V_i)^(1/d) / v_sig
    double acceleration_eta = 0.025;   //!< eta of the acceleration criterion
    double neighbour_step_ratio = 4.0; //!< largest allowed dt_j / dt_i between neighbours
    double energy_floor = 1e-10;       //!< u >= energy_floor e when u = e - v^2 / 2 (see mfm.md)
    PhysicalViscosity viscosity;       //!< physical viscosity (used when compiled in)
};

} // namespace billow::kernels
