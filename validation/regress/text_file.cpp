#include "validation/regress/text_file.h"

#include "renderer/core/log.h"
#include "renderer/image/atomic_file.h"

#include <filesystem>
#include <fstream>

namespace wb::regress {

void write_text_file(const std::string& path, const std::string& text) {
    std::error_code error;
    std::filesystem::create_directories(std::filesystem::absolute(path).parent_path(), error);
    write_file_atomically(path, [&](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        if (!out) throw InputError(path, 0, "cannot write the file");
    });
}

}  // namespace wb::regress
