//! \brief Particle store: structure-of-arrays Views of local particles followed by ghosts.
//!
//! Indices [0, nLocal()) are the particles this rank owns; [nLocal(), nTotal()) are ghosts,
//! copies of local particles (periodic images) or, under MPI, of other ranks' particles, filled
//! by the halo step. Kernels read ghosts like any other particle and write only locals.
#pragma once

#include "core/Fields.hpp"
#include "core/Types.hpp"

#include <array>
#include <string>

namespace billow {

//! Structure of arrays for one particle species in Dim dimensions.
template <int Dim>
class ParticleSet {
public:
    //! Allocates `n_local` particles with the core fields and the optional fields in `fields`.
    explicit ParticleSet(Index n_local, FieldMask fields = kCoreFields);

    //! Number of particles owned by this rank.
    Index nLocal() const { return _n_local; }
    //! Number of ghost particles after the locals.
    Index nGhost() const { return _n_ghost; }
    //! Locals plus ghosts.
    Index nTotal() const { return _n_local + _n_ghost; }
    //! Fields this set holds.
    FieldMask fields() const { return _fields; }
    //! Whether an optional field is allocated.
    bool has(ScalarField f) const { return _fields.has(bitOf(f)); }

    //! Sets the number of ghosts, growing storage (and keeping local data) when needed.
    void resizeGhosts(Index n_ghost);
    //! Reorders the local particles: new particle k is old particle `order(k)`. Drops ghosts.
    void permuteLocal(const IndexView<>& order);

    //! Positions.
    VectorView<Dim> x;
    //! Velocities.
    VectorView<Dim> v;
    //! Masses.
    ScalarView<> m;
    //! Smoothing lengths (half the kernel support radius).
    ScalarView<> h;
    //! Global IDs.
    Kokkos::View<ParticleId*, MemSpace> id;

    //! An optional scalar field; throws std::logic_error if the scene did not allocate it.
    const ScalarView<>& scalar(ScalarField f) const;

private:
    void allocate(Index capacity);

    Index _n_local = 0;
    Index _n_ghost = 0;
    Index _capacity = 0;
    FieldMask _fields;
    std::array<ScalarView<>, static_cast<int>(ScalarField::Count)> _scalars;
};

//! Human-readable field name (for snapshots and errors).
std::string fieldName(ScalarField f);

} // namespace billow
