//! \brief Neighbour rebuild, drift, totals and host transfer of HydroDriver.
#include "hydro/HydroDriver.hpp"

#include "Math.hpp"
#include "comm/GatherParticles.hpp"
#include "comm/Migrate.hpp"
#include "core/Reduce.hpp"
#include "io/InputError.hpp"
#include "neighbors/PeriodicLayout.hpp"

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

namespace billow {

template <int Dim>
HydroDriver<Dim>::HydroDriver(const Box<Dim>& box, ParticleSet<Dim> particles, double skin,
                              NeighborCriterion criterion, const Communicator& comm,
                              double imbalance, NeighborStorage storage)
    : _box(box), _particles(std::move(particles)), _skin(skin), _criterion(criterion), _comm(comm),
      _imbalance(imbalance), _storage(storage) {}

namespace Impl {

template <int Dim>
void wrapPositions(const VectorView<Dim>& x, Index n, const Box<Dim>& box) {
    Kokkos::parallel_for(
        "billow::HydroDriver::wrap", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i) {
            for (int d = 0; d < Dim; ++d)
                x(i, d) = box.wrap(x(i, d), d);
        });
}

template <int Dim>
void searchRadius(const ScalarView<>& h, const ScalarView<>& radius, Index n, double factor) {
    Kokkos::parallel_for(
        "billow::HydroDriver::radius", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i) { radius(i) = factor * h(i); });
}

// Over all ranks: the lower (or upper) corner of the particles' bounding box.
template <int Dim>
kernels::Vec<Dim> extremum(const VectorView<Dim>& x, Index n, bool upper,
                           const Communicator& comm) {
    kernels::Vec<Dim> e;
    for (int d = 0; d < Dim; ++d) {
        double value = 0.0;
        if (upper)
            Kokkos::parallel_reduce(
                "billow::HydroDriver::bounds", Kokkos::RangePolicy<ExecSpace>(0, n),
                KOKKOS_LAMBDA(const Index i, double& m) { m = x(i, d) > m ? x(i, d) : m; },
                Kokkos::Max<double>(value));
        else
            Kokkos::parallel_reduce(
                "billow::HydroDriver::bounds", Kokkos::RangePolicy<ExecSpace>(0, n),
                KOKKOS_LAMBDA(const Index i, double& m) { m = x(i, d) < m ? x(i, d) : m; },
                Kokkos::Min<double>(value));
        e[d] = upper ? comm.max(value) : comm.min(value);
    }
    return e;
}

// Rows [0, n) of a View of rank 1, 2 or 3 as a row-major host array with 1, 3 or 9 columns
// (Gadget's layout: vectors always have 3 components, unused ones zero).
template <class View>
io::Dataset hostColumns(const char* name, const View& view, Index n) {
    const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    constexpr int rank = View::rank;
    const int columns = rank == 1 ? 1 : (rank == 2 ? 3 : 9);
    io::Dataset out{name, columns, std::vector<double>(static_cast<std::size_t>(n) * columns, 0.0)};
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
std::vector<std::size_t> rowsById(const IdView& id, Index n, const io::ParticleData& all,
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
void fromColumns(const View& view, Index n, const io::Dataset& data,
                 const std::vector<std::size_t>& rows) {
    fromColumns(view, n, data.data, data.columns, rows);
}

} // namespace Impl

template <int Dim>
void HydroDriver<Dim>::restore(const io::ParticleData& share, const std::string& source) {
    auto dataset = [&](const std::string& name) -> const io::Dataset& {
        for (const auto& d : share.extra)
            if (d.name == name)
                return d;
        throw InputError(source + ": the restart file has no PartType0/" + name +
                         ", which this run needs");
    };
    auto& p = _particles;
    std::vector<std::size_t> rows = Impl::rowsById(p.id, p.nLocal(), share, source);
    // The list's positions and h first, to build the list the checkpointed run held.
    Impl::fromColumns(p.x, p.nLocal(), dataset("ListPositions").data, 3, rows);
    Impl::fromColumns(p.h, p.nLocal(), dataset("ListSmoothingLength").data, 1, rows);
    Impl::fromColumns(p.v, p.nLocal(), share.velocities, 3, rows);
    Impl::fromColumns(p.m, p.nLocal(), share.masses, 1, rows);
    p.forEachOptionalView([&](const auto& view, Field field) {
        if (field == Field::InternalEnergy)
            Impl::fromColumns(view, p.nLocal(), share.internal_energy, 1, rows);
        else
            Impl::fromColumns(view, p.nLocal(), dataset(nameOf(field)), rows);
    });
    rebuildNeighbors();
    // Migration moved the locals to their owners: fetch their rows from the ranks that read
    // them.
    const auto ids = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.id);
    const std::vector<std::int64_t> wanted(ids.data(), ids.data() + p.nLocal());
    std::vector<std::size_t> own(p.nLocal());
    std::iota(own.begin(), own.end(), std::size_t(0));
    Impl::fromColumns(p.x, p.nLocal(), fetchById(wanted, share.ids, share.coordinates, 3, _comm), 3,
                      own);
    // Files hold the support radius 2h; halving is exact.
    Impl::fromColumns(p.h, p.nLocal(),
                      fetchById(wanted, share.ids, share.smoothing_length, 1, _comm), 1, own, 0.5);
    billow::updateGhosts(_particles, _box, _halo, FieldBit::Position | FieldBit::SmoothingLength);
}

template <int Dim>
void HydroDriver<Dim>::rebuildNeighbors(bool reorder) {
    ScopedRegion region("billow::HydroDriver::rebuildNeighbors");
    if (_box.periodic)
        Impl::wrapPositions<Dim>(_particles.x, _particles.nLocal(), _box);

    if (reorder && _comm.size() > 1)
        distribute();
    const Index n = _particles.nLocal();

    const double factor = searchFactor();
    const double width = searchWidth();

    // Every rank uses the same grid (the box, or all particles' bounding box), so that list
    // rows keyed by ID come out in the same order whatever the decomposition. Along a periodic
    // dimension at least kNearestImageBox search radii long, the grid wraps and pairs are
    // nearest images (no ghost copies); a shorter one, where two images of a particle could
    // lie within reach, keeps a halo of shifted copies one radius wide on either side.
    unsigned wrap = 0;
    kernels::Vec<Dim> lo, hi;
    if (_box.periodic) {
        const PeriodicLayout<Dim> layout = periodicLayout(_box, width);
        wrap = layout.wrap;
        lo = layout.lo;
        hi = layout.hi;
    } else {
        lo = Impl::extremum<Dim>(_particles.x, n, false, _comm);
        hi = Impl::extremum<Dim>(_particles.x, n, true, _comm);
        for (int d = 0; d < Dim; ++d)
            hi[d] = hi[d] > lo[d] ? hi[d] + 1e-12 * (hi[d] - lo[d]) : lo[d] + width;
    }
    // Cap cells near the particle count: more cells than particles only costs memory.
    const long max_cells = 4L * nGlobal() + 64;
    const auto grid = CellGrid<Dim>::make(lo, hi, width, max_cells, 2, wrap);
    if (reorder)
        _particles.permuteLocal(cellSort<Dim>(_particles.x, n, grid).sorted);

    _halo = buildHaloPlan(_particles, _box, width, _domains, _comm, wrap);
    billow::updateGhosts(_particles, _box, _halo,
                         FieldBit::Position | FieldBit::SmoothingLength | FieldBit::Id);

    const Index total = _particles.nTotal();
    _neighbors = {}; // freed before the new list is built, which needs as much again
    {
        // Held for the build only: afterwards a local's radius is factor h_built.
        ScalarView<> radius("billow::HydroDriver::radius", total);
        Impl::searchRadius<Dim>(_particles.h, radius, total, factor);
        _neighbors = buildNeighborList<Dim>(_particles.x, radius, n, total, grid, _criterion,
                                            _particles.id, _storage);
    }
    _x_built = VectorView<Dim>();
    if (_neighbors.storage != NeighborStorage::Cells) {
        _x_built = VectorView<Dim>("billow::HydroDriver::xBuilt", n);
        Kokkos::deep_copy(_x_built,
                          Kokkos::subview(_particles.x, std::make_pair(0, n), Kokkos::ALL));
    }
    _list_current = true;
    _h_built = ScalarView<>("billow::HydroDriver::hBuilt", n);
    Kokkos::deep_copy(_h_built, Kokkos::subview(_particles.h, std::make_pair(0, n)));
    _displacement = 0.0;
}

template <int Dim>
void HydroDriver<Dim>::distribute() {
    ScopedRegion region("billow::HydroDriver::distribute");
    const Index n = _particles.nLocal();
    // Each particle weighs 1 + its pairs in the last list (a Cells list: the candidates it
    // tests): the work of the passes.
    ScalarView<> weight("billow::HydroDriver::weight", n);
    const bool listed = _neighbors.n_query == n && n > 0;
    const auto list = _neighbors;
    Kokkos::parallel_for(
        "billow::HydroDriver::weight", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i) {
            weight(i) = 1.0 + (listed ? double(rowWork(list, i)) : 0.0);
        });
    const auto work = deterministicSum<1>(
        "billow::HydroDriver::work", n,
        KOKKOS_LAMBDA(const Index i, double* s) { s[0] += weight(i); });
    const double heaviest = _comm.max(work[0]);
    const double mean = _comm.sumInRankOrder(std::vector<double>{work[0]})[0] / _comm.size();
    if (!_decomposed || heaviest > _imbalance * mean) {
        kernels::Vec<Dim> lo, hi;
        if (_box.periodic) {
            for (int d = 0; d < Dim; ++d) {
                lo[d] = 0.0;
                hi[d] = _box.length[d];
            }
        } else {
            lo = Impl::extremum<Dim>(_particles.x, n, false, _comm);
            hi = Impl::extremum<Dim>(_particles.x, n, true, _comm);
        }
        _domains =
            Decomposition<Dim>::bisect(_particles.x, weight, n, lo, hi, _box.periodic, _comm);
        _decomposed = true;
    }
    migrate(_particles, _domains.owners(_particles.x, n), _comm);
    _halo = HaloPlan<Dim>{}; // the old plan's indices refer to the old locals
    _x_built = VectorView<Dim>();
    _list_current = false;
}

template <int Dim>
bool HydroDriver<Dim>::refreshNeighbors() {
    ScopedRegion region("billow::HydroDriver::refreshNeighbors");
    const Index n = _particles.nLocal();
    const auto x = _particles.x;
    const auto x0 = _x_built;
    const auto list = _neighbors;
    const bool cells = list.storage == NeighborStorage::Cells;
    double d2_max = 0.0;
    if (_list_current)
        Kokkos::parallel_reduce(
            "billow::HydroDriver::displacement", Kokkos::RangePolicy<ExecSpace>(0, n),
            KOKKOS_LAMBDA(const Index i, double& m) {
                double d2 = 0.0;
                for (int d = 0; d < Dim; ++d) {
                    const double built = cells ? list.xs(list.row_place(i), d) : x0(i, d);
                    d2 += (x(i, d) - built) * (x(i, d) - built);
                }
                m = d2 > m ? d2 : m;
            },
            Kokkos::Max<double>(d2_max));
    else
        d2_max = 1e300;
    // Every rank decides alike: a pair's two particles may live on different ranks.
    d2_max = _comm.max(d2_max);
    const double margin = 2.0 * math::sqrt(d2_max);
    const auto h = _particles.h;
    const auto h_built = _h_built;
    const double factor = searchFactor();
    Index too_wide = 1;
    if (d2_max < 1e300)
        Kokkos::parallel_reduce(
            "billow::HydroDriver::listValid", Kokkos::RangePolicy<ExecSpace>(0, n),
            KOKKOS_LAMBDA(const Index i, Index& bad) {
                // factor h_built(i) is the radius the list was built with, to the bit.
                bad += 2.0 * h(i) + margin > factor * h_built(i) ? 1 : 0;
            },
            too_wide);
    if (_comm.sum(too_wide) > 0) {
        rebuildNeighbors();
        return true;
    }
    _displacement = 0.5 * margin;
    billow::updateGhosts(_particles, _box, _halo, FieldBit::Position | FieldBit::SmoothingLength);
    return false;
}

template <int Dim>
VectorView<Dim> HydroDriver<Dim>::listPositions() const {
    if (_neighbors.storage != NeighborStorage::Cells)
        return _x_built;
    VectorView<Dim> built("billow::HydroDriver::listPositions", _particles.nLocal());
    const auto list = _neighbors;
    Kokkos::parallel_for(
        "billow::HydroDriver::listPositions", Kokkos::RangePolicy<ExecSpace>(0, built.extent(0)),
        KOKKOS_LAMBDA(const Index i) {
            for (int d = 0; d < Dim; ++d)
                built(i, d) = list.xs(list.row_place(i), d);
        });
    return built;
}

template <int Dim>
double HydroDriver<Dim>::searchWidth() const {
    const Index n = _particles.nLocal();
    double h_max = 0.0;
    const auto h = _particles.h;
    if (n > 0) // an empty rank has nothing to search for
        Kokkos::parallel_reduce(
            "billow::HydroDriver::hmax", Kokkos::RangePolicy<ExecSpace>(0, n),
            KOKKOS_LAMBDA(const Index i, double& m) { m = h(i) > m ? h(i) : m; },
            Kokkos::Max<double>(h_max));
    return searchFactor() * _comm.max(h_max);
}

namespace {
template <class View>
std::size_t bytesOf(const View& view) {
    return view.span() * sizeof(typename View::value_type);
}
} // namespace

template <int Dim>
std::size_t HydroDriver<Dim>::residentBytes() const {
    const auto& p = _particles;
    std::size_t bytes = bytesOf(p.x) + bytesOf(p.v) + bytesOf(p.m) + bytesOf(p.h) + bytesOf(p.id);
    p.forEachOptionalView([&](const auto& view, Field) { bytes += bytesOf(view); });
    bytes += _neighbors.bytes();
    bytes += bytesOf(_x_built) + bytesOf(_h_built) + bytesOf(_halo.source) + bytesOf(_halo.image);
    return bytes;
}

namespace Impl {

// How many of the allocated fields `fields` names.
template <int Dim>
std::size_t fieldCount(ParticleSet<Dim>& particles, FieldMask fields) {
    std::size_t n = 0;
    particles.forEachView([&](const auto&, FieldMask bit) { n += fields.has(bit) ? 1 : 0; });
    return n;
}

} // namespace Impl

template <int Dim>
void HydroDriver<Dim>::updateGhosts(FieldMask fields) {
    billow::updateGhosts(_particles, _box, _halo, fields);
    if (_comm.size() > 1) {
        const std::size_t rows = _halo.n_ghost * Impl::fieldCount(_particles, fields);
        _ghost_rows_received += rows;
        _ghost_rows_full += rows;
    }
}

template <int Dim>
void HydroDriver<Dim>::updateGhostsFor(FieldMask fields, const IndexView<>& rows) {
    if (_comm.size() == 1 || fields.empty()) {
        updateGhosts(fields);
        return;
    }
    // A full update when any rank's ghost region is not sized for the plan yet, or when the
    // rows cover over half the particles: they need most ghosts anyway, and the request round
    // would cost more than it saves. The choice is global, as both paths are collective; one
    // reduction (of integers, exact in doubles) decides it.
    const std::vector<double> counts = _comm.sumInRankOrder(std::vector<double>{
        static_cast<double>(rows.extent(0)), static_cast<double>(_particles.nLocal()),
        _particles.nGhost() != _halo.n_ghost ? 1.0 : 0.0});
    if (counts[2] > 0.0 || 2.0 * counts[0] > counts[1]) {
        updateGhosts(fields);
        return;
    }
    // Flag each ghost some row has as a neighbour. Concurrent rows may flag the same ghost:
    // the stores are atomic, and the flags are the same whatever the order.
    Kokkos::View<int*, MemSpace> needed("billow::HydroDriver::neededGhosts", _halo.n_ghost);
    const auto list = _neighbors;
    const Index n_local = _particles.nLocal();
    Kokkos::parallel_for(
        "billow::HydroDriver::flagGhosts", Kokkos::RangePolicy<ExecSpace>(0, rows.extent(0)),
        KOKKOS_LAMBDA(const Index k) {
            const auto flag = [&](const Index j) {
                if (j >= n_local)
                    Kokkos::atomic_exchange(&needed(j - n_local), 1);
            };
            forEachListed(list, rows(k), flag);
        });
    ExecSpace().fence();
    const HaloSubset subset = haloSubset(_halo, needed);
    billow::updateGhosts(_particles, _box, _halo, fields, subset);
    const std::size_t fields_sent = Impl::fieldCount(_particles, fields);
    _ghost_rows_received += subset.slot.extent(0) * fields_sent;
    _ghost_rows_full += _halo.n_ghost * fields_sent;
}

template <int Dim>
void HydroDriver<Dim>::drift(double dt) {
    const auto x = _particles.x;
    const auto v = _particles.v;
    Kokkos::parallel_for(
        "billow::HydroDriver::drift", Kokkos::RangePolicy<ExecSpace>(0, _particles.nLocal()),
        KOKKOS_LAMBDA(const Index i) {
            for (int d = 0; d < Dim; ++d)
                x(i, d) += v(i, d) * dt;
        });
    ExecSpace().fence();
}

template <int Dim>
std::array<double, 2> HydroDriver<Dim>::minHMaxSpeed() const {
    const auto h = _particles.h;
    const auto v = _particles.v;
    double h_min = 0.0, v2_max = 0.0;
    Kokkos::parallel_reduce(
        "billow::HydroDriver::hmin", Kokkos::RangePolicy<ExecSpace>(0, _particles.nLocal()),
        KOKKOS_LAMBDA(const Index i, double& m) { m = h(i) < m ? h(i) : m; },
        Kokkos::Min<double>(h_min));
    Kokkos::parallel_reduce(
        "billow::HydroDriver::vmax", Kokkos::RangePolicy<ExecSpace>(0, _particles.nLocal()),
        KOKKOS_LAMBDA(const Index i, double& m) {
            double v2 = 0.0;
            for (int d = 0; d < Dim; ++d)
                v2 += v(i, d) * v(i, d);
            m = v2 > m ? v2 : m;
        },
        Kokkos::Max<double>(v2_max));
    return {_comm.min(h_min), math::sqrt(_comm.max(v2_max))};
}

template <int Dim>
Totals HydroDriver<Dim>::totals() const {
    const auto m = _particles.m;
    const auto v = _particles.v;
    const bool has_u = _particles.has(Field::InternalEnergy);
    const auto u = has_u ? _particles.scalar(Field::InternalEnergy) : ScalarView<>();
    const auto sums = deterministicSum<3 + Dim>(
        "billow::HydroDriver::totals", _particles.nLocal(),
        KOKKOS_LAMBDA(const Index i, double* s) {
            double v2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
                v2 += v(i, d) * v(i, d);
                s[3 + d] += m(i) * v(i, d);
            }
            s[0] += m(i);
            s[1] += 0.5 * m(i) * v2;
            s[2] += has_u ? m(i) * u(i) : 0.0;
        });
    const std::vector<double> global =
        _comm.sumInRankOrder(std::vector<double>(sums.begin(), sums.end()));
    Totals t;
    t.mass = global[0];
    t.kinetic = global[1];
    t.internal = global[2];
    for (int d = 0; d < Dim; ++d)
        t.momentum[d] = global[3 + d];
    return t;
}

template <int Dim>
io::ParticleData HydroDriver<Dim>::toHost(double time, bool checkpoint) const {
    const Index n = _particles.nLocal();
    const auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), _particles.x);
    const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), _particles.v);
    const auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), _particles.m);
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), _particles.h);
    const auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), _particles.id);
    io::ParticleData p;
    p.dimension = Dim;
    p.time = time;
    for (int d = 0; d < Dim; ++d)
        p.box.push_back(_box.length[d]);
    p.coordinates.assign(3 * n, 0.0);
    p.velocities.assign(3 * n, 0.0);
    p.masses.resize(n);
    p.smoothing_length.resize(n);
    p.ids.resize(n);
    for (Index i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) {
            // Between list rebuilds positions may sit just outside a periodic box; a checkpoint
            // keeps them there, where the list's pairs expect them.
            p.coordinates[3 * i + d] =
                _box.periodic && !checkpoint ? _box.wrap(x(i, d), d) : x(i, d);
            p.velocities[3 * i + d] = v(i, d);
        }
        p.masses[i] = m(i);
        p.smoothing_length[i] = 2.0 * h(i); // files hold the support radius (Gadget, yt)
        p.ids[i] = id(i);
    }
    _particles.forEachOptionalView([&](const auto& view, Field field) {
        io::Dataset data = Impl::hostColumns(nameOf(field), view, n);
        if (field == Field::InternalEnergy)
            p.internal_energy = std::move(data.data);
        else
            p.extra.push_back(std::move(data));
    });
    if (p.internal_energy.empty())
        p.internal_energy.assign(n, 0.0);
    if (checkpoint) {
        if (!_list_current)
            throw std::logic_error("billow: checkpoint without a current neighbour list");
        p.extra.push_back(Impl::hostColumns("ListPositions", listPositions(), n));
        p.extra.push_back(Impl::hostColumns("ListSmoothingLength", _h_built, n));
    }
    return p;
}

template <int Dim>
ParticleSet<Dim> particlesFromHost(const io::ParticleData& data, FieldMask fields,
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

template class HydroDriver<1>;
template class HydroDriver<2>;
template class HydroDriver<3>;
template ParticleSet<1> particlesFromHost(const io::ParticleData&, FieldMask, FieldMask, double);
template ParticleSet<2> particlesFromHost(const io::ParticleData&, FieldMask, FieldMask, double);
template ParticleSet<3> particlesFromHost(const io::ParticleData&, FieldMask, FieldMask, double);

} // namespace billow
