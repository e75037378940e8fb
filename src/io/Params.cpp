//! \brief Reading and range-checking of the deck sections.
#include "io/Params.hpp"

#include <cmath>

namespace billow::io {

const std::vector<std::string>& kernelNames() {
    static const std::vector<std::string> names{"cubic_spline", "quintic_spline", "wendland_c2",
                                                "wendland_c4", "wendland_c6"};
    return names;
}

const std::vector<std::string>& schemeNames() {
    static const std::vector<std::string> names{"density"};
    return names;
}

const std::vector<std::string>& generatorNames() {
    static const std::vector<std::string> names{"lattice"};
    return names;
}

SceneParams SceneParams::read(Deck& deck) {
    SceneParams p;
    SectionReader r(deck, "scene", true);
    p.dimension = r.get("dimension", p.dimension);
    if (p.dimension < 1 || p.dimension > 3)
        r.fail("dimension", "1, 2 or 3");
    if (r.has("box")) {
        p.box = r.get("box", p.box);
        if (static_cast<int>(p.box.size()) != p.dimension)
            r.fail("box", "one length per dimension (" + std::to_string(p.dimension) + ")");
        for (double L : p.box)
            if (!(L > 0.0))
                r.fail("box", "positive lengths");
    }
    p.periodic = r.get("periodic", p.periodic);
    p.gamma = r.get("gamma", p.gamma);
    if (!(p.gamma > 1.0))
        r.fail("gamma", "a number > 1");
    SectionReader ic = r.section("initial_conditions", true);
    if (ic.has("file") == ic.has("generator"))
        throw InputError(deck.name() + ": scene.initial_conditions needs exactly one of "
                                       "'file' or 'generator'");
    if (ic.has("file")) {
        p.ic_file = ic.get<std::string>("file", "");
        if (p.ic_file.empty())
            ic.fail("file", "the path of an HDF5 initial-conditions file");
        ic.finish();
    } else {
        p.generator = ic.choice("generator", "", generatorNames());
    }
    r.finish();
    if (p.box.empty() && p.ic_file.empty())
        r.fail("box", "box lengths (required unless the IC file provides BoxSize)");
    return p;
}

HydroParams HydroParams::read(Deck& deck) {
    HydroParams p;
    SectionReader r(deck, "hydro");
    p.scheme = r.choice("scheme", p.scheme, schemeNames());
    p.kernel = r.choice("kernel", p.kernel, kernelNames());
    p.neighbours = r.get("neighbours", p.neighbours);
    if (!(p.neighbours >= 2.0 && p.neighbours <= 10000.0))
        r.fail("neighbours", "a number in [2, 10000]");
    p.search_skin = r.get("search_skin", p.search_skin);
    if (!(p.search_skin >= 0.0 && p.search_skin <= 1.0))
        r.fail("search_skin", "a number in [0, 1]");
    r.finish();
    return p;
}

TimeParams TimeParams::read(Deck& deck) {
    TimeParams p;
    SectionReader r(deck, "time");
    p.begin_given = r.has("begin");
    p.begin = r.get("begin", p.begin);
    p.end = r.get("end", p.end);
    if (p.end < p.begin)
        r.fail("end", "a time >= time.begin (" + std::to_string(p.begin) + ")");
    p.courant = r.get("courant", p.courant);
    if (!(p.courant > 0.0 && p.courant <= 1.0))
        r.fail("courant", "a number in (0, 1]");
    p.max_steps = r.get("max_steps", p.max_steps);
    if (p.max_steps < 0)
        r.fail("max_steps", "an integer >= 0");
    r.finish();
    return p;
}

OutputParams OutputParams::read(Deck& deck) {
    OutputParams p;
    SectionReader r(deck, "output");
    p.directory = r.get("directory", p.directory);
    if (p.directory.empty())
        r.fail("directory", "a non-empty path");
    p.snapshot_every = r.get("snapshot_every", p.snapshot_every);
    if (!(p.snapshot_every >= 0.0))
        r.fail("snapshot_every", "a time >= 0");
    p.diagnostics_every = r.get("diagnostics_every", p.diagnostics_every);
    if (p.diagnostics_every < 1)
        r.fail("diagnostics_every", "an integer >= 1");
    p.progress = r.choice("progress", p.progress, {"auto", "always", "never"});
    r.finish();
    return p;
}

RunConfig RunConfig::read(Deck& deck) {
    static const std::vector<std::string> sections{"scene", "hydro", "time", "output"};
    for (const auto& entry : deck.root()) {
        if (!entry.first.IsScalar())
            throw InputError(deck.where(entry.first) + "section names must be plain names");
        const std::string name = entry.first.as<std::string>();
        bool known = false;
        for (const auto& s : sections)
            known = known || s == name;
        if (!known)
            throw InputError(deck.where(entry.first) + "unknown section '" + name +
                             "'; allowed: scene | hydro | time | output");
    }
    RunConfig c;
    c.scene = SceneParams::read(deck);
    c.hydro = HydroParams::read(deck);
    c.time = TimeParams::read(deck);
    c.output = OutputParams::read(deck);
    return c;
}

} // namespace billow::io
