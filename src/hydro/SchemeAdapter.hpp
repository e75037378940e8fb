//! \brief SchemeAdapter<Scheme>: a scheme type behind the SchemeSteps interface, checked against
//! the contract (hydro/SchemeContract.hpp). Included only by the generated units, one per
//! (scheme variant, kernel, dimension), which instantiate makeScheme<Scheme> alone.
#pragma once

#include "hydro/SchemeContract.hpp"
#include "hydro/SchemeRegistry.hpp"
#include "hydro/SchemeSteps.hpp"

#include <memory>
#include <tuple>

namespace billow {

//! Scheme `Scheme` as SchemeSteps<Scheme::dim>.
template <class Scheme>
class SchemeAdapter final : public SchemeSteps<Scheme::dim> {
    static_assert(checkSchemeContract<Scheme>());

public:
    static constexpr int Dim = Scheme::dim; //!< dimension

    //! The scheme with its options.
    explicit SchemeAdapter(const typename Scheme::Params& params) : _scheme(params) {}

    SchemeVariant variant() const override { return Scheme::variant; }
    const char* kernelName() const override { return Scheme::KernelType::Definition::name; }
    NeighborCriterion criterion() const override { return Scheme::criterion; }
    FieldMask fields() const override { return _scheme.fields(); }
    FieldMask ghostFields() const override { return _scheme.ghostFields(); }
    double hForNeighbours(double neighbours, double n) const override {
        return Scheme::KernelType::hForNeighbours(neighbours, n);
    }
    Field thermalField() const override { return _scheme.thermalField(); }
    bool exchangesReactions() const override { return billow::exchangesReactions<Scheme>(); }

    void initialise(HydroDriver<Dim>& driver) override { _scheme.initialise(driver); }
    void density(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line,
                 int ti_now) override {
        _scheme.density(driver, rows, line, ti_now);
    }
    void thermodynamics(HydroDriver<Dim>& driver, const IndexView<>& rows) override {
        _scheme.thermodynamics(driver, rows);
    }
    void force(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line) override {
        _scheme.force(driver, rows, line);
    }
    void reactions(HydroDriver<Dim>& driver, const TimeLine& line, int ti_now, bool closing,
                   bool opening) override {
        if constexpr (billow::exchangesReactions<Scheme>())
            _scheme.reactions(driver, line, ti_now, closing, opening);
    }
    void applyOpeningReactions(HydroDriver<Dim>& driver, int ti_now) override {
        if constexpr (billow::exchangesReactions<Scheme>())
            _scheme.applyOpeningReactions(driver, ti_now);
    }
    int wakeUp(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line, int ti_now,
               double factor) override {
        return _scheme.wakeUp(driver, rows, line, ti_now, factor);
    }
    void predict(HydroDriver<Dim>& driver, const IndexView<>& all, double dt) override {
        _scheme.predict(driver, all, dt);
    }
    std::pair<Index, const char*> firstBadState(const HydroDriver<Dim>& driver,
                                                const IndexView<>& rows) const override {
        return _scheme.firstBadState(driver, rows);
    }
    std::vector<long long> restartState() const override { return _scheme.restartState(); }
    void restoreState(const std::vector<long long>& counters) override {
        _scheme.restoreState(counters);
    }

    //! The scheme itself (tests and benchmarks of single passes).
    Scheme& scheme() { return _scheme; }

private:
    Scheme _scheme;
};

template <class Scheme>
AnyScheme makeScheme(const SchemeParams& params) {
    return std::make_unique<SchemeAdapter<Scheme>>(std::get<typename Scheme::Params>(params));
}

} // namespace billow
