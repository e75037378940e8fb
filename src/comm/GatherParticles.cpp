//! \brief Moving host particles between ranks: flat records of doubles, bucketed by ID range.
#include "comm/GatherParticles.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <type_traits>

namespace billow {

namespace {

static_assert(sizeof(std::int64_t) == sizeof(double), "IDs travel as 8-byte words");

// Per particle: 3 coordinates, 3 velocities, mass, u, support, id, then the extra columns.
std::size_t doublesPerParticle(const ParticleData& p) {
    std::size_t n = 3 + 3 + 1 + 1 + 1 + 1;
    for (const auto& e : p.extra)
        n += e.columns;
    return n;
}

void packRow(const ParticleData& p, std::size_t i, double* row) {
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

std::vector<double> packRows(const ParticleData& p) {
    const std::size_t per = doublesPerParticle(p);
    std::vector<double> rows(per * p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        packRow(p, i, rows.data() + per * i);
    return rows;
}

std::int64_t idOfRow(const double* row) {
    std::int64_t id;
    std::memcpy(&id, &row[9], sizeof(double));
    return id;
}

// Rows as packRow writes them, from the bytes that arrived.
std::vector<double> rowsOf(const std::vector<char>& bytes) {
    std::vector<double> rows(bytes.size() / sizeof(double));
    if (!rows.empty())
        std::memcpy(rows.data(), bytes.data(), rows.size() * sizeof(double));
    return rows;
}

// `like`'s metadata and dataset names, without its particles (a copy of `like` would hold
// a whole second set while the caller fills this one).
ParticleData emptyLike(const ParticleData& like) {
    ParticleData out;
    out.dimension = like.dimension;
    out.box = like.box;
    out.time = like.time;
    out.offset = like.offset;
    out.total = like.total;
    for (const auto& e : like.extra)
        out.extra.push_back({e.name, e.columns, {}});
    return out;
}

// The particles in `rows` (as packRow writes them), sorted by ID, with `like`'s metadata and
// dataset names. Takes the rows by value, so that a caller done with them moves them in and
// a snapshot's staging holds one packed copy, not two.
ParticleData unpackSorted(std::vector<double> rows, const ParticleData& like) {
    const std::size_t per = doublesPerParticle(like);
    const std::size_t n = rows.size() / per;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return idOfRow(&rows[per * a]) < idOfRow(&rows[per * b]);
    });

    ParticleData out = emptyLike(like);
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
        out.ids[k] = idOfRow(row);
        std::size_t at = 10;
        for (auto& e : out.extra)
            for (int c = 0; c < e.columns; ++c)
                e.data[e.columns * k + c] = row[at++];
    }
    return out;
}

// Splits [min ID, max ID] over all ranks into `comm.size()` ranges of equal width (the last
// may be narrower): rankOf(id) is the range holding id, the same function on every rank.
class IdRanges {
public:
    IdRanges(const std::vector<std::int64_t>& ids, const Communicator& comm) {
        constexpr long long none_lo = std::numeric_limits<long long>::max();
        constexpr long long none_hi = std::numeric_limits<long long>::min();
        const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
        const auto los = comm.allGather(ids.empty() ? none_lo : *lo);
        const auto his = comm.allGather(ids.empty() ? none_hi : *hi);
        _lo = *std::min_element(los.begin(), los.end());
        const long long top = *std::max_element(his.begin(), his.end());
        // Unsigned arithmetic: any two 64-bit IDs differ by less than 2^64.
        const std::uint64_t width = top >= _lo ? fromLo(top) : 0;
        const std::uint64_t per_rank = width / static_cast<std::uint64_t>(comm.size());
        _step = per_rank < std::numeric_limits<std::uint64_t>::max() ? per_rank + 1 : per_rank;
        _last = comm.size() - 1;
    }
    int rankOf(std::int64_t id) const {
        return static_cast<int>(std::min<std::uint64_t>(fromLo(id) / _step, _last));
    }

private:
    std::uint64_t fromLo(std::int64_t id) const {
        return static_cast<std::uint64_t>(id) - static_cast<std::uint64_t>(_lo);
    }
    long long _lo = 0;
    std::uint64_t _step = 1;
    std::uint64_t _last = 0;
};

// Sends each row of `rows` (`per` doubles each) to rank `dest[k]`; returns what arrives. On
// one rank every row stays where it is, so the rows come back untouched, without a copy; on
// several, `rows` is freed once the send buffer is packed (the peak is send and receive
// buffers, not three copies).
std::vector<double> sendRows(std::vector<double> rows, std::size_t per,
                             const std::vector<int>& dest, const Communicator& comm) {
    if (comm.size() == 1)
        return rows;
    const std::size_t n = dest.size(), ranks = comm.size(), row_bytes = per * sizeof(double);
    std::vector<std::size_t> counts(ranks, 0), offsets(ranks, 0);
    for (int r : dest)
        counts[r] += row_bytes;
    for (std::size_t r = 1; r < ranks; ++r)
        offsets[r] = offsets[r - 1] + counts[r - 1];
    std::vector<char> send(n * row_bytes);
    for (std::size_t k = 0; k < n; ++k) {
        std::memcpy(send.data() + offsets[dest[k]], rows.data() + per * k, row_bytes);
        offsets[dest[k]] += row_bytes;
    }
    std::vector<double>().swap(rows);
    std::vector<std::size_t> recv_counts;
    return rowsOf(comm.exchange(send, counts, recv_counts));
}

// values := values in `order`, `columns` values per row; one column's copy at a time.
template <class T>
void permuteRows(std::vector<T>& values, std::size_t columns,
                 const std::vector<std::size_t>& order) {
    if (values.empty())
        return;
    std::vector<T> out(values.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        for (std::size_t c = 0; c < columns; ++c)
            out[columns * k + c] = values[columns * order[k] + c];
    values.swap(out);
}

// `p` sorted by ID in place (the stable order unpackSorted gives), holding one extra dataset
// at a time instead of packed rows and a second set.
ParticleData sortedById(ParticleData p) {
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return p.ids[a] < p.ids[b]; });
    if (p.smoothing_length.empty())
        p.smoothing_length.assign(p.size(), 0.0); // as packRow and unpackSorted leave it
    permuteRows(p.coordinates, 3, order);
    permuteRows(p.velocities, 3, order);
    permuteRows(p.masses, 1, order);
    permuteRows(p.internal_energy, 1, order);
    permuteRows(p.smoothing_length, 1, order);
    permuteRows(p.ids, 1, order);
    for (auto& e : p.extra)
        permuteRows(e.data, static_cast<std::size_t>(e.columns), order);
    return p;
}

} // namespace

ParticleData orderById(ParticleData local, const Communicator& comm) {
    ParticleData block;
    if (comm.size() == 1) {
        block = sortedById(std::move(local));
    } else {
        const IdRanges ranges(local.ids, comm);
        std::vector<int> dest(local.size());
        for (std::size_t i = 0; i < local.size(); ++i)
            dest[i] = ranges.rankOf(local.ids[i]);
        std::vector<double> rows = packRows(local);
        const std::size_t per = doublesPerParticle(local);
        const ParticleData like = emptyLike(local);
        local = ParticleData(); // freed before the exchange
        block = unpackSorted(sendRows(std::move(rows), per, dest, comm), like);
    }
    const auto counts = comm.allGather(static_cast<long long>(block.size()));
    block.offset = 0;
    block.total = 0;
    for (int r = 0; r < comm.size(); ++r) {
        block.offset += r < comm.rank() ? counts[r] : 0;
        block.total += counts[r];
    }
    return block;
}

ParticleData gatherParticles(const ParticleData& local, const Communicator& comm) {
    // Rank 0 sorts what arrives, so `local` may be in any order (an orderById block arrives
    // sorted already, which the stable sort passes through quickly).
    std::vector<double> rows = packRows(local);
    if (comm.size() > 1) {
        std::vector<char> bytes(rows.size() * sizeof(double));
        if (!bytes.empty())
            std::memcpy(bytes.data(), rows.data(), bytes.size());
        std::vector<double>().swap(rows);
        rows = rowsOf(comm.gatherToRoot(bytes));
    }
    ParticleData all = unpackSorted(std::move(rows), local);
    all.offset = 0;
    all.total = 0;
    return all;
}

ParticleData rankShare(const ParticleData& all, const Communicator& comm) {
    const std::size_t n = all.size(), ranks = comm.size(), r = comm.rank();
    const std::size_t first = n * r / ranks, last = n * (r + 1) / ranks;
    ParticleData out = all;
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
    out.offset = first;
    out.total = n;
    return out;
}

std::optional<std::int64_t> duplicateId(const std::vector<std::int64_t>& ids,
                                        const Communicator& comm) {
    // Equal IDs fall in the same range, so each rank checks its own range alone.
    const IdRanges ranges(ids, comm);
    std::vector<double> rows(ids.size());
    std::vector<int> dest(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) {
        std::memcpy(&rows[k], &ids[k], sizeof(double));
        dest[k] = ranges.rankOf(ids[k]);
    }
    const std::vector<double> arrived = sendRows(std::move(rows), 1, dest, comm);
    std::vector<std::int64_t> mine(arrived.size());
    if (!mine.empty())
        std::memcpy(mine.data(), arrived.data(), arrived.size() * sizeof(double));
    std::sort(mine.begin(), mine.end());
    const auto dup = std::adjacent_find(mine.begin(), mine.end());
    // The smallest duplicate over all ranks, so that every rank reports the same one.
    const auto found = comm.allGather(dup != mine.end() ? 1 : 0);
    const auto value = comm.allGather(dup != mine.end() ? *dup : 0);
    for (int r = 0; r < comm.size(); ++r)
        if (found[r])
            return value[r];
    return std::nullopt;
}

std::vector<double> fetchById(const std::vector<std::int64_t>& wanted,
                              const std::vector<std::int64_t>& slice_ids,
                              const std::vector<double>& table, int columns,
                              const Communicator& comm) {
    const int ranks = comm.size();
    // Each rank's first ID; an empty rank takes its successor's, so the list stays sorted.
    auto firsts = comm.allGather(slice_ids.empty() ? std::numeric_limits<long long>::max()
                                                   : slice_ids.front());
    for (int r = ranks - 2; r >= 0; --r)
        firsts[r] = std::min(firsts[r], firsts[r + 1]);
    std::vector<int> owner(wanted.size());
    std::vector<double> requests(wanted.size());
    for (std::size_t k = 0; k < wanted.size(); ++k) {
        const auto it = std::upper_bound(firsts.begin(), firsts.end(), wanted[k]);
        owner[k] = it == firsts.begin() ? 0 : static_cast<int>(it - firsts.begin()) - 1;
        std::memcpy(&requests[k], &wanted[k], sizeof(double));
    }
    // Requests go out grouped by owner, in `wanted` order within each group.
    std::vector<std::size_t> order(wanted.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return owner[a] < owner[b]; });
    std::vector<double> grouped(wanted.size());
    std::vector<int> grouped_owner(wanted.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        grouped[k] = requests[order[k]];
        grouped_owner[k] = owner[order[k]];
    }
    std::vector<std::size_t> send_counts(ranks, 0);
    for (int r : grouped_owner)
        send_counts[r] += sizeof(double);
    std::vector<char> send(grouped.size() * sizeof(double));
    if (!send.empty())
        std::memcpy(send.data(), grouped.data(), send.size());
    std::vector<std::size_t> recv_counts;
    const std::vector<char> asked = comm.exchange(send, send_counts, recv_counts);

    // Answer each request with its row, in the order asked.
    const std::size_t row_bytes = columns * sizeof(double);
    std::vector<char> answer(asked.size() / sizeof(double) * row_bytes);
    bool missing = false;
    for (std::size_t k = 0; k < asked.size() / sizeof(double); ++k) {
        std::int64_t id;
        std::memcpy(&id, asked.data() + k * sizeof(double), sizeof(double));
        const auto it = std::lower_bound(slice_ids.begin(), slice_ids.end(), id);
        if (it == slice_ids.end() || *it != id) {
            missing = true;
            continue;
        }
        const std::size_t row = static_cast<std::size_t>(it - slice_ids.begin());
        std::memcpy(answer.data() + k * row_bytes, table.data() + row * columns, row_bytes);
    }
    if (comm.max(missing ? 1.0 : 0.0) > 0.0)
        throw std::runtime_error("billow: a particle ID asked for is on no rank");
    std::vector<std::size_t> answer_counts(ranks), reply_counts(ranks);
    for (int r = 0; r < ranks; ++r) {
        answer_counts[r] = recv_counts[r] / sizeof(double) * row_bytes;
        reply_counts[r] = send_counts[r] / sizeof(double) * row_bytes;
    }
    const std::vector<char> replies = comm.exchangeKnown(answer, answer_counts, reply_counts);
    std::vector<double> out(wanted.size() * columns);
    for (std::size_t k = 0; k < order.size(); ++k)
        std::memcpy(out.data() + order[k] * columns, replies.data() + k * row_bytes, row_bytes);
    return out;
}

} // namespace billow
