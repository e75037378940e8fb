//! \brief A compiled scheme as the integrator and the run see it: the steps of
//! docs/schemes/contract.md behind a virtual interface, one call per step and phase (never per
//! particle), so that the time loop is compiled once per dimension while each scheme, kernel
//! and dimension is instantiated in its own unit (src/hydro/SchemeAdapter.hpp).
#pragma once

#include "core/Fields.hpp"
#include "core/TimeLine.hpp"
#include "core/Types.hpp"
#include "hydro/HydroDriver.hpp"
#include "hydro/SchemeVariant.hpp"

#include <memory>
#include <utility>
#include <variant>
#include <vector>

namespace billow {

//! The steps of one compiled scheme in Dim dimensions.
template <int Dim>
class SchemeSteps {
public:
    static constexpr int dimension = Dim; //!< spatial dimension

    virtual ~SchemeSteps() = default;

    //! The compiled variant.
    virtual SchemeVariant variant() const = 0;
    //! hydro.kernel of the compiled kernel.
    virtual const char* kernelName() const = 0;
    //! The pairs the passes need.
    virtual NeighborCriterion criterion() const = 0;
    //! The fields the scheme allocates.
    virtual FieldMask fields() const = 0;
    //! The fields its passes read from neighbours, which alone get ghost rows.
    virtual FieldMask ghostFields() const = 0;
    //! h that puts `neighbours` inside the support at number density `n`.
    virtual double hForNeighbours(double neighbours, double n) const = 0;
    //! The evolved thermal variable.
    virtual Field thermalField() const = 0;
    //! Whether each flux evaluation is answered by reactions (MFM's conservative block steps).
    virtual bool exchangesReactions() const = 0;

    //! First evaluation after the first list build.
    virtual void initialise(HydroDriver<Dim>& driver) = 0;
    //! The density pass (with the h iteration) over `rows`.
    virtual void density(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line,
                         int ti_now) = 0;
    //! P, c and u of `rows` from the evolved state.
    virtual void thermodynamics(HydroDriver<Dim>& driver, const IndexView<>& rows) = 0;
    //! Accelerations, thermal rates and step limits of `rows`.
    virtual void force(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line) = 0;
    //! The partners' side of the last flux evaluation (exchangesReactions() only).
    virtual void reactions(HydroDriver<Dim>& driver, const TimeLine& line, int ti_now, bool closing,
                           bool opening) = 0;
    //! Adds the opening reactions after the opening kicks (exchangesReactions() only).
    virtual void applyOpeningReactions(HydroDriver<Dim>& driver, int ti_now) = 0;
    //! Wakes the inactive `rows` next to much faster neighbours; returns how many.
    virtual int wakeUp(HydroDriver<Dim>& driver, const IndexView<>& rows, const TimeLine& line,
                       int ti_now, double factor) = 0;
    //! Predicts the scheme's fields of drifted particles over dt.
    virtual void predict(HydroDriver<Dim>& driver, const IndexView<>& all, double dt) = 0;
    //! The first particle of `rows` in a bad state and the field's name; -1 if none.
    virtual std::pair<Index, const char*> firstBadState(const HydroDriver<Dim>& driver,
                                                        const IndexView<>& rows) const = 0;
    //! Counters a restart file keeps.
    virtual std::vector<long long> restartState() const = 0;
    //! Sets the counters of restartState().
    virtual void restoreState(const std::vector<long long>& counters) = 0;
};

//! A compiled scheme of any dimension.
using AnyScheme = std::variant<std::unique_ptr<SchemeSteps<1>>, std::unique_ptr<SchemeSteps<2>>,
                               std::unique_ptr<SchemeSteps<3>>>;

} // namespace billow
