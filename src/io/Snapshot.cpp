//! \brief Snapshot writer. Layout: docs/snapshot-format.md.
#include "io/Snapshot.hpp"

#include "io/AtomicFile.hpp"
#include "io/Hdf5.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace billow::io {

std::string snapshotName(int index) {
    char name[64];
    std::snprintf(name, sizeof(name), "snapshot_%04d.hdf5", index);
    return name;
}

namespace {

void writeHeader(hid_t file, const ParticleData& p) {
    h5::Handle header(H5Gcreate2(file, "Header", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    const auto n = static_cast<long long>(p.size());
    const std::vector<long long> npart{n & 0xffffffffLL, 0, 0, 0, 0, 0};
    const std::vector<long long> high{n >> 32, 0, 0, 0, 0, 0};
    h5::writeAttribute(header.id(), "NumPart_ThisFile", npart, H5T_NATIVE_UINT);
    h5::writeAttribute(header.id(), "NumPart_Total", npart, H5T_NATIVE_UINT);
    h5::writeAttribute(header.id(), "NumPart_Total_HighWord", high, H5T_NATIVE_UINT);
    h5::writeAttribute(header.id(), "MassTable", std::vector<double>(6, 0.0));
    h5::writeAttribute(header.id(), "Time", {p.time}, true);
    // yt's Gadget frontend needs a scalar BoxSize; the largest length keeps every particle
    // inside its cubic domain. The true box is BoxLengths (one value per dimension).
    h5::writeAttribute(header.id(), "BoxSize", {*std::max_element(p.box.begin(), p.box.end())},
                       true);
    h5::writeAttribute(header.id(), "BoxLengths", p.box);
    h5::writeAttribute(header.id(), "Dimension", {p.dimension}, H5T_NATIVE_INT, true);
    h5::writeAttribute(header.id(), "NumFilesPerSnapshot", {1}, H5T_NATIVE_INT, true);
    for (const char* name : {"Redshift", "Omega0", "OmegaLambda"})
        h5::writeAttribute(header.id(), name, {0.0}, true);
    h5::writeAttribute(header.id(), "HubbleParam", {1.0}, true);
    for (const char* flag : {"Flag_Sfr", "Flag_Cooling", "Flag_StellarAge", "Flag_Metals",
                             "Flag_Feedback", "Flag_DoublePrecision"})
        h5::writeAttribute(header.id(), flag, {std::string(flag) == "Flag_DoublePrecision"},
                           H5T_NATIVE_INT, true);
}

void writeParticles(hid_t file, const ParticleData& p) {
    h5::Handle gas(H5Gcreate2(file, "PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    const std::size_t n = p.size();
    h5::writeDataset(gas.id(), "Coordinates", p.coordinates.data(), n, 3);
    h5::writeDataset(gas.id(), "Velocities", p.velocities.data(), n, 3);
    h5::writeDataset(gas.id(), "Masses", p.masses.data(), n, 1);
    h5::writeDataset(gas.id(), "SmoothingLength", p.smoothing_length.data(), n, 1);
    h5::writeDataset(gas.id(), "InternalEnergy", p.internal_energy.data(), n, 1);
    std::vector<long long> ids(p.ids.begin(), p.ids.end());
    h5::writeDataset(gas.id(), "ParticleIDs", ids.data(), n);
    for (const auto& d : p.extra)
        h5::writeDataset(gas.id(), d.name, d.data.data(), n, d.columns);
}

void writeStrings(hid_t file, const char* group,
                  const std::vector<std::pair<std::string, std::string>>& values) {
    h5::Handle g(H5Gcreate2(file, group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [key, value] : values)
        h5::writeAttribute(g.id(), key, value);
}

} // namespace

void writeSnapshot(const std::string& path, const ParticleData& particles,
                   const SnapshotMeta& meta) {
    if (particles.smoothing_length.size() != particles.size())
        throw std::logic_error("billow: snapshot without smoothing lengths");
    writeAtomically(path, [&](const std::string& tmp) {
        h5::QuietErrors quiet; // failures become exceptions with billow's own message
        h5::Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
        if (!file.valid())
            throw std::runtime_error("billow: cannot create " + tmp);
        writeHeader(file.id(), particles);
        writeParticles(file.id(), particles);
        auto params = meta.params;
        params.emplace_back("yaml", meta.deck_yaml);
        writeStrings(file.id(), "Parameters", params);
        writeStrings(file.id(), "Code", meta.code);
        if (!meta.restart.empty()) {
            writeStrings(file.id(), "Restart", meta.restart);
            h5::Handle restart(H5Gopen2(file.id(), "Restart", H5P_DEFAULT), H5Gclose);
            h5::writeText(restart.id(), "Diagnostics", meta.restart_diagnostics);
        }
    });
}

} // namespace billow::io
