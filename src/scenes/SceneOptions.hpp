//! \brief The deck's `scene` section: geometry, gas and where the initial conditions come from.
#pragma once

#include <string>
#include <vector>

namespace billow {

//! `scene:` geometry, gas and the source of the initial conditions.
struct SceneOptions {
    int dimension = 3;        //!< 1, 2 or 3
    std::vector<double> box;  //!< box lengths; may come from the IC file instead
    bool periodic = true;     //!< periodic box (else open)
    double gamma = 5.0 / 3.0; //!< adiabatic index of the ideal gas
    std::string ic_file;      //!< initial_conditions.file (empty for a generator)
    std::string generator;    //!< initial_conditions.generator (empty for a file)
};

} // namespace billow
