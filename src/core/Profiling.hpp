//! \brief A named Kokkos profiling region for the lifetime of a scope.
//!
//! ScopedRegion only exists from Kokkos 4.1; this works on 3.4 too.
#pragma once

#include <Kokkos_Core.hpp>

#include <string>

namespace billow {

//! Pushes `name` as a Kokkos profiling region; pops it on destruction.
class ScopedRegion {
public:
    //! Opens the region.
    explicit ScopedRegion(const std::string& name) { Kokkos::Profiling::pushRegion(name); }
    ScopedRegion(const ScopedRegion&) = delete;
    ScopedRegion& operator=(const ScopedRegion&) = delete;
    ~ScopedRegion() { Kokkos::Profiling::popRegion(); }
};

} // namespace billow
