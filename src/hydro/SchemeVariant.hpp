//! \brief Which compiled variant of a scheme a run needs: the scheme and the options that change
//! a pass' pair body. Its name is built here alone, for the registry, messages and the log.
#pragma once

#include "mfm/MfmParams.hpp"

#include <string>

namespace billow {

//! The hydro scheme (hydro.scheme).
enum class SchemeKind {
    Sph, //!< smoothed particle hydrodynamics (src/hydro/sph/)
    Mfm  //!< meshless finite mass (src/hydro/mfm/)
};

//! The deck's name of a scheme.
constexpr const char* schemeName(SchemeKind kind) {
    return kind == SchemeKind::Sph ? "sph" : "mfm";
}

//! A scheme and the options compiled into its passes.
struct SchemeVariant {
    SchemeKind scheme = SchemeKind::Sph; //!< the scheme
    bool conduction = false;             //!< SPH: artificial conductivity in the pair body
    kernels::RiemannSolverKind riemann = kernels::RiemannSolverKind::Hllc; //!< MFM's solver
    bool viscosity = false; //!< physical viscosity in the pair bodies

    //! Whether two variants are the same compiled code.
    constexpr bool operator==(const SchemeVariant& o) const {
        return scheme == o.scheme && conduction == o.conduction && riemann == o.riemann &&
               viscosity == o.viscosity;
    }
};

//! "sph", "sph+conduction", "mfm+exact+viscosity", ...: the scheme, then each compiled option.
inline std::string variantName(const SchemeVariant& v) {
    std::string name = schemeName(v.scheme);
    if (v.conduction)
        name += "+conduction";
    if (v.riemann == kernels::RiemannSolverKind::Exact)
        name += "+exact";
    if (v.viscosity)
        name += "+viscosity";
    return name;
}

} // namespace billow
