// Whole-file writes of the run records that either land complete or fail loudly: the text goes
// to FILE.tmp, every write and the close are checked, and only then is FILE.tmp renamed over
// FILE; on any failure FILE.tmp is removed and std::runtime_error names the file and the
// system's reason (e.g. "No space left on device"), so a full disk never leaves a torn or
// empty record behind a successful exit.
#pragma once

#include <filesystem>
#include <string>

namespace horde {

void write_file_atomically(const std::filesystem::path& file, const std::string& text);
// `source` copied to `target` atomically (parent folders made), as write_file_atomically.
void copy_file_atomically(const std::filesystem::path& source, const std::filesystem::path& target);
// The error std::runtime_error for `file`: "FILE: cannot write: REASON" (REASON from errno).
std::runtime_error write_error(const std::filesystem::path& file, int error_number);

}  // namespace horde
