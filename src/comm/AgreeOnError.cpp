//! \brief The failing ranks' messages travel to rank 0; every rank then throws.
#include "comm/AgreeOnError.hpp"

#include "core/InputError.hpp"

#include <string>
#include <vector>

namespace billow {

void agreeOnInputError(const Communicator& comm, const std::function<void()>& check) {
    std::string message;
    bool failed = false;
    try {
        check();
    } catch (const InputError& e) {
        message = e.what();
        failed = true;
    }
    if (comm.max(failed ? 1.0 : 0.0) == 0.0)
        return;
    // Each failing rank sends its message and a terminating zero, in rank order.
    std::vector<char> bytes(message.begin(), message.end());
    if (failed)
        bytes.push_back('\0');
    const std::vector<char> all = comm.gatherToRoot(bytes);
    if (comm.root())
        throw InputError(std::string(all.data()));
    throw InputError(failed ? message : "the input failed a check on another rank");
}

} // namespace billow
