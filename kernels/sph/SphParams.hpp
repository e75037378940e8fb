//! \brief The run-time options of the SPH passes, as one trivially copyable struct that the
//! pass functors carry to the device. Options that change the pair body are template
//! parameters of the passes instead (conduction on/off).
#pragma once

#include "eos/IdealGas.hpp"
#include "viscosity/Braginskii.hpp"

namespace billow::kernels {

//! SPH options read from the deck (docs/schemes/sph.md lists the keys).
struct SphParams {
    IdealGas eos{5.0 / 3.0};                //!< equation of state
    bool entropy = true;                    //!< evolve A (thesis eq. 1.60) instead of u (eq. 1.64)
    double neighbours = 295.0;              //!< target kernel-weighted neighbour number
    double h_tolerance = 1e-4;              //!< relative tolerance on the neighbour number
    bool cullen_dehnen = true;              //!< Cullen & Dehnen (2010) switch, else constant alpha
    double alpha = 1.0;                     //!< constant alpha, and the initial alpha of the switch
    double alpha_min = 0.025;               //!< floor of the switch
    double alpha_max = 1.0;                 //!< ceiling of the switch (eq. 2.18)
    double beta = 3.0;                      //!< signal-velocity factor (eq. 2.13)
    double decay_length = 4.0;              //!< l of eq. 2.19
    bool balsara = true;                    //!< Balsara shear limiter (eq. 2.14)
    bool conduction_time_dependent = false; //!< eq. 2.8 instead of a constant alpha_c
    double alpha_c = 1.0;                   //!< constant alpha_c
    double alpha_c_min = 0.0;               //!< floor of eq. 2.8
    double alpha_c_max = 1.0;               //!< ceiling of eq. 2.8
    double courant = 0.15;                  //!< C of eq. 2.20
    double acceleration_eta = 0.025;        //!< eta of the acceleration criterion
    double neighbour_step_ratio = 4.0;      //!< largest allowed dt_j / dt_i between neighbours
    PhysicalViscosity viscosity;            //!< physical viscosity (used when compiled in)
};

} // namespace billow::kernels
