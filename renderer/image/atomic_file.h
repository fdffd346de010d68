// Writing output files so that readers never see a half-written one: the
// content goes to a temporary file beside the destination, which is renamed
// over it only once complete. On any failure the temporary is removed and
// the destination is left as it was.
#pragma once

#include <functional>
#include <string>

namespace wb {

// Calls write(temp_path) to produce the file, then renames it to `path`.
// Throws InputError naming `path` when the directory is not writable;
// exceptions thrown by `write` propagate after the cleanup.
void write_file_atomically(const std::string& path, const std::function<void(const std::string& temp_path)>& write);

// Text outputs (JSON, XML, HTML): `text` written atomically, parent
// directories created. Throws InputError naming `path` when it cannot be
// written.
void write_text_file(const std::string& path, const std::string& text);

// Throws InputError naming `path` when no file can be created beside it
// (to fail before a long render rather than after it).
void check_can_write_beside(const std::string& path);

}  // namespace wb
