//! \brief The scheme contract (docs/schemes/contract.md) checked at compile time: what a scheme
//! type must provide for SchemeAdapter to run it. A missing or mistyped member fails the build
//! with a message naming it, instead of a page of template errors.
#pragma once

#include "core/Fields.hpp"
#include "core/TimeLine.hpp"
#include "core/Types.hpp"
#include "hydro/HydroDriver.hpp"
#include "hydro/SchemeVariant.hpp"

#include <type_traits>
#include <utility>
#include <vector>

namespace billow {

namespace Impl {

// The arguments the driver passes, as values of the scheme's dimension.
template <class S>
HydroDriver<S::dim>& driverArg();
const IndexView<>& rowsArg();
const TimeLine& lineArg();

// One detector per member: Trait<S>::value says whether the expression is well formed.
#define BILLOW_SCHEME_MEMBER(Trait, ...)                                                           \
    template <class S, class = void>                                                               \
    struct Trait : std::false_type {};                                                             \
    template <class S>                                                                             \
    struct Trait<S, std::void_t<decltype(__VA_ARGS__)>> : std::true_type {};

BILLOW_SCHEME_MEMBER(HasDim, std::integral_constant<int, S::dim>{})
BILLOW_SCHEME_MEMBER(HasKernelType, std::declval<typename S::KernelType>())
BILLOW_SCHEME_MEMBER(HasParams, S(std::declval<const typename S::Params&>()))
BILLOW_SCHEME_MEMBER(HasVariant, SchemeVariant(S::variant))
BILLOW_SCHEME_MEMBER(HasCriterion, NeighborCriterion(S::criterion))
BILLOW_SCHEME_MEMBER(HasFields, FieldMask(std::declval<const S&>().fields()))
BILLOW_SCHEME_MEMBER(HasGhostFields, FieldMask(std::declval<const S&>().ghostFields()))
BILLOW_SCHEME_MEMBER(HasThermalField, Field(std::declval<const S&>().thermalField()))
BILLOW_SCHEME_MEMBER(HasInitialise, std::declval<S&>().initialise(driverArg<S>()))
BILLOW_SCHEME_MEMBER(HasDensity,
                     std::declval<S&>().density(driverArg<S>(), rowsArg(), lineArg(), 0))
BILLOW_SCHEME_MEMBER(HasThermodynamics,
                     std::declval<S&>().thermodynamics(driverArg<S>(), rowsArg()))
BILLOW_SCHEME_MEMBER(HasForce, std::declval<S&>().force(driverArg<S>(), rowsArg(), lineArg()))
BILLOW_SCHEME_MEMBER(HasWakeUp,
                     int(std::declval<S&>().wakeUp(driverArg<S>(), rowsArg(), lineArg(), 0, 1.0)))
BILLOW_SCHEME_MEMBER(HasPredict, std::declval<S&>().predict(driverArg<S>(), rowsArg(), 1.0))
BILLOW_SCHEME_MEMBER(HasFirstBadState,
                     std::pair<Index, const char*>(std::declval<const S&>().firstBadState(
                         std::declval<const HydroDriver<S::dim>&>(), rowsArg())))
BILLOW_SCHEME_MEMBER(HasRestartState,
                     std::vector<long long>(std::declval<const S&>().restartState()))
BILLOW_SCHEME_MEMBER(HasRestoreState,
                     std::declval<S&>().restoreState(std::declval<const std::vector<long long>&>()))
BILLOW_SCHEME_MEMBER(HasExchangesReactions, bool(S::exchanges_reactions))
BILLOW_SCHEME_MEMBER(HasReactions,
                     std::declval<S&>().reactions(driverArg<S>(), lineArg(), 0, true, true))
BILLOW_SCHEME_MEMBER(HasApplyOpeningReactions,
                     std::declval<S&>().applyOpeningReactions(driverArg<S>(), 0))

#undef BILLOW_SCHEME_MEMBER

} // namespace Impl

//! Whether scheme `S` declares exchanges_reactions = true (MFM: each flux is answered by
//! reactions around the kicks).
template <class S>
constexpr bool exchangesReactions() {
    if constexpr (Impl::HasExchangesReactions<S>::value)
        return S::exchanges_reactions;
    else
        return false;
}

//! Fails the build, naming the member, where `S` breaks the contract; true otherwise.
template <class S>
constexpr bool checkSchemeContract() {
    static_assert(Impl::HasDim<S>::value, "a scheme declares static constexpr int dim");
    static_assert(Impl::HasKernelType<S>::value, "a scheme declares using KernelType = ...");
    static_assert(Impl::HasParams<S>::value,
                  "a scheme declares using Params = ... and a constructor from const Params&");
    static_assert(Impl::HasVariant<S>::value,
                  "a scheme declares static constexpr SchemeVariant variant");
    static_assert(Impl::HasCriterion<S>::value,
                  "a scheme declares static constexpr NeighborCriterion criterion");
    static_assert(Impl::HasFields<S>::value, "a scheme provides FieldMask fields() const");
    static_assert(Impl::HasGhostFields<S>::value,
                  "a scheme provides FieldMask ghostFields() const");
    static_assert(Impl::HasThermalField<S>::value, "a scheme provides Field thermalField() const");
    static_assert(Impl::HasInitialise<S>::value, "a scheme provides initialise(HydroDriver<dim>&)");
    static_assert(Impl::HasDensity<S>::value,
                  "a scheme provides density(driver, rows, const TimeLine&, int ti_now)");
    static_assert(Impl::HasThermodynamics<S>::value,
                  "a scheme provides thermodynamics(driver, rows)");
    static_assert(Impl::HasForce<S>::value,
                  "a scheme provides force(driver, rows, const TimeLine&)");
    static_assert(Impl::HasWakeUp<S>::value,
                  "a scheme provides int wakeUp(driver, rows, const TimeLine&, int ti_now, "
                  "double factor)");
    static_assert(Impl::HasPredict<S>::value, "a scheme provides predict(driver, rows, double dt)");
    static_assert(Impl::HasFirstBadState<S>::value,
                  "a scheme provides std::pair<Index, const char*> firstBadState(const driver&, "
                  "rows) const");
    static_assert(Impl::HasRestartState<S>::value,
                  "a scheme provides std::vector<long long> restartState() const");
    static_assert(Impl::HasRestoreState<S>::value,
                  "a scheme provides restoreState(const std::vector<long long>&)");
    static_assert(!exchangesReactions<S>() || Impl::HasReactions<S>::value,
                  "a scheme with exchanges_reactions provides reactions(driver, const "
                  "TimeLine&, int ti_now, bool closing, bool opening)");
    static_assert(!exchangesReactions<S>() || Impl::HasApplyOpeningReactions<S>::value,
                  "a scheme with exchanges_reactions provides applyOpeningReactions(driver, "
                  "int ti_now)");
    return true;
}

} // namespace billow
