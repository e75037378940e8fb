//! \brief Dispatch from generator names to generator functions.
#include "scenes/Generators.hpp"

namespace billow::scenes {

io::ParticleData generate(io::Deck& deck, const io::SceneParams& scene,
                          const io::UnitsParams& units) {
    io::SectionReader r(deck, "scene.initial_conditions", true);
    r.get<std::string>("generator", scene.generator);
    io::ParticleData p;
    if (scene.generator == "lattice")
        p = generateLattice(r, scene);
    else if (scene.generator == "shock_tube")
        p = generateShockTube(r, scene);
    else if (scene.generator == "sedov")
        p = generateSedov(r, scene);
    else if (scene.generator == "gresho")
        p = generateGresho(r, scene);
    else if (scene.generator == "kelvin_helmholtz")
        p = generateKelvinHelmholtz(r, scene, units);
    else if (scene.generator == "shear_ramp")
        p = generateShearRamp(r, scene);
    else if (scene.generator == "mcnally")
        p = generateMcNally(r, scene);
    else if (scene.generator == "shear_wave")
        p = generateShearWave(r, scene);
    r.finish();
    return p;
}

} // namespace billow::scenes
