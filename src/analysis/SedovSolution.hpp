//! \brief Sedov-Taylor point blast in a uniform ideal gas (planar, cylindrical, spherical).
//!
//! Energy E released at t = 0 at the origin of gas at rest with uniform density rho0 and zero
//! pressure drives a strong shock to R_s(t) = xi0 (E t^2 / rho0)^(1/(d+2)) (Sedov 1959, ch. IV;
//! Landau & Lifshitz, Fluid Mechanics, §106). The profiles are the closed-form parametric
//! solution of Kamm & Timmes 2007, "On efficient generation of numerically robust Sedov
//! solutions", LA-UR-07-2849, eqs. 29-47 with omega = 0 (their "standard" case), including the
//! special exponent case gamma = 2 (their omega_3 = j (2 - gamma) = 0, book eqs. 23-25).
//! xi0 = alpha^(-1/(d+2)) comes from the energy integral, evaluated by tanh-sinh quadrature.
//!
//! Energy convention: E is the total blast energy, per unit area in 1D (both half-spaces
//! x < 0 and x > 0 count) and per unit length in 2D. Kamm & Timmes's planar alpha counts one
//! half-space, so alpha here is twice theirs for d = 1 and xi0 is 2^(-1/3) times theirs.
//!
//! Supported: d = 1, 2, 3 and gamma > 1, except d = 3 with gamma >= 7 (vacuum core, Kamm &
//! Timmes's singular and vacuum cases), which the constructor rejects.
#pragma once

namespace billow::analysis {

//! Self-similar Sedov-Taylor blast wave; r is the distance from the blast centre.
class SedovSolution {
public:
    //! Gas state at one radius.
    struct Profile {
        double rho; //!< density
        double v_r; //!< radial velocity (away from the centre)
        double p;   //!< pressure
    };

    //! Blast of energy E in d = dim dimensions of ideal gas gamma and density rho0; throws
    //! std::invalid_argument for parameters outside the supported set.
    SedovSolution(int dim, double gamma, double E, double rho0);

    //! Dimensionless shock-radius constant: R_s = xi0 (E t^2 / rho0)^(1/(d+2)).
    double xi0() const { return _xi0; }
    //! Energy-integral constant alpha = E t^2 / (rho0 R_s^(d+2)) = xi0^-(d+2).
    double alpha() const { return _alpha; }
    //! Shock radius at time t.
    double shockRadius(double t) const;
    //! Shock speed dR_s/dt = 2 R_s / ((d+2) t).
    double shockSpeed(double t) const;
    //! Density, radial velocity and pressure at radius r >= 0 and time t > 0; ambient
    //! (rho0, 0, 0) outside the shock, the post-shock state at r = R_s.
    Profile at(double r, double t) const;
    //! Number of dimensions d.
    int dim() const { return _dim; }
    //! Adiabatic index.
    double gamma() const { return _gamma; }

    //! Similarity functions at one point of the parametric solution.
    struct Similarity {
        double ln_lambda;  //!< ln(r / R_s)
        double dlnl_dlndv; //!< d ln(lambda) / d ln(V - V0)
        double dlnl_dv;    //!< d ln(lambda) / dV
        double g;          //!< rho / rho_2 (post-shock density)
        double h;          //!< p / p_2 (post-shock pressure)
    };
    //! Similarity functions at V = V0 + dv0 (u = V r / t; V0 at the centre, V2 at the shock).
    Similarity similarity(double dv0) const;

private:
    double energyIntegral() const;

    int _dim;
    double _gamma;
    double _E;
    double _rho0;
    bool _gamma_two;                     // Kamm & Timmes's omega_3 special case (gamma = 2)
    double _a0, _a1, _a2, _a3, _a4, _a5; // exponents, Kamm & Timmes eqs. 42-47
    double _a, _b, _c, _d, _e;           // coefficients, Kamm & Timmes eqs. 33-37
    double _v0, _v2;                     // V at the centre and behind the shock
    double _alpha;
    double _xi0;
};

} // namespace billow::analysis
