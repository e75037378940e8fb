//! \brief The stepper of one dimension: a compiled scheme with its driver and integrator.
#include "app/Stepper.hpp"

#include "app/RunOptions.hpp"
#include "core/InputError.hpp"
#include "io/HostTransfer.hpp"

#include <sstream>
#include <stdexcept>
#include <variant>

namespace billow {

namespace {

template <int Dim>
Box<Dim> boxOf(const RunOptions& options, const ParticleData& ics) {
    Box<Dim> box;
    for (int d = 0; d < Dim; ++d)
        box.length[d] = ics.box[d];
    box.periodic = options.scene.periodic;
    return box;
}

// Each rank starts from its share; the first list build moves particles to their owners. h
// from hydro.neighbours where the ICs have none: a uniform fill of the box.
template <int Dim>
ParticleSet<Dim> particlesOf(const SchemeSteps<Dim>& scheme, const RunOptions& options,
                             const ParticleData& ics) {
    double volume = 1.0;
    for (int d = 0; d < Dim; ++d)
        volume *= ics.box[d];
    const double h = scheme.hForNeighbours(options.hydro.neighbours, ics.globalSize() / volume);
    return io::particlesFromHost<Dim>(ics, scheme.fields(), scheme.ghostFields(), h);
}

template <int Dim>
class DimStepper final : public Stepper {
public:
    DimStepper(std::unique_ptr<SchemeSteps<Dim>> scheme, const RunOptions& options,
               const ParticleData& ics)
        : _scheme(std::move(scheme)),
          _driver(boxOf<Dim>(options, ics), particlesOf(*_scheme, options, ics),
                  options.hydro.search_skin, _scheme->criterion(), Communicator::world(),
                  options.parallel.imbalance, options.hydro.neighbour_list),
          _integrator(*_scheme, _driver, options.time) {}

    // The periodic halo only holds images within one box length: fail before any output when
    // the initial support (from hydro.neighbours or the ICs' SmoothingLength) is wider.
    void checkSearchWidth(const std::string& deck) const {
        if (!_driver.box().periodic)
            return;
        const double width = _driver.searchWidth();
        for (int d = 0; d < Dim; ++d)
            if (width > _driver.box().length[d]) {
                std::ostringstream msg;
                msg << deck << ": the neighbour search radius 2h(1 + hydro.search_skin) = " << width
                    << " exceeds the periodic box length " << _driver.box().length[d]
                    << " along dimension " << d << " (scene.box); use fewer hydro.neighbours, "
                    << "a larger box or smaller SmoothingLength in the ICs";
                throw InputError(msg.str());
            }
    }

    std::string describe() const override {
        std::ostringstream s;
        s << variantName(_scheme->variant()) << " scheme, " << _scheme->kernelName() << " kernel, "
          << Dim << "D, " << _driver.nGlobal() << " particles";
        if (_driver.comm().size() > 1)
            s << " on " << _driver.comm().size() << " ranks";
        return s.str();
    }
    const Communicator& comm() const override { return _driver.comm(); }
    long long nGlobal() const override { return _driver.nGlobal(); }

    void beginSegment(double t, double t_next) override { _integrator.beginSegment(t, t_next); }
    bool step() override { return _integrator.step(); }
    double time() const override { return _integrator.time(); }
    const StepReport& report() const override { return _integrator.report(); }

    ParticleData toHost(double t, bool checkpoint) const override {
        ParticleData p = io::toHost(_driver.particles(), _driver.box(), t, checkpoint);
        if (checkpoint) {
            if (!_driver.listCurrent())
                throw std::logic_error("billow: checkpoint without a current neighbour list");
            io::addListState<Dim>(p, _driver.listPositions(), _driver.listSmoothingLengths());
        }
        return p;
    }
    TimeLoopState loopState() const override { return _integrator.state(); }
    std::vector<long long> schemeCounters() const override { return _scheme->restartState(); }
    void restore(const ParticleData& share, const TimeLoopState& loop,
                 const std::vector<long long>& counters, const std::string& source) override {
        auto& p = _driver.particles();
        io::setFromCheckpoint(p, share, source);
        // The list the checkpointed run held (the same rows, in the same order), migrating
        // particles to their owners; then x and h back to their current values.
        _driver.rebuildNeighbors();
        io::setCurrentPositions(p, share, _driver.comm());
        _driver.refreshGhostPositions();
        _integrator.restore(loop);
        _scheme->restoreState(counters);
    }

    analysis::Totals totals() const override {
        return analysis::totals(_driver.particles(), _driver.comm());
    }
    std::string densitySummary() const override {
        return analysis::densitySummary(_driver.particles(), _driver.box(), _driver.comm());
    }
    std::size_t residentBytes() const override { return _driver.residentBytes(); }
    std::array<std::size_t, 2> ghostRows() const override {
        return {_driver.ghostRowsReceived(), _driver.ghostRowsOfFullExchanges()};
    }

private:
    std::unique_ptr<SchemeSteps<Dim>> _scheme;
    HydroDriver<Dim> _driver;
    KickDriftKick<Dim> _integrator;
};

} // namespace

std::unique_ptr<Stepper> makeStepper(AnyScheme scheme, const RunOptions& options,
                                     const ParticleData& ics, const std::string& deck) {
    return std::visit(
        [&](auto& compiled) -> std::unique_ptr<Stepper> {
            using Steps = typename std::decay_t<decltype(compiled)>::element_type;
            constexpr int Dim = Steps::dimension;
            auto stepper = std::make_unique<DimStepper<Dim>>(std::move(compiled), options, ics);
            stepper->checkSearchWidth(deck);
            return stepper;
        },
        scheme);
}

} // namespace billow
