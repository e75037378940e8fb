//! \brief Physical (Navier-Stokes) viscosity: the Braginskii (1965) shear coefficient eta(T)
//! (thesis eq. 4.3) or a constant one, the optional bulk coefficient zeta, and the viscous
//! stress tensor S = eta sigma + zeta (div v) I of thesis eq. 4.2/4.21 built from a velocity
//! gradient. Trivially copyable: the SPH and MFM pass functors carry it to the device.
#pragma once

#include "Macros.hpp"
#include "Math.hpp"

namespace billow::kernels {

//! Which physical viscosity a run has (physical_viscosity.mode).
enum class PhysicalViscosityMode {
    Off,        //!< none: the passes are compiled without it
    Braginskii, //!< eta(T) of eq. 4.3
    Constant    //!< a constant eta
};

//! The deck's `physical_viscosity` section (thesis chapter 4), in the deck's units; the run
//! turns it into the coefficients below (src/hydro/PhysicalViscosityModel.hpp).
struct PhysicalViscosityOptions {
    PhysicalViscosityMode mode = PhysicalViscosityMode::Off; //!< off | braginskii | constant
    double shear_fraction = 1.0;      //!< braginskii: fraction of eta (thesis table 4.1)
    double temperature = 0.0;         //!< braginskii: fixed T in K (0: each particle's T)
    double coulomb_logarithm = 37.8;  //!< braginskii: ln Lambda (Sijacki & Springel 2006)
    double shear_viscosity = 0.0;     //!< constant: eta in internal units
    double bulk_ratio = 0.0;          //!< zeta / eta
    double diffusion_courant = 0.125; //!< C of dt <= C h^2 / nu
};

//! The viscosity model and its coefficients in internal units (docs/schemes/viscosity.md).
struct PhysicalViscosity {
    bool braginskii = false;   //!< eta = eta_per_T52 T^(5/2) (eq. 4.3), else eta = eta_constant
    double eta_per_T52 = 0.0;  //!< Braginskii eta / T^(5/2) times the deck's fraction
    double temperature = 0.0;  //!< fixed T in K (> 0), else T from each particle's u
    double T_per_u = 0.0;      //!< T = T_per_u u: (gamma - 1) mu m_p [v]^2 / k_B
    double eta_constant = 0.0; //!< constant eta (constant model)
    double bulk_ratio = 0.0;   //!< zeta / eta
    double diffusion_courant = 0.125; //!< C of dt <= C h^2 / nu (Morris et al. 1997 eq. 28)

    //! Shear viscosity eta of gas with specific internal energy u. Every member is loaded and
    //! combined without a condition: GCC 12 sinks a load used under one into it, a masked load
    //! in the SPH force and MFM flux lane loops, which it then does not vectorise. Products with
    //! 1 and 0 choose exactly
    //! where T_per_u max(u, 0) is finite; an infinite u gives NaN (0 inf), where a branch gave
    //! the other model's value.
    BILLOW_FUNCTION double shear(double u) const {
        const double fixed = temperature > 0.0 ? 1.0 : 0.0;
        const double T = fixed * temperature + (1.0 - fixed) * (T_per_u * (u > 0.0 ? u : 0.0));
        const double eta_braginskii = eta_per_T52 * T * T * math::sqrt(T);
        const double model = braginskii ? 1.0 : 0.0;
        return model * eta_braginskii + (1.0 - model) * eta_constant;
    }

    //! The longest stable explicit step for diffusion with coefficients eta, zeta at density
    //! rho and smoothing length h (half the support radius): C h^2 / nu with the longitudinal
    //! nu = (4/3 eta + zeta) / rho, the fastest mode of eq. 4.6. 1e300 without viscosity.
    BILLOW_FUNCTION double diffusionStep(double eta, double rho, double h) const {
        const double nu = (4.0 / 3.0 + bulk_ratio) * eta / rho;
        return nu > 0.0 ? diffusion_courant * h * h / nu : 1e300;
    }
};

//! The viscous stress S_ab = eta (G_ab + G_ba - 2/3 delta_ab G_cc) + zeta delta_ab G_cc of a
//! velocity gradient G_ab = dv_a / dx_b (thesis eq. 4.21 with eta and zeta inside, as in eq.
//! 4.24-4.25); the shear part is traceless in 3D, as eq. 4.2 writes it for every dimension.
template <int Dim>
BILLOW_FUNCTION void viscousStress(const double (&G)[Dim][Dim], double eta, double zeta,
                                   double (&S)[Dim][Dim]) {
    double div = 0.0;
    for (int a = 0; a < Dim; ++a)
        div += G[a][a];
    for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b)
            S[a][b] = eta * (G[a][b] + G[b][a]);
    for (int a = 0; a < Dim; ++a)
        S[a][a] += (zeta - 2.0 / 3.0 * eta) * div;
}

//! Loads particle k's velocity gradient G from `grad_v` (a View of Dim x Dim tensors) and
//! builds its stress S (eq. 4.21) with the shear viscosity at specific energy u; returns eta.
template <int Dim, class Tensors>
BILLOW_FUNCTION double particleStress(const PhysicalViscosity& viscosity, const Tensors& grad_v,
                                      int k, double u, double (&G)[Dim][Dim],
                                      double (&S)[Dim][Dim]) {
    for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b)
            G[a][b] = grad_v(k, a, b);
    const double eta = viscosity.shear(u);
    viscousStress<Dim>(G, eta, viscosity.bulk_ratio * eta, S);
    return eta;
}

//! S : G = sum_ab S_ab G_ab, the viscous heating rate per unit volume (thesis eq. 4.29).
template <int Dim>
BILLOW_FUNCTION double contract(const double (&S)[Dim][Dim], const double (&G)[Dim][Dim]) {
    double s = 0.0;
    for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b)
            s += S[a][b] * G[a][b];
    return s;
}

} // namespace billow::kernels
