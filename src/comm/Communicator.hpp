//! \brief The ranks of a run: MPI_COMM_WORLD when MPI is initialised, else one rank.
//!
//! The only place that calls MPI (with Halo.cpp and Migrate.cpp, which move particle data
//! through it, and io/Hdf5.cpp, which opens parallel files on MPI_COMM_WORLD). Every method is
//! collective: all ranks call it in the same order. Without MPI (unit tests, tools) each collective
//! returns its own input, so single-rank code takes the same path with no communication.
#pragma once

#include <cstddef>
#include <vector>

namespace billow {

//! A communicator over all ranks of the run.
class Communicator {
public:
    //! Starts MPI (threads funnelled: only the main thread calls it) when an MPI launcher
    //! (mpirun, mpiexec, srun) started the program; otherwise the run is one rank without
    //! MPI. Call first thing in main.
    static void initialise(int& argc, char**& argv);
    //! Ends MPI; call last thing in main.
    static void finalise();

    //! The run's communicator: every rank of MPI_COMM_WORLD, or one rank when MPI is not
    //! initialised.
    static const Communicator& world();
    //! This process alone, without communication (single-rank tools and tests).
    static const Communicator& self();

    //! This rank, in [0, size()).
    int rank() const { return _rank; }
    //! Number of ranks.
    int size() const { return _size; }
    //! Whether this is rank 0 (which prints and writes files).
    bool root() const { return _rank == 0; }
    //! Whether the ranks are MPI_COMM_WORLD (parallel HDF5 files open through MPI-IO on it).
    bool usesMpi() const { return _mpi; }

    //! Global minimum, maximum and sum (exact: integer or order-free reductions).
    double min(double value) const;
    double max(double value) const;
    long long sum(long long value) const;
    //! Element-wise sum over ranks of `values` (doubles summed in rank order, so the result is
    //! the same on every rank and every run).
    std::vector<double> sumInRankOrder(const std::vector<double>& values) const;
    //! Every rank's `value`, indexed by rank.
    std::vector<long long> allGather(long long value) const;

    //! Personalised all-to-all of bytes: rank r receives send[send_offsets[r] ...] of length
    //! send_counts[r] from each rank. Returns the received bytes, in rank order; `recv_counts`
    //! gives each source's count.
    std::vector<char> exchange(const std::vector<char>& send,
                               const std::vector<std::size_t>& send_counts,
                               std::vector<std::size_t>& recv_counts) const;
    //! exchange() when `recv_counts` is already known (the halo's plan holds it).
    std::vector<char> exchangeKnown(const std::vector<char>& send,
                                    const std::vector<std::size_t>& send_counts,
                                    const std::vector<std::size_t>& recv_counts) const;
    //! Counts for exchange(): how much each rank will send to this one.
    std::vector<std::size_t> exchangeCounts(const std::vector<std::size_t>& send_counts) const;
    //! Concatenation over ranks (in rank order) of each rank's `bytes`, on rank 0 only.
    std::vector<char> gatherToRoot(const std::vector<char>& bytes) const;
    //! Rank 0's `bytes` on every rank.
    std::vector<char> broadcast(const std::vector<char>& bytes) const;
    //! Stops every rank at once: a failure on one rank must not leave the others waiting.
    [[noreturn]] void abort(int code) const;

private:
    explicit Communicator(bool use_mpi);
    int _rank = 0;
    int _size = 1;
    bool _mpi = false;
};

} // namespace billow
