//! \brief Implementation of the small HDF5 helpers.
#include "io/Hdf5.hpp"

#include "core/InputError.hpp"

#include <stdexcept>

namespace billow::io::h5 {

namespace {

void check(herr_t status, const std::string& what) {
    if (status < 0)
        throw std::runtime_error("billow: HDF5 failed to write " + what);
}

Handle makeSpace(const std::vector<hsize_t>& dims, bool scalar) {
    if (scalar)
        return Handle(H5Screate(H5S_SCALAR), H5Sclose);
    return Handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
}

// {rows} or {rows, columns}: the shape billow gives an N-row dataset.
std::vector<hsize_t> shapeOf(std::size_t rows, int columns) {
    std::vector<hsize_t> dims{rows};
    if (columns > 1)
        dims.push_back(static_cast<hsize_t>(columns));
    return dims;
}

// The memory space of this rank's rows (every column), with the file space narrowed to the
// same rows. A rank with no rows selects nothing in either, yet still joins a collective
// transfer.
Handle selectRows(hid_t file_space, Rows rows, int columns) {
    const int rank = H5Sget_simple_extent_ndims(file_space) == 2 ? 2 : 1;
    const hsize_t start[2] = {rows.first, 0};
    const hsize_t count[2] = {rows.count, static_cast<hsize_t>(columns)};
    const hsize_t memory_shape[2] = {rows.count > 0 ? rows.count : 1, count[1]};
    Handle memory(H5Screate_simple(rank, memory_shape, nullptr), H5Sclose);
    if (rows.count == 0) {
        H5Sselect_none(file_space);
        H5Sselect_none(memory.id());
    } else {
        H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    }
    return memory;
}

void writeRows(const File& file, hid_t group, const std::string& name, hid_t file_type,
               hid_t mem_type, const void* data, Rows rows, int columns) {
    Handle space = makeSpace(shapeOf(rows.total, columns), false);
    Handle set(H5Dcreate2(group, name.c_str(), file_type, space.id(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose);
    Handle memory = selectRows(space.id(), rows, columns);
    // HDF5 wants a buffer even where this rank writes nothing.
    static const char nothing[16] = {};
    const herr_t status = set.valid() ? H5Dwrite(set.id(), mem_type, memory.id(), space.id(),
                                                 file.transfer(), data != nullptr ? data : nothing)
                                      : -1;
    check(file.everywhere(status >= 0) ? 0 : -1, name);
}

} // namespace

Rows Rows::share(std::size_t n, const Communicator& comm) {
    const std::size_t ranks = comm.size(), r = comm.rank();
    return {n * r / ranks, n * (r + 1) / ranks - n * r / ranks, n};
}

// File access through MPI-IO on MPI_COMM_WORLD when `comm` has MPI, else the default driver.
Handle accessList(const Communicator& comm) {
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (comm.usesMpi())
        H5Pset_fapl_mpio(access.id(), MPI_COMM_WORLD, MPI_INFO_NULL);
    return access;
}

// Data transfers to match: collective MPI-IO, or the default.
hid_t transferList(const Communicator& comm) {
    const hid_t transfer = H5Pcreate(H5P_DATASET_XFER);
    if (comm.usesMpi())
        H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
    return transfer;
}

File File::create(const std::string& path, const Communicator& comm) {
    const Handle access = accessList(comm);
    return File(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id()),
                transferList(comm), comm);
}

File File::open(const std::string& path, const Communicator& comm) {
    const Handle access = accessList(comm);
    return File(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.id()), transferList(comm), comm);
}

File openForReading(const std::string& path, const std::string& what, const Communicator& comm) {
    QuietErrors quiet;
    if (H5Fis_hdf5(path.c_str()) <= 0)
        throw InputError(path + ": " + what + " is missing or not an HDF5 file");
    File file = File::open(path, comm);
    if (!file.valid())
        throw InputError(path + ": cannot open the " + what + " (truncated or corrupted?)");
    return file;
}

void writeAttribute(hid_t obj, const std::string& name, const std::vector<double>& values,
                    bool scalar) {
    Handle space = makeSpace({values.size()}, scalar);
    Handle attr(
        H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    check(attr.valid() ? H5Awrite(attr.id(), H5T_NATIVE_DOUBLE, values.data()) : -1, name);
}

void writeAttribute(hid_t obj, const std::string& name, const std::vector<long long>& values,
                    hid_t type, bool scalar) {
    Handle space = makeSpace({values.size()}, scalar);
    Handle attr(H5Acreate2(obj, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose);
    check(attr.valid() ? H5Awrite(attr.id(), H5T_NATIVE_LLONG, values.data()) : -1, name);
}

void writeAttribute(hid_t obj, const std::string& name, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.id(), value.empty() ? 1 : value.size());
    H5Tset_strpad(type.id(), H5T_STR_NULLPAD);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle attr(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose);
    const char empty = '\0';
    check(attr.valid() ? H5Awrite(attr.id(), type.id(), value.empty() ? &empty : value.data()) : -1,
          name);
}

void writeDataset(const File& file, hid_t group, const std::string& name, const double* data,
                  Rows rows, int columns) {
    writeRows(file, group, name, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, data, rows, columns);
}

void writeDataset(const File& file, hid_t group, const std::string& name, const long long* data,
                  Rows rows) {
    writeRows(file, group, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, data, rows, 1);
}

void writeText(const File& file, hid_t group, const std::string& name, const std::string& text) {
    // Rank 0's text (and length) is written.
    const std::size_t n = static_cast<std::size_t>(file.comm().allGather(text.size())[0]);
    const Rows rows{0, file.comm().root() ? n : 0, n};
    writeRows(file, group, name, H5T_NATIVE_CHAR, H5T_NATIVE_CHAR, text.data(), rows, 1);
}

bool readText(hid_t group, const std::string& name, std::string& text) {
    const auto shape = datasetShape(group, name);
    if (shape.size() != 1)
        return false;
    text.assign(shape[0], '\0');
    return shape[0] == 0 || readDataset(group, name, H5T_NATIVE_CHAR, text.data());
}

bool readStringAttribute(hid_t obj, const std::string& name, std::string& value) {
    if (!exists(obj, name, true))
        return false;
    Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
    Handle type(H5Aget_type(attr.id()), H5Tclose);
    if (!attr.valid() || H5Tget_class(type.id()) != H5T_STRING || H5Tis_variable_str(type.id()))
        return false;
    std::string buffer(H5Tget_size(type.id()), '\0');
    if (H5Aread(attr.id(), type.id(), buffer.data()) < 0)
        return false;
    value = buffer.substr(0, buffer.find('\0'));
    return true;
}

bool exists(hid_t obj, const std::string& name, bool attribute) {
    if (attribute)
        return H5Aexists(obj, name.c_str()) > 0;
    return H5Lexists(obj, name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<double> readAttribute(hid_t obj, const std::string& name) {
    if (!exists(obj, name, true))
        return {};
    Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
    Handle space(H5Aget_space(attr.id()), H5Sclose);
    Handle type(H5Aget_type(attr.id()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.id());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT)
        return {};
    const hssize_t n = H5Sget_simple_extent_npoints(space.id());
    std::vector<double> values(n > 0 ? static_cast<std::size_t>(n) : 0);
    if (values.empty() || H5Aread(attr.id(), H5T_NATIVE_DOUBLE, values.data()) < 0)
        return {};
    return values;
}

std::vector<hsize_t> datasetShape(hid_t group, const std::string& name) {
    if (!exists(group, name))
        return {};
    Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid())
        return {};
    Handle space(H5Dget_space(set.id()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.id());
    std::vector<hsize_t> dims(rank > 0 ? rank : 0);
    if (rank > 0)
        H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
    return dims;
}

bool readDataset(hid_t group, const std::string& name, hid_t mem_type, void* out) {
    Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
    return set.valid() && H5Dread(set.id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) >= 0;
}

bool readDataset(const File& file, hid_t group, const std::string& name, hid_t mem_type, void* out,
                 Rows rows) {
    // The shape is the same on every rank, so the early returns are taken alike.
    Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid())
        return false;
    Handle space(H5Dget_space(set.id()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.id());
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id(), dims, nullptr) < 0)
        return false;
    Handle memory = selectRows(space.id(), rows, rank == 2 ? static_cast<int>(dims[1]) : 1);
    static char nowhere[16];
    const herr_t status = H5Dread(set.id(), mem_type, memory.id(), space.id(), file.transfer(),
                                  out != nullptr ? out : nowhere);
    return file.everywhere(status >= 0);
}

} // namespace billow::io::h5
