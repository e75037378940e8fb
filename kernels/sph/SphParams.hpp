//! \brief The SPH options: the deck's `viscosity` and `conductivity` sections as the structs the
//! SPH passes own, and SphParams, the trivially copyable whole that the pass functors carry to
//! the device. Options that change the pair body are template parameters of the passes instead
//! (conduction on or off, physical viscosity on or off).
#pragma once

#include "TimeStepLimit.hpp"
#include "eos/IdealGas.hpp"
#include "viscosity/Braginskii.hpp"

namespace billow::kernels {

//! The evolved thermal variable (deck key hydro.formulation).
enum class Formulation {
    Entropy, //!< A, thesis eq. 1.60
    Energy   //!< u, eq. 1.64
};

//! How the artificial viscosity's alpha is chosen (viscosity.mode).
enum class ViscositySwitch {
    Constant,    //!< alpha fixed
    CullenDehnen //!< Cullen & Dehnen (2010) switch, eq. 2.15-2.19
};

//! The artificial conductivity (conductivity.mode).
enum class ConductivityMode {
    Off,          //!< none: the pair body has no conduction term
    Constant,     //!< alpha_c fixed
    TimeDependent //!< eq. 2.8
};

//! The deck's `viscosity` section: artificial viscosity (thesis eq. 2.11-2.19).
struct ArtificialViscosityOptions {
    ViscositySwitch mode = ViscositySwitch::CullenDehnen; //!< constant | cullen_dehnen
    double alpha = 1.0;        //!< constant alpha, and the initial alpha of the switch
    double alpha_min = 0.025;  //!< floor of the switch
    double alpha_max = 1.0;    //!< ceiling of the switch (eq. 2.18)
    double beta = 3.0;         //!< signal-velocity factor (eq. 2.13)
    double decay_length = 4.0; //!< l of eq. 2.19
    bool balsara = true;       //!< Balsara shear limiter (eq. 2.14)
};

//! The deck's `conductivity` section: artificial conductivity (thesis eq. 2.6-2.9).
struct ArtificialConductivityOptions {
    ConductivityMode mode = ConductivityMode::Constant; //!< off | constant | time_dependent
    double alpha = 1.0;                                 //!< constant alpha_c
    double alpha_min = 0.0;                             //!< floor of eq. 2.8
    double alpha_max = 1.0;                             //!< ceiling of eq. 2.8
};

//! Everything the SPH passes read at run time (docs/schemes/sph.md lists the keys).
struct SphParams {
    IdealGas eos{5.0 / 3.0};                         //!< equation of state (scene.gamma)
    Formulation formulation = Formulation::Entropy;  //!< hydro.formulation
    double neighbours = 295.0;                       //!< target kernel-weighted neighbour number
    double h_tolerance = 1e-4;                       //!< relative tolerance on it
    int h_max_iterations = 50;                       //!< h iterations before giving up (host)
    ArtificialViscosityOptions artificial_viscosity; //!< viscosity section
    ArtificialConductivityOptions conductivity;      //!< conductivity section
    StepCriteria steps;                              //!< time.courant and the other criteria
    PhysicalViscosity physical_viscosity;            //!< used when compiled in (chapter 4)

    //! Whether A is evolved (else u).
    BILLOW_FUNCTION bool entropy() const { return formulation == Formulation::Entropy; }
};

} // namespace billow::kernels
