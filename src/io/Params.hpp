//! \brief The deck's sections as Params structs with defaults; docs/deck-reference.md lists them.
#pragma once

#include "io/Deck.hpp"

#include <string>
#include <vector>

namespace billow::io {

//! `scene:` geometry, gas and where the initial conditions come from.
struct SceneParams {
    int dimension = 3;        //!< 1, 2 or 3
    std::vector<double> box;  //!< box lengths; may come from the IC file instead
    bool periodic = true;     //!< periodic box (else open)
    double gamma = 5.0 / 3.0; //!< adiabatic index of the ideal gas
    std::string ic_file;      //!< initial_conditions.file (empty for a generator)
    std::string generator;    //!< initial_conditions.generator (empty for a file)

    //! Reads `scene`; the generator's own keys are read by the generator.
    static SceneParams read(Deck& deck);
};

//! `hydro:` scheme and smoothing kernel.
struct HydroParams {
    std::string scheme = "sph";             //!< hydro scheme
    std::string kernel = "wendland_c6";     //!< smoothing kernel
    double neighbours = 295.0;              //!< target neighbour number inside the support radius
    double search_skin = 0.1;               //!< relative margin on the neighbour-search radius
    std::string neighbour_list = "indices"; //!< the list's form: indices | bits | cells
    std::string formulation = "entropy";    //!< evolved thermal variable: entropy | energy
    double h_tolerance = 1e-4;              //!< relative tolerance on the neighbour number
    int h_max_iterations = 50;              //!< iterations of the h solver before it gives up

    //! Reads `hydro`.
    static HydroParams read(Deck& deck);
};

//! `viscosity:` artificial viscosity (thesis eq. 2.11-2.19).
struct ViscosityParams {
    std::string mode = "cullen_dehnen"; //!< constant | cullen_dehnen
    double alpha = 1.0;                 //!< constant alpha; initial alpha of the switch
    double alpha_min = 0.025;           //!< floor of the switch
    double alpha_max = 1.0;             //!< ceiling of the switch
    double beta = 3.0;                  //!< signal-velocity factor (eq. 2.13)
    double decay_length = 4.0;          //!< l of eq. 2.19
    bool balsara = true;                //!< Balsara shear limiter (eq. 2.14)

    //! Reads `viscosity`.
    static ViscosityParams read(Deck& deck);
};

//! `conductivity:` artificial conductivity (thesis eq. 2.6-2.9).
struct ConductivityParams {
    std::string mode = "constant"; //!< off | constant | time_dependent
    double alpha = 1.0;            //!< constant alpha_c
    double alpha_min = 0.0;        //!< floor of the time-dependent alpha_c
    double alpha_max = 1.0;        //!< ceiling of the time-dependent alpha_c

    //! Reads `conductivity`.
    static ConductivityParams read(Deck& deck);
};

//! `mfm:` meshless finite mass (thesis section 1.3 and 2.4).
struct MfmParams {
    std::string limiter = "springel";  //!< springel (eq. 2.22-2.24) | gizmo (eq. 2.25-2.26)
    std::string riemann = "hllc";      //!< hllc | exact
    double beta_min = 1.0;             //!< beta_min of eq. 2.26
    double beta_max = 2.0;             //!< beta_max of eq. 2.26
    double condition_critical = 100.0; //!< N_cond^crit of eq. 2.26
    double condition_danger = 1000.0;  //!< N_cond above which B_i becomes isotropic

    //! Reads `mfm`.
    static MfmParams read(Deck& deck);
};

//! `units:` the internal unit system in cgs (thesis table 2.1) and the gas' mean molecular
//! weight; used where temperatures or physical viscosities enter.
struct UnitsParams {
    double mass_in_g = 1.989e43;                             //!< one mass unit (1e10 Msun)
    double length_in_cm = 3.086e21;                          //!< one length unit (kpc)
    double velocity_in_cm_per_s = 1e5;                       //!< one velocity unit (km/s)
    double mean_molecular_weight = 4.0 / (1.0 + 3.0 * 0.76); //!< mu (neutral, X = 0.76)

    //! Reads `units`.
    static UnitsParams read(Deck& deck);
};

//! `physical_viscosity:` Navier-Stokes shear and bulk viscosity (thesis chapter 4).
struct PhysicalViscosityParams {
    std::string mode = "off";         //!< off | braginskii (eq. 4.3) | constant
    double shear_fraction = 1.0;      //!< braginskii: fraction of eta (thesis table 4.1)
    double temperature = 0.0;         //!< braginskii: fixed T in K (0: each particle's T)
    double coulomb_logarithm = 37.8;  //!< braginskii: ln Lambda (Sijacki & Springel 2006)
    double shear_viscosity = 0.0;     //!< constant: eta in internal units
    double bulk_ratio = 0.0;          //!< zeta / eta
    double diffusion_courant = 0.125; //!< C of dt <= C h^2 / nu

    //! Reads `physical_viscosity`.
    static PhysicalViscosityParams read(Deck& deck);
};

//! `analysis:` the thesis' KHI diagnostics (chapters 3-4), at every snapshot when `khi` is on
//! and in `billow analyse`; bin counts and thresholds default to the thesis' values.
struct AnalysisParams {
    bool khi = false;                //!< compute the KHI diagnostics during the run
    double wavelength = 0.0;         //!< lambda of eq. 3.1-3.3 (0: L_x / 2)
    double interface = 0.0;          //!< y_int, above the box centre (0: L_y / 4)
    std::string mode_sum = "thesis"; //!< thesis: upper half (eq. 3.1-3.4) | mcnally: both halves
    int height_bins = 100;           //!< y bins of the billow height (section 3.1)
    double purity = 0.95;            //!< colour purity of the billow's top and bottom bins
    int width_density_bins = 20;     //!< density bins of the interface thresholds (3.5.1)
    int width_bins = 115;            //!< y bins of the interface width (3.5.1)
    double mixed_threshold = 0.1;    //!< fraction of the density jump for "mixed" (3.5.2)
    int erf_bins = 127;              //!< y bins of the erf fit (eq. 3.5, section 3.6)
    double erf_until = 4.0;          //!< last time averaged into the effective viscosity
    double growth_from = 0.0;        //!< start of the ln M and ln E_y fit window
    double growth_to = 0.0;          //!< end of the fit window (0: the last snapshot)

    //! Reads `analysis`.
    static AnalysisParams read(Deck& deck);
};

//! `time:` integration span and step control.
struct TimeParams {
    double begin = 0.0;                //!< start time (default: the IC file's Time, else 0)
    bool begin_given = false;          //!< whether the deck set time.begin
    double end = 0.0;                  //!< end time
    double courant = 0.15;             //!< Courant factor
    int max_steps = 0;                 //!< stop after this many steps (0: no limit)
    std::string step_mode = "block";   //!< block (individual power-of-two steps) | global
    double max_dt = 0.0;               //!< longest step (0: the output interval)
    double acceleration_eta = 0.025;   //!< eta of dt = sqrt(2 eta h / |a|)
    bool wake_up = true;               //!< wake-up limiter (thesis eq. 2.21)
    double wake_up_factor = 3.0;       //!< f_w of eq. 2.21
    double neighbour_step_ratio = 4.0; //!< largest step ratio between neighbours

    //! Reads `time`.
    static TimeParams read(Deck& deck);
};

//! `output:` where and how often results are written.
struct OutputParams {
    std::string directory = "out";    //!< output directory
    double snapshot_every = 0.0;      //!< time between snapshots (0: first and last only)
    int diagnostics_every = 1;        //!< steps between diagnostics rows
    std::string progress = "auto";    //!< progress line: auto | always | never
    double checkpoint_every = 3600.0; //!< wall-clock seconds between restart files (0: none)

    //! Reads `output`.
    static OutputParams read(Deck& deck);
};

//! `parallel:` how the ranks share the work (MPI; ignored on one rank).
struct ParallelParams {
    double imbalance = 1.1; //!< bisect the domains again when max work / mean work exceeds this

    //! Reads `parallel`.
    static ParallelParams read(Deck& deck);
};

//! All sections of a deck.
struct RunConfig {
    SceneParams scene;                          //!< scene section
    HydroParams hydro;                          //!< hydro section
    ViscosityParams viscosity;                  //!< viscosity section
    ConductivityParams conductivity;            //!< conductivity section
    MfmParams mfm;                              //!< mfm section
    UnitsParams units;                          //!< units section
    PhysicalViscosityParams physical_viscosity; //!< physical_viscosity section
    AnalysisParams analysis;                    //!< analysis section
    TimeParams time;                            //!< time section
    OutputParams output;                        //!< output section
    ParallelParams parallel;                    //!< parallel section

    //! Reads every section; rejects unknown sections and keys.
    static RunConfig read(Deck& deck);
};

//! Names accepted by `hydro.kernel`.
const std::vector<std::string>& kernelNames();
//! Names accepted by `hydro.scheme`.
const std::vector<std::string>& schemeNames();
//! Names accepted by `scene.initial_conditions.generator`.
const std::vector<std::string>& generatorNames();

} // namespace billow::io
