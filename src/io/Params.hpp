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
    std::string scheme = "density";     //!< hydro scheme
    std::string kernel = "wendland_c6"; //!< smoothing kernel
    double neighbours = 295.0;          //!< target neighbour number inside the support radius
    double search_skin = 0.1;           //!< relative margin on the neighbour-search radius

    //! Reads `hydro`.
    static HydroParams read(Deck& deck);
};

//! `time:` integration span and step control.
struct TimeParams {
    double begin = 0.0;       //!< start time (default: the IC file's Time, else 0)
    bool begin_given = false; //!< whether the deck set time.begin
    double end = 0.0;         //!< end time
    double courant = 0.15;    //!< Courant factor
    int max_steps = 0;        //!< stop after this many steps (0: no limit)

    //! Reads `time`.
    static TimeParams read(Deck& deck);
};

//! `output:` where and how often results are written.
struct OutputParams {
    std::string directory = "out"; //!< output directory
    double snapshot_every = 0.0;   //!< time between snapshots (0: first and last only)
    int diagnostics_every = 1;     //!< steps between diagnostics rows
    std::string progress = "auto"; //!< progress line: auto | always | never

    //! Reads `output`.
    static OutputParams read(Deck& deck);
};

//! All sections of a deck.
struct RunConfig {
    SceneParams scene;   //!< scene section
    HydroParams hydro;   //!< hydro section
    TimeParams time;     //!< time section
    OutputParams output; //!< output section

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
