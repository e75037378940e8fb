//! \brief Implementation of the small HDF5 helpers.
#include "io/Hdf5.hpp"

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

} // namespace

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

void writeDataset(hid_t group, const std::string& name, const double* data, std::size_t rows,
                  int columns) {
    std::vector<hsize_t> dims{rows};
    if (columns > 1)
        dims.push_back(static_cast<hsize_t>(columns));
    Handle space = makeSpace(dims, false);
    Handle set(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                          H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose);
    check(set.valid() ? H5Dwrite(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data)
                      : -1,
          name);
}

void writeDataset(hid_t group, const std::string& name, const long long* data, std::size_t rows) {
    Handle space = makeSpace({rows}, false);
    Handle set(H5Dcreate2(group, name.c_str(), H5T_STD_I64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose);
    check(set.valid() ? H5Dwrite(set.id(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, data)
                      : -1,
          name);
}

void writeText(hid_t group, const std::string& name, const std::string& text) {
    const hsize_t n = text.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    Handle set(H5Dcreate2(group, name.c_str(), H5T_NATIVE_CHAR, space.id(), H5P_DEFAULT,
                          H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose);
    check(set.valid()
              ? H5Dwrite(set.id(), H5T_NATIVE_CHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data())
              : -1,
          name);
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

} // namespace billow::io::h5
