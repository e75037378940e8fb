//! \brief The halo: plan construction (count, scan, fill per destination rank) and the copies.
#include "comm/Halo.hpp"

#include "comm/RowExchange.hpp"
#include "core/CopyRow.hpp"
#include "core/Profiling.hpp"
#include "core/Scan.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

namespace billow {

namespace Impl {

// A rank's domain, clipped to the periodic box (images stand for what lies beyond it).
template <int Dim>
struct DomainBox {
    kernels::Vec<Dim> lo, hi;
};

template <int Dim>
DomainBox<Dim> domainBox(const Decomposition<Dim>& domains, int r, const Box<Dim>& box) {
    DomainBox<Dim> b{domains.lower(r), domains.upper(r)};
    if (box.periodic)
        for (int d = 0; d < Dim; ++d) {
            b.lo[d] = std::max(b.lo[d], 0.0);
            b.hi[d] = std::min(b.hi[d], box.length[d]);
        }
    return b;
}

// Per-dimension image shifts s (in {0, +1, -1}, in that order) of particle i whose image
// x + s L lies within `width` of `target` along d; returns the number of images, the product.
// With `target_images` the target's own periodic images count too: a rebuild without
// migration wraps locals into the box, so a local may sit one box length from its domain.
// Along a dimension of `nearest` (bit d) the neighbour search takes the nearest image itself:
// one unshifted copy stands for every image that is near.
template <int Dim>
KOKKOS_INLINE_FUNCTION int imageChoices(const VectorView<Dim>& x, Index i, const Box<Dim>& box,
                                        const DomainBox<Dim>& target, double width,
                                        bool target_images, unsigned nearest, int choices[Dim][3],
                                        int count[Dim]) {
    int total = 1;
    for (int d = 0; d < Dim; ++d) {
        count[d] = 0;
        const int shifts = box.periodic ? 3 : 1;
        const int t_max = target_images ? 1 : 0;
        const bool unshifted = (nearest >> d & 1u) != 0;
        for (int k = 0; k < shifts; ++k) {
            const int s = k == 2 ? -1 : k;
            const double xs = x(i, d) + s * box.length[d];
            bool near = false;
            for (int t = -t_max; t <= t_max; ++t)
                near = near || (xs >= target.lo[d] - width + t * box.length[d] &&
                                xs < target.hi[d] + width + t * box.length[d]);
            if (near && !(unshifted && count[d] > 0))
                choices[d][count[d]++] = unshifted ? 0 : s;
        }
        total *= count[d];
    }
    return total;
}

// The image code of choice k of the product of choices, and whether it is the identity.
template <int Dim>
KOKKOS_INLINE_FUNCTION int imageCode(int k, const int choices[Dim][3], const int count[Dim],
                                     bool& identity) {
    int rest = k, code = 0, stride = 1;
    identity = true;
    for (int d = 0; d < Dim; ++d) {
        const int s = choices[d][rest % count[d]];
        rest /= count[d];
        identity = identity && s == 0;
        code += (s + 1) * stride;
        stride *= 3;
    }
    return code;
}

// Largest distance, along any dimension, of a local outside its own domain (periodic images
// considered): how far the locals drifted since they were last assigned.
template <int Dim>
double outsideOwnDomain(const VectorView<Dim>& x, Index n, const Box<Dim>& box,
                        const DomainBox<Dim>& own) {
    double out = 0.0;
    Kokkos::parallel_reduce(
        "billow::Halo::drift", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index i, double& m) {
            for (int d = 0; d < Dim; ++d) {
                double best = 1e300;
                const int shifts = box.periodic ? 3 : 1;
                for (int k = 0; k < shifts; ++k) {
                    const double xs = x(i, d) + (k == 2 ? -1 : k) * box.length[d];
                    const double gap =
                        xs < own.lo[d] ? own.lo[d] - xs : (xs > own.hi[d] ? xs - own.hi[d] : 0.0);
                    best = gap < best ? gap : best;
                }
                m = best > m ? best : m;
            }
        },
        Kokkos::Max<double>(out));
    return out;
}

// Whether some image of `from` widened by `reach` comes within `width` of `to`.
template <int Dim>
bool mayOverlap(const DomainBox<Dim>& from, const DomainBox<Dim>& to, const Box<Dim>& box,
                double reach) {
    for (int d = 0; d < Dim; ++d) {
        bool any = false;
        for (int s = box.periodic ? -1 : 0; s <= (box.periodic ? 1 : 0); ++s) {
            const double lo = from.lo[d] - reach + s * box.length[d];
            const double hi = from.hi[d] + reach + s * box.length[d];
            any = any || (lo < to.hi[d] && hi > to.lo[d]);
        }
        if (!any)
            return false;
    }
    return true;
}

// The copies of this rank's locals that rank `to` needs: (source, image) in index order.
template <int Dim>
std::pair<IndexView<>, IndexView<>>
copiesFor(const ParticleSet<Dim>& particles, const Box<Dim>& box, const DomainBox<Dim>& target,
          double width, bool target_images, unsigned nearest, bool own) {
    const Index n = particles.nLocal();
    const auto x = particles.x;
    IndexView<> start("billow::Halo::start", n + 1);
    Kokkos::parallel_for(
        "billow::Halo::count", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const Index i) {
            int choices[Dim][3], count[Dim];
            const int images =
                imageChoices<Dim>(x, i, box, target, width, target_images, nearest, choices, count);
            int copies = 0;
            for (int k = 0; k < images; ++k) {
                bool identity = false;
                imageCode<Dim>(k, choices, count, identity);
                copies += own && identity ? 0 : 1;
            }
            start(i + 1) = copies;
        });
    const Index total = countsToOffsets<ExecSpace>("billow::Halo::scan", start);
    IndexView<> source("billow::Halo::source", total), image("billow::Halo::image", total);
    Kokkos::parallel_for(
        "billow::Halo::fill", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const Index i) {
            int choices[Dim][3], count[Dim];
            const int images =
                imageChoices<Dim>(x, i, box, target, width, target_images, nearest, choices, count);
            Index at = start(i);
            for (int k = 0; k < images; ++k) {
                bool identity = false;
                const int code = imageCode<Dim>(k, choices, count, identity);
                if (own && identity)
                    continue;
                source(at) = i;
                image(at) = code;
                ++at;
            }
        });
    ExecSpace().fence();
    return {source, image};
}

template <class View>
void copyRows(const View& view, const IndexView<>& source, Index offset, Index n) {
    Kokkos::parallel_for(
        "billow::Halo::copy", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index g) { copyRow(view, offset + g, view, source(g)); });
}

// The shift s_d L_d along d of an image code (sum_d (s_d + 1) 3^d, s_d in {-1, 0, 1}).
template <int Dim>
KOKKOS_INLINE_FUNCTION double imageShift(int code, int d, const Box<Dim>& box) {
    for (int e = 0; e < d; ++e)
        code /= 3;
    return (code % 3 - 1) * box.length[d];
}

// x + s L for the image code of each copy, in place on packed positions.
template <int Dim, class Buf>
void shiftPositions(const Buf& x, const IndexView<>& image, const Box<Dim>& box) {
    Kokkos::parallel_for(
        "billow::Halo::shift", Kokkos::RangePolicy<ExecSpace>(0, image.extent(0)),
        KOKKOS_LAMBDA(const Index k) {
            for (int d = 0; d < Dim; ++d)
                x(k * Dim + d) = x(k * Dim + d) + imageShift<Dim>(image(k), d, box);
        });
}

// Sends `fields` of the copies `source` (shifted by `image`), grouped by destination rank,
// and stores the rows received in the ghost slots `slot`, or in order when `slot` is empty.
template <int Dim>
void exchangeGhostFields(ParticleSet<Dim>& particles, const Box<Dim>& box, const Communicator& comm,
                         FieldMask fields, const IndexView<>& source, const IndexView<>& image,
                         const std::vector<std::size_t>& send_counts,
                         const std::vector<std::size_t>& recv_counts, const IndexView<>& slot) {
    const Index n_local = particles.nLocal();
    particles.forEachView([&](const auto& view, FieldMask bit) {
        if (!fields.has(bit))
            return;
        using View = std::decay_t<decltype(view)>;
        auto send = packRows(view, source);
        if (FieldMask(FieldBit::Position).has(bit))
            shiftPositions<Dim>(send, image, box);
        ExecSpace().fence();
        const auto recv =
            exchangeRows<View>(comm, send, valuesPerRow(view), send_counts, recv_counts);
        if (slot.extent(0) == 0)
            unpackRows(view, n_local, recv);
        else
            unpackRowsAt(view, n_local, slot, recv);
    });
    ExecSpace().fence();
}

} // namespace Impl

template <int Dim>
HaloPlan<Dim> buildHaloPlan(const ParticleSet<Dim>& particles, const Box<Dim>& box, double width,
                            const Decomposition<Dim>& domains, const Communicator& comm,
                            unsigned nearest_images) {
    if (box.periodic) {
        for (int d = 0; d < Dim; ++d) {
            if (width > box.length[d]) {
                std::ostringstream msg;
                msg << "billow: halo width " << width << " exceeds the periodic box length "
                    << box.length[d] << " along dimension " << d
                    << "; use fewer neighbours or a larger box";
                throw std::runtime_error(msg.str());
            }
        }
    }
    ScopedRegion region("billow::Halo::plan");
    if (domains.size() != comm.size())
        throw std::logic_error("billow: halo plan for " + std::to_string(comm.size()) +
                               " ranks over " + std::to_string(domains.size()) + " domains");
    const int me = comm.rank();
    const auto own = Impl::domainBox(domains, me, box);
    // Locals (senders' and receivers' alike) may have drifted this far out of their domains.
    const double drift =
        comm.max(Impl::outsideOwnDomain(particles.x, particles.nLocal(), box, own));
    const double reach = width + drift;
    // Drifted locals were wrapped into the box without moving rank: look near the domains'
    // periodic images too (never on one rank, whose domain is the whole box).
    const bool target_images = box.periodic && drift > 0.0;

    HaloPlan<Dim> plan;
    plan.width = width;
    plan.comm = &comm;
    plan.send_counts.assign(comm.size(), 0);
    std::vector<std::pair<IndexView<>, IndexView<>>> parts(comm.size());
    std::size_t total = 0;
    for (int r = 0; r < comm.size(); ++r) {
        const auto target = Impl::domainBox(domains, r, box);
        // An open box has no images: only other ranks need copies.
        // This rank's particles lie within `drift` of its domain and are sent when within
        // `reach` of the target's: no copy can go to a target farther than reach + drift.
        if ((r == me && !box.periodic) ||
            (!target_images && !Impl::mayOverlap(own, target, box, reach + drift)))
            continue;
        parts[r] = Impl::copiesFor(particles, box, target, reach, target_images,
                                   box.periodic ? nearest_images : 0u, r == me);
        plan.send_counts[r] = parts[r].first.extent(0);
        total += plan.send_counts[r];
    }
    plan.source = IndexView<>("billow::Halo::source", total);
    plan.image = IndexView<>("billow::Halo::image", total);
    std::size_t at = 0;
    for (int r = 0; r < comm.size(); ++r) {
        if (plan.send_counts[r] == 0)
            continue;
        const auto range = std::make_pair(at, at + plan.send_counts[r]);
        Kokkos::deep_copy(Kokkos::subview(plan.source, range), parts[r].first);
        Kokkos::deep_copy(Kokkos::subview(plan.image, range), parts[r].second);
        at += plan.send_counts[r];
    }
    plan.recv_counts = comm.exchangeCounts(plan.send_counts);
    std::size_t n_ghost = 0;
    for (const std::size_t c : plan.recv_counts)
        n_ghost += c;
    plan.n_ghost = static_cast<Index>(n_ghost);
    return plan;
}

template <int Dim>
void updateGhosts(ParticleSet<Dim>& particles, const Box<Dim>& box, const HaloPlan<Dim>& plan,
                  FieldMask fields) {
    ScopedRegion region("billow::Halo::exchange");
    particles.requireGhostRows(fields);
    particles.resizeGhosts(plan.n_ghost);
    const Index n_local = particles.nLocal();
    const auto source = plan.source;
    if (plan.comm == nullptr || plan.comm->size() == 1) {
        // One rank: every ghost is an image of a local, copied on the device.
        const Index n = plan.n_ghost;
        if (n == 0)
            return;
        if (fields.has(FieldBit::Position)) {
            const auto x = particles.x;
            const auto image = plan.image;
            Kokkos::parallel_for(
                "billow::Halo::copyPositions", Kokkos::RangePolicy<ExecSpace>(0, n),
                KOKKOS_LAMBDA(const Index g) {
                    for (int d = 0; d < Dim; ++d)
                        x(n_local + g, d) =
                            x(source(g), d) + Impl::imageShift<Dim>(image(g), d, box);
                });
        }
        particles.forEachView([&](const auto& view, FieldMask bit) {
            // Positions were shifted above; everything else is a plain copy of the source row.
            if (fields.has(bit) && !FieldMask(FieldBit::Position).has(bit))
                Impl::copyRows(view, source, n_local, n);
        });
        ExecSpace().fence();
        return;
    }
    Impl::exchangeGhostFields(particles, box, *plan.comm, fields, source, plan.image,
                              plan.send_counts, plan.recv_counts, IndexView<>());
}

template <int Dim>
HaloSubset haloSubset(const HaloPlan<Dim>& plan, const Kokkos::View<const int*, MemSpace>& needed) {
    ScopedRegion region("billow::Halo::subset");
    const Communicator& comm = *plan.comm;
    const int ranks = comm.size();
    const auto flags = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), needed);
    // Ghosts are stored by source rank: ask each source for the flagged places in its block.
    HaloSubset subset;
    subset.recv_counts.assign(ranks, 0);
    std::vector<Index> slots;
    std::vector<std::int64_t> asks;
    std::size_t at = 0;
    for (int r = 0; r < ranks; ++r)
        for (std::size_t k = 0; k < plan.recv_counts[r]; ++k, ++at)
            if (flags(at) != 0) {
                slots.push_back(static_cast<Index>(at));
                asks.push_back(static_cast<std::int64_t>(k));
                ++subset.recv_counts[r];
            }
    std::vector<std::size_t> ask_bytes(ranks);
    for (int r = 0; r < ranks; ++r)
        ask_bytes[r] = subset.recv_counts[r] * sizeof(std::int64_t);
    std::vector<char> send(asks.size() * sizeof(std::int64_t));
    if (!send.empty())
        std::memcpy(send.data(), asks.data(), send.size());
    std::vector<std::size_t> asked_bytes;
    const std::vector<char> asked = comm.exchange(send, ask_bytes, asked_bytes);

    // Each ask is a place in this rank's block of copies for the asking rank.
    std::vector<Index> picks(asked.size() / sizeof(std::int64_t));
    subset.send_counts.assign(ranks, 0);
    std::size_t block = 0, k = 0;
    for (int r = 0; r < ranks; ++r) {
        subset.send_counts[r] = asked_bytes[r] / sizeof(std::int64_t);
        for (std::size_t q = 0; q < subset.send_counts[r]; ++q, ++k) {
            std::int64_t place;
            std::memcpy(&place, asked.data() + k * sizeof(std::int64_t), sizeof(place));
            picks[k] = static_cast<Index>(block + place);
        }
        block += plan.send_counts[r];
    }
    subset.slot = Impl::indicesToDevice(slots, "billow::Halo::subsetSlot");
    const IndexView<> pick = Impl::indicesToDevice(picks, "billow::Halo::subsetPick");
    subset.source = IndexView<>("billow::Halo::subsetSource", picks.size());
    subset.image = IndexView<>("billow::Halo::subsetImage", picks.size());
    const auto source = subset.source, image = subset.image;
    const auto plan_source = plan.source, plan_image = plan.image;
    Kokkos::parallel_for(
        "billow::Halo::subsetCopies", Kokkos::RangePolicy<ExecSpace>(0, picks.size()),
        KOKKOS_LAMBDA(const Index q) {
            source(q) = plan_source(pick(q));
            image(q) = plan_image(pick(q));
        });
    ExecSpace().fence();
    return subset;
}

template <int Dim>
void updateGhosts(ParticleSet<Dim>& particles, const Box<Dim>& box, const HaloPlan<Dim>& plan,
                  FieldMask fields, const HaloSubset& subset) {
    ScopedRegion region("billow::Halo::exchange");
    particles.requireGhostRows(fields);
    if (particles.nGhost() != plan.n_ghost)
        throw std::logic_error("billow: a subset ghost update before the full one");
    Impl::exchangeGhostFields(particles, box, *plan.comm, fields, subset.source, subset.image,
                              subset.send_counts, subset.recv_counts, subset.slot);
}

template HaloPlan<1> buildHaloPlan(const ParticleSet<1>&, const Box<1>&, double,
                                   const Decomposition<1>&, const Communicator&, unsigned);
template HaloPlan<2> buildHaloPlan(const ParticleSet<2>&, const Box<2>&, double,
                                   const Decomposition<2>&, const Communicator&, unsigned);
template HaloPlan<3> buildHaloPlan(const ParticleSet<3>&, const Box<3>&, double,
                                   const Decomposition<3>&, const Communicator&, unsigned);
template void updateGhosts(ParticleSet<1>&, const Box<1>&, const HaloPlan<1>&, FieldMask);
template void updateGhosts(ParticleSet<2>&, const Box<2>&, const HaloPlan<2>&, FieldMask);
template void updateGhosts(ParticleSet<3>&, const Box<3>&, const HaloPlan<3>&, FieldMask);
template HaloSubset haloSubset(const HaloPlan<1>&, const Kokkos::View<const int*, MemSpace>&);
template HaloSubset haloSubset(const HaloPlan<2>&, const Kokkos::View<const int*, MemSpace>&);
template HaloSubset haloSubset(const HaloPlan<3>&, const Kokkos::View<const int*, MemSpace>&);
template void updateGhosts(ParticleSet<1>&, const Box<1>&, const HaloPlan<1>&, FieldMask,
                           const HaloSubset&);
template void updateGhosts(ParticleSet<2>&, const Box<2>&, const HaloPlan<2>&, FieldMask,
                           const HaloSubset&);
template void updateGhosts(ParticleSet<3>&, const Box<3>&, const HaloPlan<3>&, FieldMask,
                           const HaloSubset&);

} // namespace billow
