//! \brief Periodic-image halo: plan construction (count, scan, fill) and field copies.
#include "comm/Halo.hpp"

#include "core/CopyRow.hpp"
#include "core/Scan.hpp"

#include <sstream>
#include <stdexcept>

namespace billow {

namespace Impl {

// Per-dimension image choices of a particle: s = 0 always, s = +1 if it lies within `width`
// of the lower face (its image sits beyond the upper one), s = -1 near the upper face.
template <int Dim>
KOKKOS_INLINE_FUNCTION int imageChoices(const VectorView<Dim>& x, Index i, const Box<Dim>& box,
                                        double width, int choices[Dim][3], int count[Dim]) {
    int total = 1;
    for (int d = 0; d < Dim; ++d) {
        count[d] = 0;
        choices[d][count[d]++] = 0;
        if (x(i, d) < width)
            choices[d][count[d]++] = 1;
        if (x(i, d) >= box.length[d] - width)
            choices[d][count[d]++] = -1;
        total *= count[d];
    }
    return total - 1; // the identity image is the particle itself
}

template <int Dim>
HaloPlan<Dim> buildPeriodicPlan(const ParticleSet<Dim>& particles, const Box<Dim>& box,
                                double width) {
    const Index n = particles.nLocal();
    const auto x = particles.x;
    IndexView<> start("billow::Halo::start", n + 1);
    Kokkos::parallel_for(
        "billow::Halo::count", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const Index i) {
            int choices[Dim][3], count[Dim];
            start(i + 1) = imageChoices<Dim>(x, i, box, width, choices, count);
        });
    const Index n_ghost = countsToOffsets<ExecSpace>("billow::Halo::scan", start);

    HaloPlan<Dim> plan;
    plan.width = width;
    plan.n_ghost = n_ghost;
    plan.source = IndexView<>("billow::Halo::source", n_ghost);
    plan.image = IndexView<>("billow::Halo::image", n_ghost);
    auto source = plan.source;
    auto image = plan.image;
    Kokkos::parallel_for(
        "billow::Halo::fill", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const Index i) {
            int choices[Dim][3], count[Dim];
            const int images = imageChoices<Dim>(x, i, box, width, choices, count);
            // Enumerate the product of choices in a fixed order, skipping the identity (k = 0).
            for (int k = 1; k <= images; ++k) {
                int rest = k, code = 0, stride = 1;
                for (int d = 0; d < Dim; ++d) {
                    const int s = choices[d][rest % count[d]];
                    rest /= count[d];
                    code += (s + 1) * stride;
                    stride *= 3;
                }
                source(start(i) + k - 1) = i;
                image(start(i) + k - 1) = code;
            }
        });
    ExecSpace().fence();
    return plan;
}

template <class View>
void copyRows(const View& view, const IndexView<>& source, Index offset, Index n) {
    Kokkos::parallel_for(
        "billow::Halo::copy", Kokkos::RangePolicy<ExecSpace>(0, n),
        KOKKOS_LAMBDA(const Index g) { copyRow(view, offset + g, view, source(g)); });
}

} // namespace Impl

template <int Dim>
HaloPlan<Dim> buildHaloPlan(const ParticleSet<Dim>& particles, const Box<Dim>& box, double width) {
    if (!box.periodic)
        return HaloPlan<Dim>{};
    for (int d = 0; d < Dim; ++d) {
        if (width > box.length[d]) {
            std::ostringstream msg;
            msg << "billow: halo width " << width << " exceeds the periodic box length "
                << box.length[d] << " along dimension " << d
                << "; use fewer neighbours or a larger box";
            throw std::runtime_error(msg.str());
        }
    }
    return Impl::buildPeriodicPlan(particles, box, width);
}

template <int Dim>
void updateGhosts(ParticleSet<Dim>& particles, const Box<Dim>& box, const HaloPlan<Dim>& plan,
                  FieldMask fields) {
    particles.resizeGhosts(plan.n_ghost);
    const Index n_local = particles.nLocal();
    const Index n = plan.n_ghost;
    if (n == 0)
        return;
    const auto source = plan.source;
    if (fields.has(FieldBit::Position)) {
        const auto x = particles.x;
        const auto image = plan.image;
        Kokkos::parallel_for(
            "billow::Halo::copyPositions", Kokkos::RangePolicy<ExecSpace>(0, n),
            KOKKOS_LAMBDA(const Index g) {
                int code = image(g);
                for (int d = 0; d < Dim; ++d) {
                    const int s = code % 3 - 1;
                    code /= 3;
                    x(n_local + g, d) = x(source(g), d) + s * box.length[d];
                }
            });
    }
    particles.forEachView([&](const auto& view, FieldMask bit) {
        // Positions were shifted above; everything else is a plain copy of the source row.
        if (fields.has(bit) && !FieldMask(FieldBit::Position).has(bit))
            Impl::copyRows(view, source, n_local, n);
    });
    ExecSpace().fence();
}

template HaloPlan<1> buildHaloPlan(const ParticleSet<1>&, const Box<1>&, double);
template HaloPlan<2> buildHaloPlan(const ParticleSet<2>&, const Box<2>&, double);
template HaloPlan<3> buildHaloPlan(const ParticleSet<3>&, const Box<3>&, double);
template void updateGhosts(ParticleSet<1>&, const Box<1>&, const HaloPlan<1>&, FieldMask);
template void updateGhosts(ParticleSet<2>&, const Box<2>&, const HaloPlan<2>&, FieldMask);
template void updateGhosts(ParticleSet<3>&, const Box<3>&, const HaloPlan<3>&, FieldMask);

} // namespace billow
