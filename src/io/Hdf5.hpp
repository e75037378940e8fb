//! \brief Minimal RAII wrappers over the HDF5 C API for billow's readers and writers.
#pragma once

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

//! Writes a scalar or 1-D attribute of doubles or integers.
void writeAttribute(hid_t obj, const std::string& name, const std::vector<double>& values,
                    bool scalar = false);
//! Writes an integer attribute (scalar or 1-D), stored as `type` (e.g. H5T_NATIVE_UINT).
void writeAttribute(hid_t obj, const std::string& name, const std::vector<long long>& values,
                    hid_t type, bool scalar = false);
//! Writes a string attribute.
void writeAttribute(hid_t obj, const std::string& name, const std::string& value);
//! Writes an N x columns (or N when columns == 1) dataset of doubles.
void writeDataset(hid_t group, const std::string& name, const double* data, std::size_t rows,
                  int columns);
//! Writes an N dataset of 64-bit integers.
void writeDataset(hid_t group, const std::string& name, const long long* data, std::size_t rows);

//! Writes `text` as a 1-D dataset of chars (no 64 KiB limit, unlike an attribute).
void writeText(hid_t group, const std::string& name, const std::string& text);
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

} // namespace billow::io::h5
