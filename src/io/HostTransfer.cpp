//! \brief Host transfer of particles: snapshot layout out, initial conditions and checkpoints in.
#include "io/HostTransfer.hpp"

#include "comm/GatherParticles.hpp"
#include "core/InputError.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace billow::io {

namespace {

// Rows [0, n) of a View of rank 1, 2 or 3 as a row-major host array with 1, 3 or 9 columns
// (Gadget's layout: vectors always have 3 components, unused ones zero).
template <class View>
Dataset hostColumns(const char* name, const View& view, Index n) {
    const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    constexpr int rank = View::rank;
    const int columns = rank == 1 ? 1 : (rank == 2 ? 3 : 9);
    Dataset out{name, columns, std::vector<double>(static_cast<std::size_t>(n) * columns, 0.0)};
    for (Index i = 0; i < n; ++i) {
        if constexpr (rank == 1) {
            out.data[i] = static_cast<double>(host(i));
        } else if constexpr (rank == 2) {
            for (std::size_t d = 0; d < host.extent(1); ++d)
                out.data[3 * i + d] = host(i, d);
        } else {
            for (std::size_t d = 0; d < host.extent(1); ++d)
                for (std::size_t e = 0; e < host.extent(2); ++e)
                    out.data[9 * i + 3 * d + e] = host(i, d, e);
        }
    }
    return out;
}

// The row of each of the first n IDs of `id` in `all` (sorted by ID).
template <class IdView>
std::vector<std::size_t> rowsById(const IdView& id, Index n, const ParticleData& all,
                                  const std::string& source) {
    const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), id);
    std::vector<std::size_t> rows(n);
    for (Index i = 0; i < n; ++i) {
        const auto it = std::lower_bound(all.ids.begin(), all.ids.end(), host(i));
        if (it == all.ids.end() || *it != host(i))
            throw InputError(source + ": particle ID " + std::to_string(host(i)) +
                             " is missing from the restart file");
        rows[i] = static_cast<std::size_t>(it - all.ids.begin());
    }
    return rows;
}

// view(i) = row rows[i] of `data` (`columns` values per particle as hostColumns writes them),
// times `scale`.
template <class View>
void fromColumns(const View& view, Index n, const std::vector<double>& data, int columns,
                 const std::vector<std::size_t>& rows, double scale = 1.0) {
    auto host = Kokkos::create_mirror_view(view);
    constexpr int rank = View::rank;
    for (Index i = 0; i < n; ++i) {
        const double* row = data.data() + rows[i] * columns;
        if constexpr (rank == 1) {
            host(i) = static_cast<typename View::value_type>(scale * row[0]);
        } else if constexpr (rank == 2) {
            for (std::size_t d = 0; d < host.extent(1); ++d)
                host(i, d) = scale * row[d];
        } else {
            for (std::size_t d = 0; d < host.extent(1); ++d)
                for (std::size_t e = 0; e < host.extent(2); ++e)
                    host(i, d, e) = scale * row[3 * d + e];
        }
    }
    Kokkos::deep_copy(view, host);
}

// The same for a dataset read from a file.
template <class View>
void fromColumns(const View& view, Index n, const Dataset& data,
                 const std::vector<std::size_t>& rows) {
    fromColumns(view, n, data.data, data.columns, rows);
}

} // namespace

template <int Dim>
ParticleData toHost(const ParticleSet<Dim>& particles, const Box<Dim>& box, const double time,
                    const bool unwrapped) {
    const Index n = particles.nLocal();
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.x);
    const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.v);
    const auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.m);
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.h);
    const auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.id);
    ParticleData p;
    p.dimension = Dim;
    p.time = time;
    for (int d = 0; d < Dim; ++d)
        p.box.push_back(box.length[d]);
    p.coordinates.assign(3 * n, 0.0);
    p.velocities.assign(3 * n, 0.0);
    p.masses.resize(n);
    p.smoothing_length.resize(n);
    p.ids.resize(n);
    for (Index i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) {
            p.coordinates[3 * i + d] = box.periodic && !unwrapped ? box.wrap(x(i, d), d) : x(i, d);
            p.velocities[3 * i + d] = v(i, d);
        }
        p.masses[i] = m(i);
        p.smoothing_length[i] = 2.0 * h(i); // files hold the support radius (Gadget, yt)
        p.ids[i] = id(i);
    }
    particles.forEachOptionalView([&](const auto& view, Field field) {
        Dataset data = hostColumns(nameOf(field), view, n);
        if (field == Field::InternalEnergy)
            p.internal_energy = std::move(data.data);
        else
            p.extra.push_back(std::move(data));
    });
    if (p.internal_energy.empty())
        p.internal_energy.assign(n, 0.0);
    return p;
}

template <int Dim>
void addListState(ParticleData& p, const VectorView<Dim>& positions, const ScalarView<>& h) {
    const Index n = static_cast<Index>(h.extent(0));
    p.extra.push_back(hostColumns("ListPositions", positions, n));
    p.extra.push_back(hostColumns("ListSmoothingLength", h, n));
}

template <int Dim>
ParticleSet<Dim> particlesFromHost(const ParticleData& data, FieldMask fields,
                                   FieldMask ghost_fields, double default_h) {
    const Index n = static_cast<Index>(data.size());
    ParticleSet<Dim> p(n, fields, ghost_fields);
    auto x = Kokkos::create_mirror_view(p.x);
    auto v = Kokkos::create_mirror_view(p.v);
    auto m = Kokkos::create_mirror_view(p.m);
    auto h = Kokkos::create_mirror_view(p.h);
    auto id = Kokkos::create_mirror_view(p.id);
    for (Index i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) {
            x(i, d) = data.coordinates[3 * i + d];
            v(i, d) = data.velocities[3 * i + d];
        }
        m(i) = data.masses[i];
        h(i) = data.smoothing_length.empty() ? default_h : 0.5 * data.smoothing_length[i];
        id(i) = data.ids[i];
    }
    Kokkos::deep_copy(p.x, x);
    Kokkos::deep_copy(p.v, v);
    Kokkos::deep_copy(p.m, m);
    Kokkos::deep_copy(p.h, h);
    Kokkos::deep_copy(p.id, id);
    if (p.has(Field::InternalEnergy)) {
        auto u = Kokkos::create_mirror_view(p.scalar(Field::InternalEnergy));
        for (Index i = 0; i < n; ++i)
            u(i) = data.internal_energy[i];
        Kokkos::deep_copy(p.scalar(Field::InternalEnergy), u);
    }
    return p;
}

template <int Dim>
void setFromCheckpoint(ParticleSet<Dim>& p, const ParticleData& share, const std::string& source) {
    auto dataset = [&](const std::string& name) -> const Dataset& {
        for (const auto& d : share.extra)
            if (d.name == name)
                return d;
        throw InputError(source + ": the restart file has no PartType0/" + name +
                         ", which this run needs");
    };
    std::vector<std::size_t> rows = rowsById(p.id, p.nLocal(), share, source);
    // The list's positions and h first, to build the list the checkpointed run held.
    fromColumns(p.x, p.nLocal(), dataset("ListPositions").data, 3, rows);
    fromColumns(p.h, p.nLocal(), dataset("ListSmoothingLength").data, 1, rows);
    fromColumns(p.v, p.nLocal(), share.velocities, 3, rows);
    fromColumns(p.m, p.nLocal(), share.masses, 1, rows);
    p.forEachOptionalView([&](const auto& view, Field field) {
        if (field == Field::InternalEnergy)
            fromColumns(view, p.nLocal(), share.internal_energy, 1, rows);
        else
            fromColumns(view, p.nLocal(), dataset(nameOf(field)), rows);
    });
}

template <int Dim>
void setCurrentPositions(ParticleSet<Dim>& p, const ParticleData& share, const Communicator& comm) {
    const auto ids = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.id);
    const std::vector<std::int64_t> wanted(ids.data(), ids.data() + p.nLocal());
    std::vector<std::size_t> own(p.nLocal());
    std::iota(own.begin(), own.end(), std::size_t(0));
    fromColumns(p.x, p.nLocal(), fetchById(wanted, share.ids, share.coordinates, 3, comm), 3, own);
    // Files hold the support radius 2h; halving is exact.
    fromColumns(p.h, p.nLocal(), fetchById(wanted, share.ids, share.smoothing_length, 1, comm), 1,
                own, 0.5);
}

#define BILLOW_HOST_TRANSFER(Dim)                                                                  \
    template ParticleData toHost(const ParticleSet<Dim>&, const Box<Dim>&, double, bool);          \
    template void addListState(ParticleData&, const VectorView<Dim>&, const ScalarView<>&);        \
    template ParticleSet<Dim> particlesFromHost(const ParticleData&, FieldMask, FieldMask,         \
                                                double);                                           \
    template void setFromCheckpoint(ParticleSet<Dim>&, const ParticleData&, const std::string&);   \
    template void setCurrentPositions(ParticleSet<Dim>&, const ParticleData&, const Communicator&);
BILLOW_HOST_TRANSFER(1)
BILLOW_HOST_TRANSFER(2)
BILLOW_HOST_TRANSFER(3)
#undef BILLOW_HOST_TRANSFER

} // namespace billow::io
