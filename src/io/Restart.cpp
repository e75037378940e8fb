//! \brief The restart file's deck and state, with errors that name the file and the part.
#include "io/Restart.hpp"

#include "core/InputError.hpp"
#include "io/Hdf5.hpp"

#include <cstdlib>
#include <vector>

namespace billow::io {

double RestartState::number(const std::string& path, const std::string& key) const {
    const auto it = values.find(key);
    if (it == values.end())
        throw InputError(path + ": the restart file has no /Restart attribute '" + key + "'");
    char* end = nullptr;
    const double value = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0')
        throw InputError(path + ": /Restart attribute '" + key + "' is '" + it->second +
                         "', expected a number");
    return value;
}

RestartState readRestartState(const std::string& path) {
    // Every rank reads these few attributes itself; the particles are read in parallel.
    const h5::File file = h5::openForReading(path, "restart file", Communicator::self());
    h5::QuietErrors quiet;
    if (!h5::exists(file.id(), "Restart"))
        throw InputError(path + ": not a restart file (no /Restart group); a snapshot starts a new "
                                "run as scene.initial_conditions.file instead");
    RestartState state;
    h5::Handle params(H5Gopen2(file.id(), "Parameters", H5P_DEFAULT), H5Gclose);
    if (!params.valid() || !h5::readStringAttribute(params.id(), "yaml", state.deck_yaml))
        throw InputError(path + ": the restart file has no /Parameters yaml attribute (the deck)");
    h5::Handle restart(H5Gopen2(file.id(), "Restart", H5P_DEFAULT), H5Gclose);
    std::vector<std::string> names;
    hsize_t at = 0;
    const auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
    };
    if (!restart.valid() ||
        H5Aiterate2(restart.id(), H5_INDEX_NAME, H5_ITER_INC, &at, collect, &names) < 0)
        throw InputError(path + ": cannot read the /Restart group");
    for (const auto& name : names) {
        std::string value;
        if (!h5::readStringAttribute(restart.id(), name, value))
            throw InputError(path + ": /Restart attribute '" + name + "' is not a string");
        state.values[name] = value;
    }
    if (!h5::readText(restart.id(), "Diagnostics", state.diagnostics))
        throw InputError(path + ": the restart file has no /Restart/Diagnostics");
    return state;
}

} // namespace billow::io
