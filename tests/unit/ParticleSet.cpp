//! \brief The particle store's field kinds: each held in its own precision, reached only through
//! its own accessor, and moved alike by reordering, whatever its kind.
#include "core/ParticleSet.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <type_traits>

namespace {

using namespace billow;

static_assert(std::is_same_v<SingleView<>::value_type, float>, "Single kinds hold float");
static_assert(std::is_same_v<ScalarView<>::value_type, double>, "Scalar kinds hold double");

// The derived fields are float, the evolved state and the integrator's sums double (the choice
// src/core/Fields.hpp explains).
TEST(ParticleSet, DerivedFieldsAreFloatAndEvolvedOnesDouble) {
    for (const Field f : {Field::Density, Field::Pressure, Field::SoundSpeed, Field::Omega,
                          Field::VelocityDivergence, Field::ViscosityAlpha})
        EXPECT_EQ(kindOf(f), FieldKind::Single) << nameOf(f);
    EXPECT_EQ(kindOf(Field::GradientMatrix), FieldKind::SingleTensor);
    EXPECT_EQ(kindOf(Field::PressureGradient), FieldKind::SingleVector);
    for (const Field f : {Field::InternalEnergy, Field::Entropy, Field::TotalEnergy,
                          Field::ThermalRate, Field::KickThermal, Field::ClosingEnergy})
        EXPECT_EQ(kindOf(f), FieldKind::Scalar) << nameOf(f);
    for (const Field f : {Field::Acceleration, Field::KickVelocity, Field::OpeningImpulse})
        EXPECT_EQ(kindOf(f), FieldKind::Vector) << nameOf(f);
}

TEST(ParticleSet, EachKindIsReachedOnlyThroughItsAccessor) {
    const ParticleSet<2> p(10, Field::Density | Field::Entropy | Field::GradientMatrix |
                                   Field::PressureGradient);
    EXPECT_EQ(p.single(Field::Density).extent(0), 10u);
    EXPECT_EQ(p.singleTensor(Field::GradientMatrix).extent(2), 2u);
    EXPECT_EQ(p.singleVector(Field::PressureGradient).extent(1), 2u);
    EXPECT_EQ(p.scalar(Field::Entropy).extent(0), 10u);
    EXPECT_THROW(p.scalar(Field::Density), std::logic_error);
    EXPECT_THROW(p.single(Field::Entropy), std::logic_error);
    EXPECT_THROW(p.tensor(Field::GradientMatrix), std::logic_error);
    EXPECT_THROW(p.vector(Field::PressureGradient), std::logic_error);
    EXPECT_THROW(p.single(Field::Pressure), std::logic_error); // not allocated
}

// Values per row of a View of rank 1, 2 or 3.
template <class View>
std::size_t valuesPerRow(const View& view) {
    return View::rank == 1 ? 1 : view.extent(1) * (View::rank == 3 ? view.extent(2) : 1);
}

// Component c of row k, whatever the View's rank and layout.
template <class View>
auto& at(const View& view, std::size_t k, std::size_t c) {
    if constexpr (View::rank == 1)
        return view(k);
    else if constexpr (View::rank == 2)
        return view(k, c);
    else
        return view(k, c / view.extent(2), c % view.extent(2));
}

// Row k, component c of `view` set to code_scale k + c (exact in float for these sizes).
template <class View>
void fill(const View& view, double code_scale) {
    auto host = Kokkos::create_mirror_view(view);
    for (std::size_t k = 0; k < host.extent(0); ++k)
        for (std::size_t c = 0; c < valuesPerRow(host); ++c)
            at(host, k, c) = static_cast<typename View::value_type>(code_scale * k + c);
    Kokkos::deep_copy(view, host);
}

// Reversing the locals moves every row of every kind: row k holds what row n - 1 - k held.
TEST(ParticleSet, PermuteMovesEveryKindAlike) {
    constexpr Index n = 50;
    ParticleSet<3> p(n, Field::Density | Field::Entropy | Field::StepBegin | Field::GradientMatrix |
                            Field::DensityGradient | Field::Acceleration);
    int visited = 0;
    p.forEachView([&](auto& view, FieldMask) {
        fill(view, 100.0);
        ++visited;
    });
    EXPECT_EQ(visited, 5 + 6); // the core fields and the six optional ones
    IndexView<> order("order", n);
    auto order_host = Kokkos::create_mirror_view(order);
    for (Index k = 0; k < n; ++k)
        order_host(k) = n - 1 - k;
    Kokkos::deep_copy(order, order_host);
    p.permuteLocal(order);
    p.forEachView([&](auto& view, FieldMask) {
        const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
        for (Index k = 0; k < n; ++k)
            for (std::size_t c = 0; c < valuesPerRow(host); ++c)
                ASSERT_EQ(double(at(host, k, c)), 100.0 * (n - 1 - k) + double(c))
                    << view.label() << " row " << k;
    });
}

} // namespace
