//! \brief Snapshot write / IC read round trip, IC validation errors and atomic writes.
#include "io/Snapshot.hpp"
#include "core/InputError.hpp"
#include "io/InitialConditions.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>

namespace {

using namespace billow;
namespace fs = std::filesystem;

ParticleData sample(int dim, std::size_t n) {
    ParticleData p;
    p.dimension = dim;
    p.box.assign(dim, 2.0);
    p.box[0] = 3.0;
    p.time = 0.25;
    p.coordinates.assign(3 * n, 0.0);
    p.velocities.assign(3 * n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        for (int d = 0; d < dim; ++d) {
            p.coordinates[3 * k + d] = 0.01 * (k + 1) + d;
            p.velocities[3 * k + d] = -0.5 * d + 1e-3 * k;
        }
        p.masses.push_back(1.0 + 1e-3 * k);
        p.internal_energy.push_back(2.0 + k);
        p.smoothing_length.push_back(0.1 + 1e-4 * k);
        p.ids.push_back(1000 + static_cast<std::int64_t>(k));
    }
    p.extra.push_back({"Density", 1, std::vector<double>(n, 1.5)});
    return p;
}

// This process' scratch directory, removed at exit so that test runs leave nothing behind.
fs::path tempDir() {
    static const struct Scratch {
        fs::path dir =
            fs::temp_directory_path() / ("billow_snapshot_test_" + std::to_string(::getpid()));
        ~Scratch() {
            std::error_code ignored;
            fs::remove_all(dir, ignored);
        }
    } scratch;
    fs::create_directories(scratch.dir);
    return scratch.dir;
}

TEST(Snapshot, RoundTripsThroughTheICReader) {
    for (int dim = 1; dim <= 3; ++dim) {
        const auto path = (tempDir() / ("round" + std::to_string(dim) + ".hdf5")).string();
        const auto written = sample(dim, 17);
        io::SnapshotMeta meta;
        meta.deck_yaml = "a: 1\n";
        meta.params = {{"hydro.kernel", "wendland_c6"}};
        io::writeSnapshot(path, written, meta);
        const auto read = io::readInitialConditions(path, dim);
        EXPECT_EQ(read.box, written.box);
        EXPECT_EQ(read.time, written.time);
        EXPECT_EQ(read.coordinates, written.coordinates);
        EXPECT_EQ(read.velocities, written.velocities);
        EXPECT_EQ(read.masses, written.masses);
        EXPECT_EQ(read.internal_energy, written.internal_energy);
        EXPECT_EQ(read.smoothing_length, written.smoothing_length);
        EXPECT_EQ(read.ids, written.ids);
    }
}

TEST(Snapshot, HeaderHasTheGadgetAttributes) {
    const auto path = (tempDir() / "header.hdf5").string();
    io::writeSnapshot(path, sample(3, 5), {});
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    hid_t header = H5Gopen2(file, "Header", H5P_DEFAULT);
    for (const char* name :
         {"Time", "BoxSize", "NumPart_ThisFile", "NumPart_Total", "NumPart_Total_HighWord",
          "MassTable", "NumFilesPerSnapshot", "Redshift", "Omega0", "OmegaLambda", "HubbleParam",
          "Flag_Sfr", "Flag_Cooling", "Dimension", "BoxLengths"})
        EXPECT_GT(H5Aexists(header, name), 0) << name;
    // yt's Gadget frontend breaks on a Code attribute in the header.
    EXPECT_EQ(H5Aexists(header, "Code"), 0);
    for (const char* name : {"PartType0/Coordinates", "PartType0/Density",
                             "PartType0/SmoothingLength", "Parameters", "Code"})
        EXPECT_GT(H5Lexists(file, name, H5P_DEFAULT), 0) << name;
    H5Gclose(header);
    H5Fclose(file);
}

TEST(Snapshot, FailedWriteLeavesNoFileBehind) {
    const auto dir = tempDir() / "atomic";
    fs::create_directories(dir);
    auto bad = sample(2, 4);
    bad.extra.push_back({"Density", 1, std::vector<double>(4, 1.0)}); // duplicate name fails
    EXPECT_THROW(io::writeSnapshot((dir / "s.hdf5").string(), bad, {}), std::runtime_error);
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(InitialConditions, ErrorsNameTheFileAndDataset) {
    const auto dir = tempDir();
    auto expectError = [&](const std::string& path, int dim, const std::string& fragment) {
        try {
            io::readInitialConditions(path, dim);
            ADD_FAILURE() << "no error for " << path;
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(path), std::string::npos) << msg;
            EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
        }
    };
    expectError((dir / "missing.hdf5").string(), 3, "missing or not an HDF5 file");

    auto nan = sample(3, 6);
    nan.masses[4] = std::nan("");
    const auto nan_path = (dir / "nan.hdf5").string();
    io::writeSnapshot(nan_path, nan, {});
    expectError(nan_path, 3, "Masses of particle 4");

    const auto good = (dir / "good3d.hdf5").string();
    io::writeSnapshot(good, sample(3, 6), {});
    expectError(good, 2, "Dimension is 3");

    auto shifted = sample(1, 6);
    shifted.coordinates[3 * 2 + 1] = 0.5; // y in a 1D run
    const auto y_path = (dir / "y1d.hdf5").string();
    io::writeSnapshot(y_path, shifted, {});
    expectError(y_path, 1, "non-zero component 1");

    // Coordinates of the wrong shape: N x 2 instead of N x 3.
    const auto shape_path = (dir / "shape.hdf5").string();
    {
        hid_t file = H5Fcreate(shape_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        hid_t gas = H5Gcreate2(file, "PartType0", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        const hsize_t dims[2] = {4, 2};
        hid_t space = H5Screate_simple(2, dims, nullptr);
        hid_t set = H5Dcreate2(gas, "Coordinates", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
        const double zeros[8] = {};
        H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros);
        H5Dclose(set);
        H5Sclose(space);
        H5Gclose(gas);
        H5Fclose(file);
    }
    expectError(shape_path, 3, "Coordinates has shape 4 x 2, expected N x 3");
}

} // namespace
