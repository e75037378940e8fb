//! \brief Each pass reads from neighbours only the fields its bind() declares so: the driver
//! refreshes exactly those ghost rows, and a read of any other field at a ghost would see a
//! stale or missing row. In a build where an `own` View spans the locals alone
//! (BILLOW_CHECK_PASS_READS: Debug on a bounds-checked Kokkos, scripts/build asan), every scheme's
//! passes run through block steps on a scene made of ghosts, and a pass that breaks its
//! declaration stops with Kokkos' bounds error naming the field.
#include "app/RunOptions.hpp"
#include "app/Stepper.hpp"
#include "hydro/SchemeRegistry.hpp"
#include "io/HostTransfer.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

namespace {

using namespace billow;

#ifdef BILLOW_CHECK_PASS_READS
constexpr bool kChecksReads = true;
#else
constexpr bool kChecksReads = false;
#endif

// A jittered 6 x 6 x 3 lattice of unit spacing, periodic, with a shear: every dimension is
// shorter than four search radii at 20 neighbours, so every neighbour near a face is a ghost
// copy, and the shear gives the block steps and the wake-up pass work.
ParticleData ghostScene() {
    ParticleData ics;
    ics.dimension = 3;
    ics.box = {6.0, 6.0, 3.0};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    for (int k = 0; k < 6 * 6 * 3; ++k) {
        const int c[3] = {k % 6, (k / 6) % 6, k / 36};
        for (int d = 0; d < 3; ++d)
            ics.coordinates.push_back(c[d] + 0.5 + jitter(rng));
        ics.velocities.insert(ics.velocities.end(), {c[1] < 3 ? -0.3 : 0.3, 0.0, 0.0});
        ics.masses.push_back(1.0);
        ics.internal_energy.push_back(1.0 + 0.5 * (c[0] % 2));
        ics.ids.push_back(k + 1);
    }
    return ics;
}

RunOptions options(SchemeKind scheme) {
    RunOptions o;
    o.scene.dimension = 3;
    o.scene.box = {6.0, 6.0, 3.0};
    o.hydro.scheme = scheme;
    o.hydro.kernel = "cubic_spline";
    o.hydro.neighbours = 20.0;
    o.time.end = 1.0;
    return o;
}

// Five block steps of the compiled variant of `o`; false if this build lacks it.
bool runSteps(const RunOptions& o) {
    const RegistryEntry* entry = findScheme(variantOf(o), o.hydro.kernel, 3);
    if (!entry)
        return false;
    auto stepper =
        makeStepper(entry->make(schemeParamsOf(o)), o, ghostScene(), "<pass reads scene>");
    stepper->beginSegment(0.0, 1.0);
    for (int k = 0; k < 5; ++k)
        stepper->step();
    return true;
}

TEST(PassReads, EveryPassDeclaresWhatItReadsFromNeighbours) {
    if (!kChecksReads)
        GTEST_SKIP() << "needs BILLOW_CHECK_PASS_READS (scripts/build asan)";
    int variants = 0;
    for (auto conduction :
         {kernels::ConductivityMode::Off, kernels::ConductivityMode::TimeDependent})
        for (auto viscosity :
             {kernels::PhysicalViscosityMode::Off, kernels::PhysicalViscosityMode::Constant}) {
            RunOptions o = options(SchemeKind::Sph);
            o.conductivity.mode = conduction;
            o.physical_viscosity.mode = viscosity;
            o.physical_viscosity.shear_viscosity = 0.01;
            variants += runSteps(o) ? 1 : 0;
        }
    for (auto limiter : {kernels::SlopeLimiter::Springel, kernels::SlopeLimiter::Gizmo})
        for (auto viscosity :
             {kernels::PhysicalViscosityMode::Off, kernels::PhysicalViscosityMode::Constant}) {
            RunOptions o = options(SchemeKind::Mfm);
            o.mfm.limiter = limiter;
            o.physical_viscosity.mode = viscosity;
            o.physical_viscosity.shear_viscosity = 0.01;
            variants += runSteps(o) ? 1 : 0;
        }
    // The sanitizer build compiles SPH with and without conduction and viscosity, and MFM
    // with and without viscosity (scripts/build asan): at least one of each scheme ran.
    EXPECT_GE(variants, 4);
}

// A density-like pass that declares the density `own` yet reads it at every neighbour.
struct ReadsUndeclaredNeighbourField {
    Kokkos::View<float*, MemSpace> rho;
    Kokkos::View<double*, MemSpace> out;

    struct Accumulator {
        double sum;
    };
    template <class Fields>
    void bind(Fields& f) {
        f.own(rho, Fields::Density);
        f.own(out, Fields::TimeStepLimit);
    }
    KOKKOS_INLINE_FUNCTION void begin(int, Accumulator& a) const { a.sum = 0.0; }
    KOKKOS_INLINE_FUNCTION void interact(int, int j, const kernels::PairGeometry<3>&,
                                         Accumulator& a) const {
        a.sum += rho(j);
    }
    KOKKOS_INLINE_FUNCTION void finish(int i, const Accumulator& a) const { out(i) = a.sum; }
};

TEST(PassReads, ANeighbourReadOfAnOwnFieldStops) {
    if (!kChecksReads)
        GTEST_SKIP() << "needs BILLOW_CHECK_PASS_READS (scripts/build asan)";
    const ParticleData ics = ghostScene();
    const FieldMask fields = kCoreFields | Field::Density | Field::TimeStepLimit;
    Box<3> box;
    for (int d = 0; d < 3; ++d)
        box.length[d] = ics.box[d];
    HydroDriver<3> driver(box, io::particlesFromHost<3>(ics, fields, fields, 1.0), 0.1,
                          NeighborCriterion::Symmetric, Communicator::self());
    driver.rebuildNeighbors();
    ASSERT_GT(driver.particles().nGhost(), 0) << "the scene must have ghosts";
    Kokkos::deep_copy(driver.particles().single(Field::Density), 1.0f);
    ReadsUndeclaredNeighbourField pass;
    driver.bind(pass);
    const IndexView<> all = allIndices("test::all", driver.particles().nLocal());
    // The Serial back end's bounds check throws (a device's aborts the kernel).
    try {
        driver.pass("test::undeclared", pass, all);
        ADD_FAILURE() << "reading the density of a ghost through an `own` View must stop";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("View bounds error of view billow::Density"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
