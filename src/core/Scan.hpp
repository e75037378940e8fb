//! \brief Counts to offsets: the prefix scan every count-then-fill build uses (cell sort,
//! neighbour list, halo plan).
#pragma once

#include "core/Types.hpp"

#include <string>

namespace billow {

//! `v` holds count k at v(k + 1) and v(0) == 0; afterwards v(k) is the offset of entry k and
//! v(extent - 1) the total, which is also returned.
template <class Space, class View>
typename View::non_const_value_type countsToOffsets(const std::string& label, const View& v) {
    using Value = typename View::non_const_value_type;
    Value total = 0;
    Kokkos::parallel_scan(
        label, Kokkos::RangePolicy<Space>(0, v.extent(0)),
        KOKKOS_LAMBDA(const std::size_t k, Value& partial, const bool final) {
            partial += v(k);
            if (final)
                v(k) = partial;
        },
        total);
    return total;
}

} // namespace billow
