//! \brief Gathering particles on rank 0: flat byte records, then a stable sort by ID.
#include "comm/GatherParticles.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <type_traits>

namespace billow {

namespace {

// Per particle: 3 coordinates, 3 velocities, mass, u, support, id, then the extra columns.
std::size_t doublesPerParticle(const io::ParticleData& p) {
    std::size_t n = 3 + 3 + 1 + 1 + 1 + 1;
    for (const auto& e : p.extra)
        n += e.columns;
    return n;
}

std::vector<char> pack(const io::ParticleData& p) {
    const std::size_t per = doublesPerParticle(p), n = p.size();
    std::vector<double> rows(per * n);
    for (std::size_t i = 0; i < n; ++i) {
        double* row = rows.data() + per * i;
        for (int d = 0; d < 3; ++d) {
            row[d] = p.coordinates[3 * i + d];
            row[3 + d] = p.velocities[3 * i + d];
        }
        row[6] = p.masses[i];
        row[7] = p.internal_energy[i];
        row[8] = p.smoothing_length.empty() ? 0.0 : p.smoothing_length[i];
        std::memcpy(&row[9], &p.ids[i], sizeof(double)); // the bits of the 64-bit ID
        std::size_t at = 10;
        for (const auto& e : p.extra)
            for (int c = 0; c < e.columns; ++c)
                row[at++] = e.data[e.columns * i + c];
    }
    std::vector<char> bytes(rows.size() * sizeof(double));
    if (!bytes.empty())
        std::memcpy(bytes.data(), rows.data(), bytes.size());
    return bytes;
}

} // namespace

io::ParticleData gatherParticles(const io::ParticleData& local, const Communicator& comm) {
    static_assert(sizeof(std::int64_t) == sizeof(double), "IDs travel as 8-byte words");
    const std::vector<char> bytes = comm.gatherToRoot(pack(local));
    io::ParticleData out = local;
    const std::size_t per = doublesPerParticle(local);
    const std::size_t n = comm.root() ? bytes.size() / (per * sizeof(double)) : 0;
    std::vector<double> rows(per * n);
    if (n > 0)
        std::memcpy(rows.data(), bytes.data(), rows.size() * sizeof(double));
    std::vector<std::int64_t> ids(n);
    for (std::size_t i = 0; i < n; ++i)
        std::memcpy(&ids[i], &rows[per * i + 9], sizeof(double));
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });

    out.coordinates.assign(3 * n, 0.0);
    out.velocities.assign(3 * n, 0.0);
    out.masses.resize(n);
    out.internal_energy.resize(n);
    out.ids.resize(n);
    out.smoothing_length.resize(n);
    for (auto& e : out.extra)
        e.data.assign(static_cast<std::size_t>(e.columns) * n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        const double* row = rows.data() + per * order[k];
        for (int d = 0; d < 3; ++d) {
            out.coordinates[3 * k + d] = row[d];
            out.velocities[3 * k + d] = row[3 + d];
        }
        out.masses[k] = row[6];
        out.internal_energy[k] = row[7];
        out.smoothing_length[k] = row[8];
        out.ids[k] = ids[order[k]];
        std::size_t at = 10;
        for (auto& e : out.extra)
            for (int c = 0; c < e.columns; ++c)
                e.data[e.columns * k + c] = row[at++];
    }
    return out;
}

io::ParticleData rankShare(const io::ParticleData& all, const Communicator& comm) {
    const std::size_t n = all.size(), ranks = comm.size(), r = comm.rank();
    const std::size_t first = n * r / ranks, last = n * (r + 1) / ranks;
    io::ParticleData out = all;
    auto slice = [&](auto& values, std::size_t columns) {
        if (values.empty())
            return;
        std::remove_reference_t<decltype(values)> part(values.begin() + first * columns,
                                                       values.begin() + last * columns);
        values.swap(part);
    };
    slice(out.coordinates, 3);
    slice(out.velocities, 3);
    slice(out.masses, 1);
    slice(out.internal_energy, 1);
    slice(out.smoothing_length, 1);
    slice(out.ids, 1);
    for (auto& e : out.extra)
        slice(e.data, e.columns);
    return out;
}

} // namespace billow
