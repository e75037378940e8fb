//! \brief Sums over particles that give the same bits on every CPU back end and thread count.
//!
//! Kokkos' parallel_reduce combines partial sums in an order that depends on the thread count.
//! Here the particles are cut into fixed blocks, each block is summed in index order, and the
//! block sums are added on the host in block order. On GPUs the order is the same too, but nvcc
//! contracts a * b + c into fused multiply-adds by default, so CPU and GPU agree to round-off.
#pragma once

#include "core/Types.hpp"

#include <array>
#include <string>

namespace billow {

//! Block length of the deterministic sum (fixed, so results never depend on the machine).
constexpr Index kReduceBlock = 2048;

//! Returns sum over i in [0, n) of the N values `f(i, out)` adds into out[0..N).
template <int N, class F>
std::array<double, N> deterministicSum(const char* label, Index n, const F& f) {
    const Index blocks = (n + kReduceBlock - 1) / kReduceBlock;
    Kokkos::View<double**, MemSpace> partial(std::string(label), blocks > 0 ? blocks : 1, N);
    Kokkos::parallel_for(
        label, Kokkos::RangePolicy<ExecSpace>(0, blocks), KOKKOS_LAMBDA(const Index b) {
            double sum[N];
            for (int k = 0; k < N; ++k)
                sum[k] = 0.0;
            const Index end = (b + 1) * kReduceBlock < n ? (b + 1) * kReduceBlock : n;
            for (Index i = b * kReduceBlock; i < end; ++i)
                f(i, sum);
            for (int k = 0; k < N; ++k)
                partial(b, k) = sum[k];
        });
    const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), partial);
    std::array<double, N> total{};
    for (Index b = 0; b < blocks; ++b)
        for (int k = 0; k < N; ++k)
            total[k] += host(b, k);
    return total;
}

} // namespace billow
