// Text outputs (JSON, XML, HTML) written atomically, parent directories
// created.
#pragma once

#include <string>

namespace wb::regress {

// Throws InputError naming `path` when it cannot be written.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace wb::regress
