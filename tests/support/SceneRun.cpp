//! \brief runScene and readSnapshot of the validation harness.
#include "support/SceneRun.hpp"

#include "app/Factory.hpp"
#include "io/Hdf5.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#ifndef BILLOW_SOURCE_DIR
#error "BILLOW_SOURCE_DIR must name the source tree"
#endif

namespace billow::test {

const std::vector<double>& SnapshotData::operator[](const std::string& name) const {
    const auto it = scalars.find(name);
    if (it == scalars.end())
        throw std::runtime_error("snapshot has no dataset " + name);
    return it->second;
}

SnapshotData readSnapshot(const std::string& path) {
    namespace h5 = io::h5;
    h5::QuietErrors quiet;
    h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.valid())
        throw std::runtime_error("cannot open " + path);
    SnapshotData s;
    {
        h5::Handle header(H5Gopen2(file.id(), "Header", H5P_DEFAULT), H5Gclose);
        s.time = h5::readAttribute(header.id(), "Time").at(0);
    }
    h5::Handle group(H5Gopen2(file.id(), "PartType0", H5P_DEFAULT), H5Gclose);
    hsize_t count = 0;
    H5Gget_num_objs(group.id(), &count);
    for (hsize_t k = 0; k < count; ++k) {
        char name[256];
        H5Gget_objname_by_idx(group.id(), k, name, sizeof(name));
        const auto shape = h5::datasetShape(group.id(), name);
        std::size_t n = 1;
        for (auto e : shape)
            n *= e;
        std::vector<double> data(n);
        h5::readDataset(group.id(), name, H5T_NATIVE_DOUBLE, data.data());
        const std::string key = name;
        if (key == "Coordinates")
            s.x = std::move(data);
        else if (key == "Velocities")
            s.v = std::move(data);
        else if (shape.size() == 1)
            s.scalars[key] = std::move(data);
    }
    return s;
}

std::string inputPath(const std::string& relative) {
    return std::string(BILLOW_SOURCE_DIR) + "/inputs/" + relative;
}

namespace {

// The (quantity, value) rows of a two-column CSV with a header.
std::vector<std::pair<std::string, double>> readCsvText(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::pair<std::string, double>> rows;
    while (std::getline(in, line)) {
        const auto comma = line.find(',');
        if (comma != std::string::npos)
            rows.emplace_back(line.substr(0, comma), std::stod(line.substr(comma + 1)));
    }
    return rows;
}

} // namespace

std::vector<std::map<std::string, double>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    {
        std::stringstream header(line);
        std::string name;
        while (std::getline(header, name, ','))
            names.push_back(name);
    }
    std::vector<std::map<std::string, double>> rows;
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::string cell;
        std::map<std::string, double> values;
        for (std::size_t c = 0; c < names.size() && std::getline(row, cell, ','); ++c)
            values[names[c]] = std::stod(cell);
        rows.push_back(values);
    }
    return rows;
}

std::map<std::string, double> readKhiSummary(const std::string& directory) {
    std::map<std::string, double> summary;
    for (const auto& row : readCsvText(directory + "/khi_summary.csv"))
        summary[row.first] = row.second;
    return summary;
}

SceneRun runScene(const std::string& deck_file, const std::vector<std::string>& overrides,
                  const std::string& tag) {
    namespace fs = std::filesystem;
    SceneRun run;
    run.directory = (fs::current_path() / ("scene_" + tag)).string();
    fs::remove_all(run.directory);
    io::Deck deck = io::Deck::fromFile(inputPath(deck_file));
    deck.applyOverride("output.directory=" + run.directory);
    deck.applyOverride("output.progress=never");
    for (const auto& o : overrides)
        deck.applyOverride(o);
    PreparedRun prepared = prepareRun(deck);
    const auto start = std::chrono::steady_clock::now();
    prepared.run();
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.diagnostics = readCsv(run.directory + "/diagnostics.csv");
    std::string last;
    for (const auto& entry : fs::directory_iterator(run.directory)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("snapshot_", 0) == 0 && name != "snapshot_failure.hdf5" &&
            entry.path().string() > last)
            last = entry.path().string();
    }
    run.final = readSnapshot(last);
    return run;
}

} // namespace billow::test
