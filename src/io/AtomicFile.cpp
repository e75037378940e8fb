//! \brief Atomic file replacement by rename(2) within one directory.
#include "io/AtomicFile.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace billow::io {

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& write) {
    // The pid keeps two processes writing the same output from sharing a temporary.
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    try {
        write(tmp);
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            throw std::runtime_error("billow: cannot rename " + tmp + " to " + path);
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
}

void writeTextAtomically(const std::string& path, const std::string& text) {
    writeAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out)
            throw std::runtime_error("billow: cannot write " + tmp);
    });
}

} // namespace billow::io
