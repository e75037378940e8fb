//! \brief Gadget/SWIFT IC reader.
#include "io/InitialConditions.hpp"

#include "comm/AgreeOnError.hpp"
#include "core/InputError.hpp"
#include "io/Hdf5.hpp"

#include <cmath>
#include <sstream>

namespace billow::io {

namespace {

std::string shapeText(const std::vector<hsize_t>& shape) {
    if (shape.empty())
        return "missing";
    std::ostringstream s;
    for (std::size_t k = 0; k < shape.size(); ++k)
        s << (k ? " x " : "") << shape[k];
    return s.str();
}

// Reads this rank's `rows` of a dataset that must have shape N (columns == 1) or N x columns,
// N = rows.total.
void readColumns(const h5::File& h5file, hid_t gas, const std::string& file,
                 const std::string& name, h5::Rows rows, int columns, std::vector<double>& out) {
    const std::size_t n = rows.total;
    const auto shape = h5::datasetShape(gas, name);
    const bool ok = columns == 1 ? (shape.size() == 1 && shape[0] == n)
                                 : (shape.size() == 2 && shape[0] == n &&
                                    shape[1] == static_cast<hsize_t>(columns));
    if (!ok) {
        std::ostringstream expected;
        expected << n;
        if (columns > 1)
            expected << " x " << columns;
        throw InputError(file + ": dataset /PartType0/" + name + " has shape " + shapeText(shape) +
                         ", expected " + expected.str());
    }
    out.resize(rows.count * columns);
    if (!h5::readDataset(h5file, gas, name, H5T_NATIVE_DOUBLE, out.data(), rows))
        throw InputError(file + ": cannot read /PartType0/" + name + " as numbers");
}

} // namespace

void validateParticles(const ParticleData& p, const std::string& source) {
    const std::size_t n = p.size();
    auto check = [&](const std::vector<double>& values, const char* name, bool positive) {
        for (std::size_t k = 0; k < values.size(); ++k) {
            if (!std::isfinite(values[k]) || (positive && !(values[k] > 0.0))) {
                std::ostringstream msg;
                msg << source << ": " << name << " of particle "
                    << p.offset + k / (values.size() / n) << " is " << values[k]
                    << ", expected a finite" << (positive ? " positive" : "") << " number";
                throw InputError(msg.str());
            }
        }
    };
    if (p.globalSize() == 0)
        throw InputError(source + ": no gas particles (PartType0 is empty)");
    check(p.coordinates, "Coordinates", false);
    check(p.velocities, "Velocities", false);
    check(p.masses, "Masses", true);
    check(p.internal_energy, "InternalEnergy", false);
    check(p.smoothing_length, "SmoothingLength", true);
    for (std::size_t k = 0; k < p.internal_energy.size(); ++k)
        if (p.internal_energy[k] < 0.0)
            throw InputError(source + ": InternalEnergy of particle " +
                             std::to_string(p.offset + k) + " is negative");
    for (std::size_t k = 0; k < n; ++k)
        for (int d = p.dimension; d < 3; ++d)
            if (p.coordinates[3 * k + d] != 0.0 || p.velocities[3 * k + d] != 0.0)
                throw InputError(source + ": particle " + std::to_string(p.offset + k) +
                                 " has a non-zero " + "component " + std::to_string(d) + " in a " +
                                 std::to_string(p.dimension) + "D run");
}

ParticleData readInitialConditions(const std::string& path, int dimension,
                                   const Communicator& comm) {
    const h5::File file = h5::openForReading(path, "initial-conditions file", comm);
    h5::QuietErrors quiet;
    if (!h5::exists(file.id(), "PartType0"))
        throw InputError(path + ": no /PartType0 group (gas particles) in the IC file");
    h5::Handle gas(H5Gopen2(file.id(), "PartType0", H5P_DEFAULT), H5Gclose);

    ParticleData p;
    p.dimension = dimension;
    std::vector<double> num_part, high_word, mass_table;
    if (h5::exists(file.id(), "Header")) {
        h5::Handle header(H5Gopen2(file.id(), "Header", H5P_DEFAULT), H5Gclose);
        const auto dim = h5::readAttribute(header.id(), "Dimension");
        if (!dim.empty() && static_cast<int>(dim[0]) != dimension)
            throw InputError(path + ": /Header Dimension is " + std::to_string(int(dim[0])) +
                             " but the deck's scene.dimension is " + std::to_string(dimension));
        // billow's own full box wins over the scalar BoxSize it writes for yt.
        auto box = h5::readAttribute(header.id(), "BoxLengths");
        if (box.empty())
            box = h5::readAttribute(header.id(), "BoxSize");
        if (box.size() == 1)
            box.assign(dimension, box[0]);
        for (double L : box)
            if (!std::isfinite(L) || L < 0.0)
                throw InputError(path + ": /Header BoxSize has the value " + std::to_string(L) +
                                 ", expected positive lengths");
        // Gadget writes BoxSize = 0 for open boxes: no box, the deck must give one.
        if (!box.empty() && box[0] == 0.0)
            box.clear();
        if (!box.empty()) {
            if (static_cast<int>(box.size()) < dimension)
                throw InputError(path + ": /Header BoxSize has " + std::to_string(box.size()) +
                                 " values, expected 1 or " + std::to_string(dimension));
            box.resize(dimension);
            p.box = box;
        }
        const auto time = h5::readAttribute(header.id(), "Time");
        p.time = time.empty() ? 0.0 : time[0];
        num_part = h5::readAttribute(header.id(), "NumPart_Total");
        high_word = h5::readAttribute(header.id(), "NumPart_Total_HighWord");
        mass_table = h5::readAttribute(header.id(), "MassTable");
    }

    const auto coord_shape = h5::datasetShape(gas.id(), "Coordinates");
    if (coord_shape.size() != 2 || coord_shape[1] != 3)
        throw InputError(path + ": dataset /PartType0/Coordinates has shape " +
                         shapeText(coord_shape) + ", expected N x 3");
    const std::size_t n = coord_shape[0];
    const h5::Rows rows = h5::Rows::share(n, comm);

    p.offset = rows.first;
    p.total = n;
    readColumns(file, gas.id(), path, "Coordinates", rows, 3, p.coordinates);
    if (!num_part.empty()) {
        const double total = num_part[0] + (high_word.empty() ? 0.0 : high_word[0] * 4294967296.0);
        if (total != static_cast<double>(n))
            throw InputError(path + ": /Header NumPart_Total[0] is " + std::to_string(long(total)) +
                             " but /PartType0/Coordinates has " + std::to_string(n) + " rows");
    }
    // Gadget files may give one mass for all gas particles in MassTable[0] instead.
    if (!h5::exists(gas.id(), "Masses") && !mass_table.empty() && mass_table[0] > 0.0)
        p.masses.assign(rows.count, mass_table[0]);
    else
        readColumns(file, gas.id(), path, "Masses", rows, 1, p.masses);
    readColumns(file, gas.id(), path, "InternalEnergy", rows, 1, p.internal_energy);
    if (h5::exists(gas.id(), "Velocities"))
        readColumns(file, gas.id(), path, "Velocities", rows, 3, p.velocities);
    else
        p.velocities.assign(3 * rows.count, 0.0);
    if (h5::exists(gas.id(), "SmoothingLength"))
        readColumns(file, gas.id(), path, "SmoothingLength", rows, 1, p.smoothing_length);
    if (h5::exists(gas.id(), "ParticleIDs")) {
        const auto shape = h5::datasetShape(gas.id(), "ParticleIDs");
        if (shape.size() != 1 || shape[0] != n)
            throw InputError(path + ": dataset /PartType0/ParticleIDs has shape " +
                             shapeText(shape) + ", expected " + std::to_string(n));
        std::vector<long long> ids(rows.count);
        if (!h5::readDataset(file, gas.id(), "ParticleIDs", H5T_NATIVE_LLONG, ids.data(), rows))
            throw InputError(path + ": cannot read /PartType0/ParticleIDs as integers");
        p.ids.assign(ids.begin(), ids.end());
    } else {
        p.ids.resize(rows.count);
        for (std::size_t k = 0; k < rows.count; ++k)
            p.ids[k] = static_cast<std::int64_t>(rows.first + k + 1);
    }
    agreeOnInputError(comm, [&] { validateParticles(p, path); });
    return p;
}

ParticleData readSnapshot(const std::string& path, int dimension,
                          const std::vector<std::string>& extras, const Communicator& comm) {
    ParticleData p = readInitialConditions(path, dimension, comm);
    const h5::File file = h5::openForReading(path, "snapshot", comm);
    h5::QuietErrors quiet;
    h5::Handle gas(H5Gopen2(file.id(), "/PartType0", H5P_DEFAULT), H5Gclose);
    const h5::Rows rows{p.offset, p.size(), p.globalSize()};
    for (const auto& name : extras) {
        if (!h5::exists(gas.id(), name))
            continue;
        const auto shape = h5::datasetShape(gas.id(), name);
        const int columns = shape.size() == 2 ? static_cast<int>(shape[1]) : 1;
        Dataset d{name, columns, {}};
        readColumns(file, gas.id(), path, name, rows, columns, d.data);
        p.extra.push_back(std::move(d));
    }
    return p;
}

} // namespace billow::io
