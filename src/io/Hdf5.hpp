//! \brief Minimal RAII wrappers over the HDF5 C API for billow's readers and writers.
#pragma once

#include "comm/Communicator.hpp"

#include <hdf5.h>

#include <string>
#include <vector>

namespace billow::io::h5 {

//! Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
public:
    //! Closing function for the identifier's kind.
    using Closer = herr_t (*)(hid_t);
    //! Takes ownership of `id` (negative ids mean failure and are not closed).
    Handle(hid_t id, Closer close) : _id(id), _close(close) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : _id(other._id), _close(other._close) { other._id = -1; }
    ~Handle() {
        if (_id >= 0)
            _close(_id);
    }
    //! The raw identifier.
    hid_t id() const { return _id; }
    //! Whether the call that produced it succeeded.
    bool valid() const { return _id >= 0; }

private:
    hid_t _id;
    Closer _close;
};

//! Silences HDF5's automatic error stack printing while alive (billow reports its own errors).
class QuietErrors {
public:
    QuietErrors() {
        H5Eget_auto2(H5E_DEFAULT, &_func, &_data);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, _func, _data); }

private:
    H5E_auto2_t _func = nullptr;
    void* _data = nullptr;
};

//! The rows of an N-row dataset that this rank writes or reads: [first, first + count) of
//! total. A parallel file's rows are split in rank order.
struct Rows {
    std::size_t first = 0; //!< this rank's first row
    std::size_t count = 0; //!< how many rows this rank holds
    std::size_t total = 0; //!< rows over all ranks

    //! Rank r of R reads [r N / R, (r + 1) N / R): the slice a parallel read starts from.
    static Rows share(std::size_t n, const Communicator& comm);
};

//! An open HDF5 file with the transfer list its data moves by. With MPI, every rank of
//! `comm` opens it together through MPI-IO and moves data collectively, so every rank must
//! make every call on it, in the same order (attributes with the same values on every rank).
//! Without MPI it is an ordinary file.
class File {
public:
    //! Creates (truncates) `path`; invalid() on failure.
    static File create(const std::string& path, const Communicator& comm);
    //! Opens `path` read-only; invalid() on failure.
    static File open(const std::string& path, const Communicator& comm);
    //! The file identifier.
    hid_t id() const { return _file.id(); }
    //! Whether the open or create succeeded.
    bool valid() const { return _file.valid(); }
    //! The dataset transfer property list (collective MPI-IO, or the default).
    hid_t transfer() const { return _transfer.id(); }
    //! The ranks that opened it.
    const Communicator& comm() const { return *_comm; }
    //! Whether `ok` holds on every rank: a data transfer that failed on one rank fails on all,
    //! so that every rank throws at the same call and unwinds (closing collectively) alike.
    bool everywhere(bool ok) const { return _comm->min(ok ? 1.0 : 0.0) > 0.0; }

private:
    File(hid_t file, hid_t transfer, const Communicator& comm)
        : _file(file, H5Fclose), _transfer(transfer, H5Pclose), _comm(&comm) {}
    Handle _file;
    Handle _transfer;
    const Communicator* _comm;
};

//! Opens `path` read-only on every rank of `comm` or throws InputError naming the file and
//! `what` it should be (e.g. "restart file"): missing, not HDF5, or unreadable (truncated).
File openForReading(const std::string& path, const std::string& what, const Communicator& comm);

//! Writes a scalar or 1-D attribute of doubles or integers.
void writeAttribute(hid_t obj, const std::string& name, const std::vector<double>& values,
                    bool scalar = false);
//! Writes an integer attribute (scalar or 1-D), stored as `type` (e.g. H5T_NATIVE_UINT).
void writeAttribute(hid_t obj, const std::string& name, const std::vector<long long>& values,
                    hid_t type, bool scalar = false);
//! Writes a string attribute.
void writeAttribute(hid_t obj, const std::string& name, const std::string& value);
//! Creates an N x columns (or N when columns == 1) dataset of doubles, N = rows.total, and
//! writes this rank's `rows` from `data` (rows.count x columns values).
void writeDataset(const File& file, hid_t group, const std::string& name, const double* data,
                  Rows rows, int columns);
//! Creates an N dataset of 64-bit integers and writes this rank's `rows` of it.
void writeDataset(const File& file, hid_t group, const std::string& name, const long long* data,
                  Rows rows);

//! Writes `text` as a 1-D dataset of chars (no 64 KiB limit, unlike an attribute). In a
//! parallel file every rank calls it; rank 0's `text` is written.
void writeText(const File& file, hid_t group, const std::string& name, const std::string& text);
//! Reads a dataset written by writeText; false if it is missing or unreadable.
bool readText(hid_t group, const std::string& name, std::string& text);
//! Reads a fixed-length string attribute; false if it is missing or not a string.
bool readStringAttribute(hid_t obj, const std::string& name, std::string& value);

//! Whether `name` exists under `obj` (a link or an attribute, per `attribute`).
bool exists(hid_t obj, const std::string& name, bool attribute = false);
//! Reads a numeric attribute as doubles (any stored numeric type); empty on failure.
std::vector<double> readAttribute(hid_t obj, const std::string& name);
//! Shape of a dataset (empty if it cannot be opened).
std::vector<hsize_t> datasetShape(hid_t group, const std::string& name);
//! Reads a whole dataset converted to `mem_type` into `out` (sized by the caller).
bool readDataset(hid_t group, const std::string& name, hid_t mem_type, void* out);
//! Reads this rank's `rows` (every column) of a dataset into `out` (sized by the caller);
//! false on every rank if it failed on any.
bool readDataset(const File& file, hid_t group, const std::string& name, hid_t mem_type, void* out,
                 Rows rows);

} // namespace billow::io::h5
