//! \brief Write-to-temporary-then-rename, so a failed run never leaves a half-written file.
#pragma once

#include "comm/Communicator.hpp"

#include <functional>
#include <string>

namespace billow::io {

//! Calls `write(tmp_path)` then renames tmp_path to `path`; on any exception the temporary is
//! removed and the exception rethrown, leaving an existing `path` untouched. With several
//! ranks, every rank calls it and `write` (a parallel file's writer) with the same temporary
//! name; rank 0 renames once all have written, and `path` exists on return on every rank.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write,
                     const Communicator& comm = Communicator::self());

//! Writes `text` to `path` atomically.
void writeTextAtomically(const std::string& path, const std::string& text);

} // namespace billow::io
