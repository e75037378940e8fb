//! \brief Looking up a compiled scheme.
#include "hydro/SchemeRegistry.hpp"

namespace billow {

const RegistryEntry* findScheme(const SchemeVariant& variant, const std::string& kernel,
                                int dimension) {
    for (const auto& entry : compiledSchemes())
        if (entry.variant == variant && kernel == entry.kernel && entry.dimension == dimension)
            return &entry;
    return nullptr;
}

} // namespace billow
