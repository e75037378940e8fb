//! \brief One verdict on bad input across ranks: each rank checks its own part of the
//! particles, and all ranks must fail together or not at all.
#pragma once

#include "comm/Communicator.hpp"

#include <functional>

namespace billow {

//! Runs `check` on every rank. If it throws InputError on any rank, every rank throws
//! InputError; rank 0's carries the message of the lowest failing rank, because rank 0
//! prints for all (main.cpp).
void agreeOnInputError(const Communicator& comm, const std::function<void()>& check);

} // namespace billow
