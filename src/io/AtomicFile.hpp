//! \brief Write-to-temporary-then-rename, so a failed run never leaves a half-written file.
#pragma once

#include <functional>
#include <string>

namespace billow::io {

//! Calls `write(tmp_path)` then renames tmp_path to `path`; on any exception the temporary is
//! removed and the exception rethrown, leaving an existing `path` untouched.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

//! Writes `text` to `path` atomically.
void writeTextAtomically(const std::string& path, const std::string& text);

} // namespace billow::io
