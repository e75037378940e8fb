//! \brief MPI collectives behind Communicator, with their one-rank fallbacks.
#include "comm/Communicator.hpp"

// Open MPI's C++ bindings are deprecated and need their own library: use the C API only.
#define OMPI_SKIP_MPICXX 1
#include <mpi.h>

#include <climits>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>

namespace billow {

namespace {

// MPI's counts and displacements are ints: refuse a message that does not fit rather than
// send a truncated one.
std::vector<int> asInts(const std::vector<std::size_t>& counts, const char* remedy) {
    std::vector<int> out(counts.size());
    std::size_t total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
        total += counts[r];
        if (total > static_cast<std::size_t>(INT_MAX))
            throw std::runtime_error(std::string("billow: an MPI message exceeds 2^31 bytes; ") +
                                     remedy);
        out[r] = static_cast<int>(counts[r]);
    }
    return out;
}

std::vector<int> offsetsOf(const std::vector<int>& counts) {
    std::vector<int> offsets(counts.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r)
        offsets[r] = offsets[r - 1] + counts[r - 1];
    return offsets;
}

} // namespace

Communicator::Communicator(bool use_mpi) {
    if (!use_mpi)
        return;
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
        return;
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (finalised)
        return;
    _mpi = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &_size);
}

void Communicator::initialise(int& argc, char**& argv) {
    // Started without an MPI launcher: one rank, and no MPI library state (a singleton
    // MPI_Init costs start-up time and leaves allocations that leak checkers report).
    bool launched = false;
    for (const char* name :
         {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
        launched = launched || std::getenv(name) != nullptr;
    if (!launched)
        return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
}

void Communicator::finalise() {
    int initialised = 0, finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    if (initialised && !finalised)
        MPI_Finalize();
}

const Communicator& Communicator::world() {
    // Made on first use, after main's MPI_Init_thread.
    static const Communicator comm(true);
    return comm;
}

const Communicator& Communicator::self() {
    static const Communicator comm(false);
    return comm;
}

double Communicator::min(double value) const {
    double out = value;
    if (_mpi)
        MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    return out;
}

double Communicator::max(double value) const {
    double out = value;
    if (_mpi)
        MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return out;
}

long long Communicator::sum(long long value) const {
    long long out = value;
    if (_mpi)
        MPI_Allreduce(&value, &out, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    return out;
}

std::vector<double> Communicator::sumInRankOrder(const std::vector<double>& values) const {
    if (!_mpi || _size == 1)
        return values;
    // MPI_Allreduce may sum in any order; gather and add in rank order instead.
    const int n = static_cast<int>(values.size());
    std::vector<double> all(static_cast<std::size_t>(n) * _size);
    MPI_Allgather(values.data(), n, MPI_DOUBLE, all.data(), n, MPI_DOUBLE, MPI_COMM_WORLD);
    std::vector<double> out(values.size(), 0.0);
    for (int r = 0; r < _size; ++r)
        for (int k = 0; k < n; ++k)
            out[k] += all[static_cast<std::size_t>(r) * n + k];
    return out;
}

std::vector<long long> Communicator::allGather(long long value) const {
    std::vector<long long> out(_size, value);
    if (_mpi)
        MPI_Allgather(&value, 1, MPI_LONG_LONG, out.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD);
    return out;
}

std::vector<std::size_t>
Communicator::exchangeCounts(const std::vector<std::size_t>& send_counts) const {
    if (!_mpi)
        return send_counts;
    std::vector<unsigned long long> send(send_counts.begin(), send_counts.end());
    std::vector<unsigned long long> recv(_size);
    MPI_Alltoall(send.data(), 1, MPI_UNSIGNED_LONG_LONG, recv.data(), 1, MPI_UNSIGNED_LONG_LONG,
                 MPI_COMM_WORLD);
    return std::vector<std::size_t>(recv.begin(), recv.end());
}

std::vector<char> Communicator::exchange(const std::vector<char>& send,
                                         const std::vector<std::size_t>& send_counts,
                                         std::vector<std::size_t>& recv_counts) const {
    recv_counts = exchangeCounts(send_counts);
    return exchangeKnown(send, send_counts, recv_counts);
}

std::vector<char> Communicator::exchangeKnown(const std::vector<char>& send,
                                              const std::vector<std::size_t>& send_counts,
                                              const std::vector<std::size_t>& recv_counts) const {
    if (!_mpi)
        return send;
    const char* remedy = "use more ranks";
    const auto sc = asInts(send_counts, remedy);
    const auto rc = asInts(recv_counts, remedy);
    const auto so = offsetsOf(sc);
    const auto ro = offsetsOf(rc);
    std::vector<char> recv(std::accumulate(recv_counts.begin(), recv_counts.end(), std::size_t(0)));
    MPI_Alltoallv(send.data(), sc.data(), so.data(), MPI_BYTE, recv.data(), rc.data(), ro.data(),
                  MPI_BYTE, MPI_COMM_WORLD);
    return recv;
}

std::vector<char> Communicator::gatherToRoot(const std::vector<char>& bytes) const {
    if (!_mpi || _size == 1)
        return bytes;
    const std::vector<long long> sizes = allGather(static_cast<long long>(bytes.size()));
    std::vector<std::size_t> counts(sizes.begin(), sizes.end());
    // Only the KHI diagnostics gather all particles on rank 0 (docs/parallel.md).
    const auto c = asInts(counts, "analysis.khi gathers every particle on rank 0, which "
                                  "this many particles exceed; set analysis.khi: false and "
                                  "run billow analyse on the snapshots");
    const auto o = offsetsOf(c);
    std::vector<char> out(_rank == 0 ? static_cast<std::size_t>(o.back() + c.back()) : 0);
    MPI_Gatherv(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, out.data(), c.data(),
                o.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
    return out;
}

std::vector<char> Communicator::broadcast(const std::vector<char>& bytes) const {
    if (!_mpi || _size == 1)
        return bytes;
    long long n = static_cast<long long>(bytes.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    std::vector<char> out = _rank == 0 ? bytes : std::vector<char>(static_cast<std::size_t>(n));
    asInts({out.size()}, "a broadcast this large is not supported");
    MPI_Bcast(out.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD);
    return out;
}

void Communicator::abort(int code) const {
    if (_mpi)
        MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

} // namespace billow
