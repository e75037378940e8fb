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
    const auto n = static_cast<long long>(p.globalSize());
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

void writeParticles(const h5::File& file, const ParticleData& p) {
    h5::Handle gas(H5Gcreate2(file.id(), "PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Gclose);
    const h5::Rows rows{p.offset, p.size(), p.globalSize()};
    const hid_t g = gas.id();
    h5::writeDataset(file, g, "Coordinates", p.coordinates.data(), rows, 3);
    h5::writeDataset(file, g, "Velocities", p.velocities.data(), rows, 3);
    h5::writeDataset(file, g, "Masses", p.masses.data(), rows, 1);
    h5::writeDataset(file, g, "SmoothingLength", p.smoothing_length.data(), rows, 1);
    h5::writeDataset(file, g, "InternalEnergy", p.internal_energy.data(), rows, 1);
    std::vector<long long> ids(p.ids.begin(), p.ids.end());
    h5::writeDataset(file, g, "ParticleIDs", ids.data(), rows);
    for (const auto& d : p.extra)
        h5::writeDataset(file, g, d.name, d.data.data(), rows, d.columns);
}

// Every rank of a parallel file must write the same attributes: rank 0's metadata, sent to all
// (the build information's thread count, for one, may differ between ranks).
SnapshotMeta rankZeroMeta(const SnapshotMeta& meta, const Communicator& comm) {
    if (comm.size() == 1)
        return meta;
    using Pairs = std::vector<std::pair<std::string, std::string>>;
    std::vector<char> bytes;
    const auto put = [&](const std::string& text) {
        const std::string size = std::to_string(text.size()) + ":";
        bytes.insert(bytes.end(), size.begin(), size.end());
        bytes.insert(bytes.end(), text.begin(), text.end());
    };
    const auto putPairs = [&](const Pairs& pairs) {
        put(std::to_string(pairs.size()));
        for (const auto& [key, value] : pairs) {
            put(key);
            put(value);
        }
    };
    put(meta.deck_yaml);
    put(meta.restart_diagnostics);
    putPairs(meta.params);
    putPairs(meta.code);
    putPairs(meta.restart);
    bytes = comm.broadcast(bytes);

    std::size_t at = 0;
    const auto get = [&] {
        const std::size_t colon = std::find(bytes.begin() + at, bytes.end(), ':') - bytes.begin();
        const std::size_t size = std::stoul(std::string(bytes.begin() + at, bytes.begin() + colon));
        at = colon + 1 + size;
        return std::string(bytes.begin() + colon + 1, bytes.begin() + at);
    };
    const auto getPairs = [&] {
        Pairs pairs(std::stoul(get()));
        for (auto& [key, value] : pairs) {
            key = get();
            value = get();
        }
        return pairs;
    };
    SnapshotMeta out;
    out.deck_yaml = get();
    out.restart_diagnostics = get();
    out.params = getPairs();
    out.code = getPairs();
    out.restart = getPairs();
    return out;
}

void writeStrings(hid_t file, const char* group,
                  const std::vector<std::pair<std::string, std::string>>& values) {
    h5::Handle g(H5Gcreate2(file, group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [key, value] : values)
        h5::writeAttribute(g.id(), key, value);
}

} // namespace

void writeSnapshot(const std::string& path, const ParticleData& particles,
                   const SnapshotMeta& any_rank_meta, const Communicator& comm) {
    if (particles.smoothing_length.size() != particles.size())
        throw std::logic_error("billow: snapshot without smoothing lengths");
    const SnapshotMeta meta = rankZeroMeta(any_rank_meta, comm);
    writeAtomically(
        path,
        [&](const std::string& tmp) {
            h5::QuietErrors quiet; // failures become exceptions with billow's own message
            const h5::File file = h5::File::create(tmp, comm);
            if (!file.valid())
                throw std::runtime_error("billow: cannot create " + tmp);
            writeHeader(file.id(), particles);
            writeParticles(file, particles);
            auto params = meta.params;
            params.emplace_back("yaml", meta.deck_yaml);
            writeStrings(file.id(), "Parameters", params);
            writeStrings(file.id(), "Code", meta.code);
            if (!meta.restart.empty()) {
                writeStrings(file.id(), "Restart", meta.restart);
                h5::Handle restart(H5Gopen2(file.id(), "Restart", H5P_DEFAULT), H5Gclose);
                h5::writeText(file, restart.id(), "Diagnostics", meta.restart_diagnostics);
            }
        },
        comm);
}

} // namespace billow::io
