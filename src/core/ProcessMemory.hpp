//! \brief The process' peak resident memory, for the closing report of a run.
#pragma once

#include <sys/resource.h>

#include <cstddef>

namespace billow {

//! Peak resident set size of this process in bytes (getrusage; Linux reports KiB).
inline std::size_t peakResidentBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
}

} // namespace billow
