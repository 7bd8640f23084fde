#include "ev3/discovery.hpp"

#include <algorithm>
#include <dirent.h>

#include "ev3/ports.hpp"
#include "ev3/sysfs.hpp"

namespace forager::ev3 {

std::vector<Device> list_devices(const std::string& root, const std::string& cls) {
    std::vector<Device> out;
    const std::string dir = root + "/" + cls;
    DIR* d = ::opendir(dir.c_str());
    if (!d) return out;
    while (const dirent* e = ::readdir(d)) {
        const std::string name = e->d_name;
        if (name == "." || name == "..") continue;
        Device dev{cls, name, dir + "/" + name, "", ""};
        try {
            dev.driver = read_attr(dev.dir + "/driver_name");
            dev.port = port_name(read_attr(dev.dir + "/address"));
        } catch (const SysfsError&) {
            dev.driver.clear();
        }
        out.push_back(std::move(dev));
    }
    ::closedir(d);
    std::sort(out.begin(), out.end(), [](const Device& a, const Device& b) { return a.name < b.name; });
    return out;
}

const Device* find_device(const std::vector<Device>& devices, std::string_view driver, std::string_view port) {
    for (const Device& d : devices)
        if (d.driver == driver && d.port == port) return &d;
    return nullptr;
}

std::string describe(const std::vector<Device>& devices) {
    std::string s;
    for (const Device& d : devices) {
        if (!s.empty()) s += ", ";
        s += d.cls + "/" + d.name + " ";
        s += d.driver.empty() ? std::string("(unreadable)") : d.driver + " at " + d.port;
    }
    return s.empty() ? "nothing" : s;
}

} // namespace forager::ev3
