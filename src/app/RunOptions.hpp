//! \brief Every section of a deck, each as the options struct of the room that uses it, and
//! their reading (src/app/ReadOptions.cpp; docs/deck-reference.md lists the keys).
#pragma once

#include "analysis/KhiOptions.hpp"
#include "comm/Decomposition.hpp"
#include "core/Units.hpp"
#include "hydro/HydroOptions.hpp"
#include "hydro/SchemeRegistry.hpp"
#include "integrate/TimeOptions.hpp"
#include "io/Deck.hpp"
#include "io/Progress.hpp"
#include "mfm/MfmParams.hpp"
#include "scenes/SceneOptions.hpp"
#include "sph/SphParams.hpp"
#include "viscosity/Braginskii.hpp"

#include <string>

namespace billow {

//! `output:` where and how often a run writes its results (the run loop's options).
struct OutputOptions {
    std::string directory = "out";                      //!< output directory
    double snapshot_every = 0.0;                        //!< time between snapshots (0: first, last)
    int diagnostics_every = 1;                          //!< steps between diagnostics rows
    io::ProgressMode progress = io::ProgressMode::Auto; //!< auto | always | never
    double checkpoint_every = 3600.0; //!< wall-clock seconds between restart files (0: none)
};

//! All sections of a deck.
struct RunOptions {
    SceneOptions scene;                                   //!< scene
    HydroOptions hydro;                                   //!< hydro
    kernels::ArtificialViscosityOptions viscosity;        //!< viscosity
    kernels::ArtificialConductivityOptions conductivity;  //!< conductivity
    kernels::MfmOptions mfm;                              //!< mfm
    Units units;                                          //!< units
    kernels::PhysicalViscosityOptions physical_viscosity; //!< physical_viscosity
    analysis::KhiOptions analysis;                        //!< analysis
    TimeOptions time;                                     //!< time
    OutputOptions output;                                 //!< output
    ParallelOptions parallel;                             //!< parallel
};

//! Reads every section of `deck`, each value checked; rejects unknown sections and keys, and
//! records every resolved value (defaults included) in the deck.
RunOptions readRunOptions(io::Deck& deck);
//! Reads the `scene` section alone (billow analyse).
SceneOptions readSceneOptions(io::Deck& deck);
//! Reads the `analysis` section alone (billow analyse).
analysis::KhiOptions readKhiOptions(io::Deck& deck);

//! The compiled scheme variant a run needs.
SchemeVariant variantOf(const RunOptions& options);
//! The options of every scheme for a run: each scheme takes its own (Scheme::Params).
SchemeParams schemeParamsOf(const RunOptions& options);

} // namespace billow
