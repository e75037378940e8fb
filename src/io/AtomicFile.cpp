//! \brief Atomic file replacement by rename(2) within one directory.
#include "io/AtomicFile.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace billow::io {

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write,
                     const Communicator& comm) {
    // Rank 0's pid keeps two runs writing the same output from sharing a temporary.
    const std::string tmp = path + ".tmp." + std::to_string(comm.allGather(::getpid())[0]);
    try {
        write(tmp);
    } catch (...) {
        // Parallel writers fail on every rank together (h5::File::everywhere); should one
        // rank fail alone, main stops every rank (Communicator::abort), and the ranks waiting
        // below never rename a partial file over `path`.
        std::remove(tmp.c_str());
        throw;
    }
    // Rename only once every rank has finished writing.
    comm.min(1.0);
    const bool renamed = !comm.root() || std::rename(tmp.c_str(), path.c_str()) == 0;
    if (comm.min(renamed ? 1.0 : 0.0) < 1.0) {
        if (comm.root())
            std::remove(tmp.c_str());
        throw std::runtime_error("billow: cannot rename " + tmp + " to " + path);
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
