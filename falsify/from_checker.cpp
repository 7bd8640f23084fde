#include "falsify/from_checker.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/atomic_file.hpp"
#include "statecharts/charts.hpp"
#include "verify/checks.hpp"

namespace forager::falsify {
namespace {
// Every mission property a failure of `check` can show as ("no-stuck,delivers"), "" if none.
std::string properties_showing(const std::string& check) {
    std::string list;
    for (const auto& p : verify::physical_properties()) {
        const auto& checks = verify::checks_explaining(p);
        if (std::find(checks.begin(), checks.end(), check) != checks.end()) list += (list.empty() ? "" : ",") + p;
    }
    return list;
}
} // namespace

std::vector<Lead> search_from_checker(const FalsifyOptions& opt, const std::function<void(const Progress&)>& progress) {
    const auto chart = make_chart(opt.chart, ExitMode::BackoffTurn);
    const verify::Report report = verify::check_chart(*chart);
    OutputFolder folder(opt.out);
    // The leads, and each property they need searched once, into opt.out/PROPERTY/.
    std::vector<Lead> leads;
    std::map<std::string, FalsifyResult> searched;
    for (const auto& check : report.checks)
        if (!check.holds()) {
            leads.push_back({check.name, check.findings.front().summary, properties_showing(check.name), "", 0, ""});
            std::stringstream list(leads.back().property);
            for (std::string property; std::getline(list, property, ',');) searched.emplace(property, FalsifyResult{});
        }
    for (auto& [property, result] : searched) {
        FalsifyOptions one = opt;
        one.properties = property;
        one.out = opt.out + "/" + property;
        result = run_falsify(one, progress);
    }
    // Each lead: the violations of its properties, and one whose replay breaks its check.
    for (auto& lead : leads) {
        std::stringstream list(lead.property);
        for (std::string property; std::getline(list, property, ',');)
            for (const auto& f : searched[property].failures) {
                ++lead.violations;
                const std::string cls = std::string(verify::class_name(f.verdict.cls)) +
                                        (f.verdict.check.empty() ? "" : " (" + f.verdict.check + ")");
                if (lead.classes.find(cls) == std::string::npos) lead.classes += (lead.classes.empty() ? "" : ", ") + cls;
                if (lead.found.empty() && f.verdict.cls == verify::FailureClass::ChartLogic && f.verdict.check == lead.check)
                    lead.found = opt.out + "/" + property + "/" + f.file + ".toml";
            }
    }
    write_file_atomic(opt.out + "/leads.txt", format_leads(leads));
    folder.keep();
    return leads;
}

std::string format_leads(const std::vector<Lead>& leads) {
    std::ostringstream o;
    if (leads.empty()) return "every check of the chart holds: no counterexample to seed a search from\n";
    o << "checks the chart fails, and whether a physical scenario shows each:\n";
    for (const auto& l : leads) {
        o << "  " << l.check << ": " << l.summary << "\n    ";
        if (l.property.empty())
            o << "no mission property shows this check: not searched\n";
        else if (!l.found.empty())
            o << "FOUND: " << l.found << " (properties " << l.property << ", its replay through the model breaks " << l.check << ")\n";
        else
            o << "not found: properties " << l.property << ", " << l.violations << " violation(s)"
              << (l.classes.empty() ? "" : " classed " + l.classes) << ", none breaking " << l.check << " in the model\n";
    }
    return o.str();
}

} // namespace forager::falsify
