//! \brief Host-side particle arrays in the Gadget layout: what initial conditions produce and
//! snapshots consume, independent of the dimension template.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace billow {

//! One named per-particle dataset, `columns` values per particle, row-major.
struct Dataset {
    std::string name;         //!< e.g. "Density" (written under /PartType0)
    int columns = 1;          //!< 1 for scalars, 3 for vectors
    std::vector<double> data; //!< rows * columns values
};

//! Gas particles on the host. Vectors always have 3 columns (unused ones zero), as in Gadget.
//! On several ranks each holds a part of the whole set: `offset` and `total` place it.
struct ParticleData {
    int dimension = 3;                    //!< 1, 2 or 3
    std::vector<double> box;              //!< box length per dimension
    double time = 0.0;                    //!< simulation time
    std::vector<double> coordinates;      //!< N x 3
    std::vector<double> velocities;       //!< N x 3
    std::vector<double> masses;           //!< N
    std::vector<double> internal_energy;  //!< N, specific internal energy u
    std::vector<double> smoothing_length; //!< N kernel support radii (2h), or empty to derive
    std::vector<std::int64_t> ids;        //!< N
    std::vector<Dataset> extra;           //!< scheme fields (Density, Pressure, ...)
    std::size_t offset = 0; //!< where this part starts in the whole set (its file row)
    std::size_t total = 0;  //!< particles in the whole set, on all ranks; 0: this set is whole

    //! Number of particles held here.
    std::size_t size() const { return masses.size(); }
    //! Number of particles in the whole set.
    std::size_t globalSize() const { return total > 0 ? total : size(); }
};

} // namespace billow
