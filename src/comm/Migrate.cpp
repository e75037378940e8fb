//! \brief Migration of particles between ranks: grouped by destination, all fields at once.
#include "comm/Migrate.hpp"

#include "comm/RowExchange.hpp"

#include <string>
#include <vector>

namespace billow {

template <int Dim>
Index migrate(ParticleSet<Dim>& particles, const IndexView<>& owner, const Communicator& comm) {
    const Index n = particles.nLocal();
    const auto host_owner = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), owner);
    std::vector<Index> keep, leave;
    std::vector<std::size_t> send_counts(comm.size(), 0);
    for (Index i = 0; i < n; ++i)
        if (host_owner(i) == comm.rank())
            keep.push_back(i);
        else
            ++send_counts[host_owner(i)];
    for (int r = 0; r < comm.size(); ++r)
        if (r != comm.rank() && send_counts[r] > 0)
            for (Index i = 0; i < n; ++i)
                if (host_owner(i) == r)
                    leave.push_back(i);
    const std::vector<std::size_t> recv_counts = comm.exchangeCounts(send_counts);
    std::size_t arrivals = 0;
    for (const std::size_t c : recv_counts)
        arrivals += c;
    const Index n_keep = static_cast<Index>(keep.size());
    const Index n_new = n_keep + static_cast<Index>(arrivals);
    const auto keep_rows = Impl::indicesToDevice(keep, "billow::Migrate::keep");
    const auto leave_rows = Impl::indicesToDevice(leave, "billow::Migrate::leave");
    particles.forEachView([&](auto& view, FieldMask) {
        using View = std::decay_t<decltype(view)>;
        const std::size_t per_row = Impl::valuesPerRow(view);
        const auto kept = Impl::packRows(view, keep_rows);
        const auto sent = Impl::packRows(view, leave_rows);
        ExecSpace().fence();
        const auto received =
            Impl::exchangeRows<View>(comm, sent, per_row, send_counts, recv_counts);
        View next(view.label(), n_new);
        Impl::unpackRows(next, 0, kept);
        Impl::unpackRows(next, n_keep, received);
        view = next;
    });
    ExecSpace().fence();
    particles.resetLocal(n_new);
    return static_cast<Index>(leave.size());
}

template Index migrate(ParticleSet<1>&, const IndexView<>&, const Communicator&);
template Index migrate(ParticleSet<2>&, const IndexView<>&, const Communicator&);
template Index migrate(ParticleSet<3>&, const IndexView<>&, const Communicator&);

} // namespace billow
