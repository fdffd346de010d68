#include "renderer/image/atomic_file.h"

#include "renderer/core/log.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace wb {
namespace {

// Creates an empty, uniquely named file `path.tmp-XXXXXX` and returns its name.
std::string make_temporary_beside(const std::string& path) {
    std::string pattern = path + ".tmp-XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    const int fd = mkstemp(buffer.data());
    if (fd < 0) throw InputError(path, 0, fmt::format("cannot create output file: {}", std::strerror(errno)));
    // mkstemp makes the file private (0600); outputs are ordinary files.
    fchmod(fd, 0644);
    close(fd);
    return buffer.data();
}

}  // namespace

void check_can_write_beside(const std::string& path) { std::remove(make_temporary_beside(path).c_str()); }

void write_file_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    const std::string temp = make_temporary_beside(path);
    try {
        write(temp);
    } catch (...) {
        std::remove(temp.c_str());
        throw;
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const int error = errno;
        std::remove(temp.c_str());
        throw InputError(path, 0, fmt::format("cannot write output file: {}", std::strerror(error)));
    }
}

void write_text_file(const std::string& path, const std::string& text) {
    std::error_code error;
    std::filesystem::create_directories(std::filesystem::absolute(path).parent_path(), error);
    write_file_atomically(path, [&](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        if (!out) throw InputError(path, 0, "cannot write the file");
    });
}

}  // namespace wb
