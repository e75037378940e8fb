//! \brief The table of generators: their names (scene.initial_conditions.generator) and functions.
#include "scenes/Generators.hpp"

namespace billow::scenes {

namespace {

using Generator = ParticleData (*)(io::SectionReader&, const SceneOptions&, const Units&);

struct Entry {
    const char* name;
    Generator make;
};

// In the order the deck reference and error messages list them.
const Entry kGenerators[] = {
    {"lattice", [](io::SectionReader& r, const SceneOptions& s,
                   const Units&) { return generateLattice(r, s); }},
    {"shock_tube", [](io::SectionReader& r, const SceneOptions& s,
                      const Units&) { return generateShockTube(r, s); }},
    {"sedov",
     [](io::SectionReader& r, const SceneOptions& s, const Units&) { return generateSedov(r, s); }},
    {"gresho", [](io::SectionReader& r, const SceneOptions& s,
                  const Units&) { return generateGresho(r, s); }},
    {"kelvin_helmholtz", generateKelvinHelmholtz},
    {"shear_ramp", [](io::SectionReader& r, const SceneOptions& s,
                      const Units&) { return generateShearRamp(r, s); }},
    {"mcnally", [](io::SectionReader& r, const SceneOptions& s,
                   const Units&) { return generateMcNally(r, s); }},
    {"shear_wave", [](io::SectionReader& r, const SceneOptions& s,
                      const Units&) { return generateShearWave(r, s); }},
};

} // namespace

const std::vector<std::string>& generatorNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& e : kGenerators)
            n.push_back(e.name);
        return n;
    }();
    return names;
}

ParticleData generate(io::Deck& deck, const SceneOptions& scene, const Units& units) {
    io::SectionReader r(deck, "scene.initial_conditions", true);
    r.get<std::string>("generator", scene.generator);
    ParticleData p;
    for (const auto& e : kGenerators)
        if (scene.generator == e.name)
            p = e.make(r, scene, units);
    r.finish();
    return p;
}

} // namespace billow::scenes
