#include "cli/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace forager {

void write_file_atomic(const std::string& path, const std::string& content) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
        out << content;
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot write '" + path + "': " + why);
    }
}

void check_writable(const std::string& path) {
    const std::string tmp = path + ".tmp";
    std::ofstream probe(tmp, std::ios::binary | std::ios::trunc);
    if (!probe) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
    probe.close();
    std::remove(tmp.c_str());
}

} // namespace forager
