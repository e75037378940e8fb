//! \brief The error type for bad user input (decks, initial conditions, command line): exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace billow {

//! Thrown for any problem the user can fix in their input; main() prints it and exits with 2.
class InputError : public std::runtime_error {
public:
    //! `message` names the file, the line where known, the key and what was expected.
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

} // namespace billow
